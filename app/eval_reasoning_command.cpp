#include "eval_reasoning_command.hpp"

#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <QCommandLineParser>
#include <nlohmann/json.hpp>

#include <anchorlab/common/atomic_file.hpp>
#include <anchorlab/common/error.hpp>
#include <anchorlab/pipeline/matcher_choice.hpp>
#include <anchorlab/pipeline/replay_runner.hpp>
#include <anchorlab/pipeline/run_report.hpp>
#include <anchorlab/sim/builtin_scenarios.hpp>
#include <anchorlab/sim/scenario_variants.hpp>

#include "app_options.hpp"
#include "perception_inputs.hpp"
#include "reasoning_inputs.hpp"
#include "scenario_play.hpp"

namespace anchorlab::app {
namespace {

using nlohmann::json;

struct Case {
  sim::Scenario scenario;
  std::optional<std::uint64_t> seed;
  int swaps = 0;  // shell games only
};

// "under(block-1, cup-3) 1.00 (truth: cup-3)", or "nothing" without a belief.
std::string believedText(const pipeline::HiddenSpell* spell) {
  if (!spell || !spell->believed) {
    return "nothing";
  }
  char text[256];
  std::snprintf(text, sizeof text, "%s %.2f (truth: %s)", spell->believed->text().c_str(),
                spell->believed->probability, spell->holder_anchor.c_str());
  return text;
}

json summaryJson(const pipeline::RunSummary& s) {
  std::size_t right = 0, reacquired = 0, revealed = 0;
  for (const pipeline::HiddenSpell& spell : s.hidden_spells) {
    revealed += spell.revealed_s ? 1 : 0;
    right += spell.revealed_s && spell.rightHolder() ? 1 : 0;
    reacquired += spell.reacquired() ? 1 : 0;
  }
  return {{"anchors", s.anchors},
          {"identity_switches", s.identity_switches},
          {"reacquired_after_unseen", s.reacquired_after_unseen},
          {"reappearances", s.reacquired_after_unseen + s.not_reacquired_after_unseen},
          {"spurious_acquisitions", s.spurious_acquisitions},
          {"hidden_revealed", revealed},
          {"hidden_right_holder", right},
          {"hidden_reacquired", reacquired},
          {"hidden", pipeline::hiddenSpellsJson(s.hidden_spells)}};
}

std::string scenarioRow(const std::string& name, const char* mode, const json& s) {
  char row[512];
  std::snprintf(row, sizeof row, "| %s | %s | %d | %d | %d of %d | %d | %d of %d | %d of %d |\n",
                name.c_str(), mode, s["anchors"].get<int>(), s["identity_switches"].get<int>(),
                s["reacquired_after_unseen"].get<int>(), s["reappearances"].get<int>(),
                s["spurious_acquisitions"].get<int>(), s["hidden_right_holder"].get<int>(),
                s["hidden_revealed"].get<int>(), s["hidden_reacquired"].get<int>(),
                s["hidden_revealed"].get<int>());
  return row;
}

}  // namespace

int evalReasoningCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Plays the shipped scenarios and seeded shell games with and without the DDC reasoner and "
      "prints the results as two Markdown tables: per scenario identity switches, "
      "re-acquisitions after unseen spells, spurious acquisitions and hidden objects; per shell "
      "game the container believed to hold the block before the reveal and whether the reveal "
      "re-acquired it.");
  parser.addHelpOption();
  parser.addPositionalArgument("eval-reasoning", "The eval-reasoning verb.");
  parser.addOption(
      {"config", "YAML file laid over the defaults (resources/config/anchorlab.yaml).", "FILE"});
  parser.addOption({"scenario",
                    "Scenarios of the first table: shipped names, files, 'all' (default) or "
                    "'none'. Repeatable.",
                    "NAME|FILE"});
  parser.addOption({"games", "Seeded shell games of the second table (default 20).", "N"});
  parser.addOption({"first-game",
                    "Number of the first game (default 1): game g has seed g and 3 + (g - 1) "
                    "mod 8 swaps, so a long evaluation can be split across processes.",
                    "G"});
  parser.addOption({"perception", "pcl (default) or oracle.", "pcl|oracle"});
  parser.addOption({"matcher", "As for run.", "MODEL|default|rule"});
  parser.addOption({"json", "Write every figure to FILE (JSON).", "FILE"});
  addReasoningOptions(parser);
  if (const std::optional<int> exit = parseVerbArguments(parser, arguments, "eval-reasoning")) {
    return *exit;
  }
  try {
    if (parser.isSet("no-reasoning")) {
      throw InputError("--no-reasoning: eval-reasoning plays every input both ways");
    }
    const config::StageParams params = config::readStageParams(configFrom(parser));
    const std::string perception_kind = perceptionChoice(parser);
    bool ok = true;
    const int games = parser.isSet("games") ? parser.value("games").toInt(&ok) : 20;
    if (!ok || games < 0) {
      throw InputError("--games: expected a whole number ≥ 0, got '" +
                       parser.value("games").toStdString() + "'");
    }
    const int first_game = parser.isSet("first-game") ? parser.value("first-game").toInt(&ok) : 1;
    if (!ok || first_game < 1) {
      throw InputError("--first-game: expected a whole number ≥ 1, got '" +
                       parser.value("first-game").toStdString() + "'");
    }
    const QStringList names =
        parser.isSet("scenario") ? parser.values("scenario") : QStringList{"all"};
    std::vector<Case> cases;
    if (!(names.size() == 1 && names[0] == "none")) {
      for (sim::Scenario& scenario : scenariosFrom(names)) {
        cases.push_back({std::move(scenario), std::nullopt, 0});
      }
    }
    const std::size_t scenario_count = cases.size();
    const sim::Scenario shell_game = sim::builtinScenario("shell-game");
    for (int game = first_game; game < first_game + games; ++game) {
      const int swaps = 3 + (game - 1) % 8;  // 3 … 10, each about equally often
      cases.push_back(
          {sim::withShuffleSwaps(shell_game, swaps), static_cast<std::uint64_t>(game), swaps});
    }
    const std::shared_ptr<const anchoring::Matcher> matcher = pipeline::chooseMatcher(
        parser.isSet("matcher") ? parser.value("matcher").toStdString() : params.matcher_choice,
        params.rule_matcher);
    // One pipeline for every input with the reasoner and one for every input without, so that
    // the two plays of an input run side by side (a classifier serves one thread at a time),
    // each loading the classifier once.
    const std::shared_ptr<const perception::PerceptionPipeline> perception_pipeline =
        perception_kind == "pcl" ? makePerception(params) : nullptr;
    const std::shared_ptr<const perception::PerceptionPipeline> perception_alone =
        perception_kind == "pcl" ? makePerception(params) : nullptr;
    std::string description;
    json results = json::array();
    std::string scenario_table =
        "| scenario | reasoning | anchors | identity switches | re-acquired after unseen | "
        "spurious acquisitions | hidden: right holder | hidden: re-acquired |\n"
        "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
    std::string game_table =
        "| game | seed | swaps | believed before the reveal (with reasoning) | right | "
        "re-acquired with | re-acquired without |\n| --- | --- | --- | --- | --- | --- | --- |\n";
    int right_games = 0, reacquired_with = 0, reacquired_without = 0;
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const Case& input = cases[i];
      std::fprintf(stderr, "eval-reasoning: %zu/%zu %s%s\n", i + 1, cases.size(),
                   input.scenario.name.c_str(),
                   input.seed ? (" seed " + std::to_string(*input.seed)).c_str() : "");
      std::shared_ptr<pipeline::Reasoner> reasoner = reasonerFrom(parser, params.reasoning);
      if (!reasoner) {
        throw InputError("the configuration turns the reasoner off (reasoning.enabled)");
      }
      description = reasoner->description();
      // Without the reasoner on a thread of its own, beside the play with it: each play is
      // deterministic, so the figures are those of playing them one after the other.
      pipeline::RunSummary without;
      std::exception_ptr without_error;
      std::thread play_alone([&] {
        try {
          without =
              playScenario(input.scenario, input.seed, params, matcher, perception_alone, nullptr);
        } catch (...) {
          without_error = std::current_exception();
        }
      });
      pipeline::RunSummary with;
      try {
        with = playScenario(input.scenario, input.seed, params, matcher, perception_pipeline,
                            std::move(reasoner));
      } catch (...) {
        play_alone.join();
        throw;
      }
      play_alone.join();
      if (without_error) {
        std::rethrow_exception(without_error);
      }
      const json with_json = summaryJson(with);
      const json without_json = summaryJson(without);
      results.push_back({{"scenario", input.scenario.name},
                         {"seed", input.seed ? json(*input.seed) : json(nullptr)},
                         {"swaps", input.swaps},
                         {"with_reasoning", with_json},
                         {"without_reasoning", without_json}});
      if (i < scenario_count) {
        scenario_table += scenarioRow(input.scenario.name, "with", with_json);
        scenario_table += scenarioRow(input.scenario.name, "without", without_json);
        continue;
      }
      const pipeline::HiddenSpell* spell = firstReveal(with);
      const pipeline::HiddenSpell* alone = firstReveal(without);
      const bool right = spell && spell->rightHolder() && spell->reacquired();
      right_games += right ? 1 : 0;
      reacquired_with += spell && spell->reacquired() ? 1 : 0;
      reacquired_without += alone && alone->reacquired() ? 1 : 0;
      char row[512];
      std::snprintf(row, sizeof row, "| %llu | %llu | %d | %s | %s | %s | %s |\n",
                    static_cast<unsigned long long>(*input.seed),  // game g has seed g
                    static_cast<unsigned long long>(*input.seed), input.swaps,
                    believedText(spell).c_str(), spell && spell->rightHolder() ? "yes" : "no",
                    spell && spell->reacquired() ? "yes" : "no",
                    alone && alone->reacquired() ? "yes" : "no");
      game_table += row;
    }
    std::printf("reasoner: %s\nmatcher: %s\nperception: %s\n\n", description.c_str(),
                matcher->description().c_str(), perception_kind.c_str());
    if (scenario_count > 0) {
      std::printf("%s\n", scenario_table.c_str());
    }
    if (games > 0) {
      std::printf(
          "%s\nshell games: right container and re-acquired in %d of %d with reasoning "
          "(%.0f %%); re-acquired in %d of %d with, %d of %d without\n",
          game_table.c_str(), right_games, games, 100.0 * right_games / games, reacquired_with,
          games, reacquired_without, games);
    }
    if (parser.isSet("json")) {
      const json document = {{"reasoner", description},
                             {"matcher", matcher->description()},
                             {"perception", perception_kind},
                             {"results", results},
                             {"shell_games",
                              {{"games", games},
                               {"right_and_reacquired", right_games},
                               {"reacquired_with_reasoning", reacquired_with},
                               {"reacquired_without_reasoning", reacquired_without}}}};
      writeFileAtomically(parser.value("json").toStdString(), document.dump(1) + "\n");
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "anchorlab eval-reasoning: %s\n", e.what());
    return 1;
  }
}

}  // namespace anchorlab::app
