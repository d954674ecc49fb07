#include "label_command.hpp"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <optional>

#include <QCommandLineParser>

#include <anchorlab/common/error.hpp>
#include <anchorlab/config/stage_params.hpp>
#include <anchorlab/learning/oracle_labeller.hpp>
#include <anchorlab/pipeline/matcher_choice.hpp>
#include <anchorlab/sim/builtin_scenarios.hpp>
#include <anchorlab/sim/scenario_variants.hpp>

#include "app_options.hpp"
#include "perception_inputs.hpp"
#include "reasoning_inputs.hpp"

namespace anchorlab::app {
namespace {

int wholeNumber(const QCommandLineParser& parser, const char* option, int minimum) {
  bool ok = false;
  const int value = parser.value(option).toInt(&ok);
  if (!ok || value < minimum) {
    throw InputError(std::string("--") + option + ": expected a whole number ≥ " +
                     std::to_string(minimum) + ", got '" + parser.value(option).toStdString() +
                     "'");
  }
  return value;
}

// The stream times in which the scenario's light changes; a step counts for the second after
// it, the frames in which the histograms of everything in view jump.
std::vector<std::pair<double, double>> lightChangingSpans(const sim::Scenario& scenario) {
  std::vector<std::pair<double, double>> spans;
  for (const sim::LightChange& change : scenario.light_changes) {
    spans.emplace_back(change.at_s, change.at_s + std::max(change.duration_s, 1.0));
  }
  return spans;
}

void add(learning::OracleLabeller::Counts& total, const learning::OracleLabeller::Counts& more) {
  total.frames += more.frames;
  total.decisions += more.decisions;
  total.rows += more.rows;
  total.positives += more.positives;
  total.reappearances += more.reappearances;
  total.negatives_dropped += more.negatives_dropped;
  for (const auto& [kind, count] : more.decisions_by_kind) {
    total.decisions_by_kind[kind] += count;
  }
}

}  // namespace

int labelCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Plays simulated scenarios as a run sees them (PCL perception and the reasoner by "
      "default) and labels the acquire / re-acquire decisions as the annotation view would, "
      "with the simulator's truth as the annotator: the true anchor of a percept 1, the other "
      "candidates 0. Each decision gets a kind (reappearance, moved-while-hidden, merge-split, "
      "twins, partial-occlusion, light-change, routine); every hard one is labelled, routine "
      "ones every --routine-stride frames, and the classes are balanced per kind. Writes a "
      "label store (SQLite).");
  parser.addHelpOption();
  parser.addPositionalArgument("label", "The label verb.");
  parser.addOption({"scenario",
                    "A shipped scenario by name, a scenario file, 'all' (every shipped "
                    "scenario) or 'none'. May be given more than once.",
                    "NAME|FILE|all|none"});
  parser.addOption({"variants",
                    "Randomised variants of each scenario (colours, poses, light, seeds); "
                    "variant 0 is the scenario itself. Default 1.",
                    "N", "1"});
  parser.addOption({"first-variant",
                    "Number of the first variant (default 0), so that a held-out store can be "
                    "made of variants a training store never had.",
                    "V", "0"});
  parser.addOption({"shell-games",
                    "Also N seeded shell games: game g is variant g of the shipped shell game "
                    "with 3 + (g - 1) mod 8 swaps (default 0).",
                    "N", "0"});
  parser.addOption({"first-game", "Number of the first shell game (default 1).", "G", "1"});
  parser.addOption({"seed", "Overrides the scenarios' seeds (before the variants).", "S"});
  parser.addOption(
      {"perception", "pcl (default: as a run sees them) or oracle (true masks).", "pcl|oracle"});
  parser.addOption({"routine-stride",
                    "Label routine decisions on every N-th frame only (default 10).", "N", "10"});
  parser.addOption({"balance",
                    "At most R negative labels per positive one in each kind (seeded "
                    "subsample; default 1, 0 keeps all).",
                    "R", "1"});
  parser.addOption({"out", "The label store to add to (created when absent).", "labels.sqlite"});
  parser.addOption({"csv", "Afterwards, export the whole store as CSV to FILE.", "FILE"});
  parser.addOption({"config", "YAML file laid over the defaults.", "FILE"});
  parser.addOption({"matcher",
                    "Matcher that ranks the candidates: a model file, 'default' or "
                    "'rule' (default: matching.model of the configuration).",
                    "MODEL|default|rule"});
  addReasoningOptions(parser);
  if (const std::optional<int> exit = parseVerbArguments(parser, arguments, "label")) {
    return *exit;
  }
  try {
    if ((!parser.isSet("scenario") && !parser.isSet("shell-games")) || !parser.isSet("out")) {
      throw InputError(
          "--scenario (or --shell-games) and --out are required (see anchorlab label --help)");
    }
    const int variants = wholeNumber(parser, "variants", 1);
    const int first_variant = wholeNumber(parser, "first-variant", 0);
    const int games = wholeNumber(parser, "shell-games", 0);
    const int first_game = wholeNumber(parser, "first-game", 1);
    const std::string perception_kind = perceptionChoice(parser);
    learning::OracleLabeller::Params labelling;
    labelling.routine_frame_stride =
        static_cast<std::size_t>(wholeNumber(parser, "routine-stride", 1));
    bool ok = false;
    labelling.max_negatives_per_positive = parser.value("balance").toDouble(&ok);
    if (!ok || !(labelling.max_negatives_per_positive >= 0.0)) {
      throw InputError("--balance: expected a number ≥ 0, got '" +
                       parser.value("balance").toStdString() + "'");
    }
    const std::optional<std::uint64_t> seed = seedFrom(parser);
    const config::StageParams params = config::readStageParams(configFrom(parser));
    std::vector<sim::Scenario> inputs;
    const QStringList names = parser.values("scenario");
    if (!names.isEmpty() && !(names.size() == 1 && names[0] == "none")) {
      for (sim::Scenario& scenario : scenariosFrom(names)) {
        if (seed) {
          scenario.seed = *seed;  // the variants derive their seeds from the scenario's
        }
        for (int v = first_variant; v < first_variant + variants; ++v) {
          inputs.push_back(sim::scenarioVariant(scenario, static_cast<std::uint64_t>(v)));
        }
      }
    }
    const sim::Scenario shell_game = sim::builtinScenario("shell-game");
    for (int game = first_game; game < first_game + games; ++game) {
      inputs.push_back(sim::scenarioVariant(sim::withShuffleSwaps(shell_game, 3 + (game - 1) % 8),
                                            static_cast<std::uint64_t>(game)));
    }
    // The candidates the view would show are ranked by the matcher in use.
    const std::shared_ptr<const anchoring::Matcher> matcher = pipeline::chooseMatcher(
        parser.isSet("matcher") ? parser.value("matcher").toStdString() : params.matcher_choice,
        params.rule_matcher);
    // One pipeline for every input: the classifier loads once.
    const std::shared_ptr<const perception::PerceptionPipeline> perception =
        perception_kind == "pcl" ? makePerception(params) : nullptr;
    learning::LabelStore store = learning::LabelStore::open(parser.value("out").toStdString());
    learning::OracleLabeller::Counts total;
    for (const sim::Scenario& input : inputs) {
      learning::OracleLabeller::Params these = labelling;
      these.light_changing_s = lightChangingSpans(input);
      const learning::OracleLabeller labeller(these, params.anchoring, matcher);
      const std::unique_ptr<pipeline::PerceptSource> source =
          scenarioSource(input, std::nullopt, params, perception);
      const std::string session =
          input.name + " seed " + std::to_string(input.seed) + " " + perception_kind;
      // A fresh reasoner per input, as a run of it would have.
      const std::shared_ptr<pipeline::Reasoner> reasoner = reasonerFrom(parser, params.reasoning);
      const auto counts = labeller.label(*source, store, session, reasoner.get());
      std::printf("%-40s %4zu frames %5zu decisions %6zu pairs (%zu positive, %zu reappearances)\n",
                  session.c_str(), counts.frames, counts.decisions, counts.rows, counts.positives,
                  counts.reappearances);
      std::fflush(stdout);
      add(total, counts);
    }
    std::string kinds;
    for (const auto& [kind, count] : total.decisions_by_kind) {
      kinds += (kinds.empty() ? "" : ", ") + kind + " " + std::to_string(count);
    }
    std::printf(
        "added %zu decisions, %zu pairs (%zu positive; %zu negatives left out to balance) to "
        "%s, which now holds %zu pairs\nadded by kind: %s\n",
        total.decisions, total.rows, total.positives, total.negatives_dropped, store.path().c_str(),
        store.rowCount(), kinds.empty() ? "none" : kinds.c_str());
    if (parser.isSet("csv")) {
      store.exportCsv(parser.value("csv").toStdString());
      std::printf("exported %s\n", qPrintable(parser.value("csv")));
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "anchorlab label: %s\n", e.what());
    return 1;
  }
}

}  // namespace anchorlab::app
