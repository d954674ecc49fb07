#include "eval_tracking_command.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <fstream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QProcess>
#include <QTemporaryDir>
#include <nlohmann/json.hpp>

#include <anchorlab/common/atomic_file.hpp>
#include <anchorlab/common/error.hpp>
#include <anchorlab/pipeline/matcher_choice.hpp>
#include <anchorlab/sim/shell_game_generator.hpp>

#include "app_options.hpp"
#include "perception_inputs.hpp"
#include "reasoning_inputs.hpp"
#include "scenario_play.hpp"
#include "tracking_tables.hpp"

namespace anchorlab::app {
namespace {

using nlohmann::json;

/// One input of the evaluation: a shipped scenario at its own seed, or a generated game.
struct Case {
  sim::Scenario scenario;
  std::optional<sim::ShellGameSpec> game;
};

std::vector<Case> casesFrom(const QCommandLineParser& parser) {
  std::vector<Case> cases;
  const QStringList names =
      parser.isSet("scenario") ? parser.values("scenario") : QStringList{"all"};
  if (!(names.size() == 1 && names[0] == "none")) {
    for (sim::Scenario& scenario : scenariosFrom(names)) {
      cases.push_back({std::move(scenario), std::nullopt});
    }
  }
  const int games = wholeNumber(parser, "games", 30, 0);
  const int first = wholeNumber(parser, "first-seed", 1, 0);
  for (int g = 0; g < games; ++g) {
    const sim::ShellGameSpec spec =
        sim::randomShellGameSpec(static_cast<std::uint64_t>(first) + static_cast<std::uint64_t>(g));
    cases.push_back({sim::shellGameScenario(spec), spec});
  }
  return cases;
}

// The figures of one case, as the tables and the JSON take them.
json playCase(const Case& input, const config::StageParams& params,
              const std::shared_ptr<const anchoring::Matcher>& matcher,
              const std::shared_ptr<const perception::PerceptionPipeline>& perception,
              std::shared_ptr<pipeline::Reasoner> reasoner) {
  const auto start = std::chrono::steady_clock::now();
  const pipeline::RunSummary summary =
      playScenario(input.scenario, std::nullopt, params, matcher, perception, std::move(reasoner));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  json result = caseJson(input.scenario.name, summary, seconds);
  if (input.game) {
    const sim::ShellGameSpec& g = *input.game;
    result["game"] = {{"seed", g.seed},
                      {"cups", g.cups},
                      {"swaps", g.swaps},
                      {"speed", g.speed},
                      {"non_neighbour_swaps", g.non_neighbour_swaps},
                      {"layout", sim::cupLayoutName(g.layout)},
                      {"hidden", g.hidden_class}};
  }
  return result;
}

// Plays the cases of shard `shard` of `shards` (index mod shards) in this process.
json playShard(const QCommandLineParser& parser, const std::vector<Case>& cases, int shard,
               int shards) {
  const config::StageParams params = config::readStageParams(configFrom(parser));
  const std::shared_ptr<const anchoring::Matcher> matcher = pipeline::chooseMatcher(
      parser.isSet("matcher") ? parser.value("matcher").toStdString() : params.matcher_choice,
      params.rule_matcher);
  const std::shared_ptr<const perception::PerceptionPipeline> perception =
      perceptionChoice(parser) == "pcl" ? makePerception(params) : nullptr;
  json results = json::array();
  for (std::size_t i = static_cast<std::size_t>(shard); i < cases.size();
       i += static_cast<std::size_t>(shards)) {
    std::fprintf(stderr, "eval-tracking: %zu/%zu %s\n", i + 1, cases.size(),
                 cases[i].scenario.name.c_str());
    json result =
        playCase(cases[i], params, matcher, perception, reasonerFrom(parser, params.reasoning));
    result["index"] = i;
    results.push_back(std::move(result));
  }
  return {{"matcher", matcher->description()}, {"results", results}};
}

// Runs `jobs` copies of this verb, each on one shard, and gathers their results in case order.
json playInProcesses(const QStringList& arguments, std::size_t case_count, int jobs) {
  QTemporaryDir folder;
  if (!folder.isValid()) {
    throw InputError("eval-tracking: no temporary folder for the --jobs results");
  }
  std::vector<std::unique_ptr<QProcess>> children;
  QStringList passed;  // the arguments without --jobs and --json, which the parent keeps
  for (int i = 1; i < arguments.size(); ++i) {
    if (arguments[i] == "--jobs" || arguments[i] == "--json") {
      ++i;
    } else if (!arguments[i].startsWith("--jobs=") && !arguments[i].startsWith("--json=")) {
      passed << arguments[i];
    }
  }
  for (int k = 0; k < jobs; ++k) {
    auto child = std::make_unique<QProcess>();
    child->setProcessChannelMode(QProcess::ForwardedErrorChannel);
    child->setStandardOutputFile(QProcess::nullDevice());
    child->start(QCoreApplication::applicationFilePath(),
                 QStringList(passed) << "--shard" << QStringLiteral("%1/%2").arg(k).arg(jobs)
                                     << "--json" << folder.filePath(QString::number(k)));
    if (!child->waitForStarted(10000)) {
      throw InputError("eval-tracking: could not start a job: " +
                       child->errorString().toStdString());
    }
    children.push_back(std::move(child));
  }
  json merged = {{"results", json::array()}};
  std::vector<json> by_index(case_count);
  for (int k = 0; k < jobs; ++k) {
    children[static_cast<std::size_t>(k)]->waitForFinished(-1);
    if (children[static_cast<std::size_t>(k)]->exitCode() != 0) {
      throw InputError("eval-tracking: job " + std::to_string(k + 1) + " of " +
                       std::to_string(jobs) + " failed (see above)");
    }
    std::ifstream in(folder.filePath(QString::number(k)).toStdString());
    const json part = json::parse(in);
    merged["matcher"] = part.at("matcher");
    for (const json& result : part.at("results")) {
      by_index.at(result.at("index").get<std::size_t>()) = result;
    }
  }
  for (json& result : by_index) {
    merged["results"].push_back(std::move(result));
  }
  return merged;
}

}  // namespace

int evalTrackingCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Plays the shipped scenarios at their own seeds and seeded generated shell games (3–6 "
      "cups, 3–10 swaps, speed 0.5–2, neighbour and non-neighbour swaps) through perception, "
      "anchoring and the reasoner, and prints the multi-object-tracking figures (MOTA, IDF1, ID "
      "switches, fragmentations) with the identity checks of the shell game (right holder "
      "believed, block re-acquired under its old anchor), per input and pooled.");
  parser.addHelpOption();
  parser.addPositionalArgument("eval-tracking", "The eval-tracking verb.");
  parser.addOption({"config", "YAML file laid over the defaults.", "FILE"});
  parser.addOption({"scenario",
                    "Shipped scenarios (names, files, 'all' = default, or 'none'). Repeatable.",
                    "NAME|FILE"});
  parser.addOption({"games", "Generated shell games (default 30).", "N"});
  parser.addOption({"first-seed",
                    "Seed of the first generated game (default 1); game g has seed first + g. "
                    "Seeds below 100000 are the tuning set, 100001 on the held-out set.",
                    "S"});
  parser.addOption({"perception", "pcl (default) or oracle.", "pcl|oracle"});
  parser.addOption({"matcher", "As for run.", "MODEL|default|rule"});
  parser.addOption({"jobs", "Processes to play the inputs in (default: the cores).", "N"});
  parser.addOption({"shard", "Internal: play only inputs i with i mod N = K.", "K/N"});
  parser.addOption({"json", "Write every figure to FILE (JSON).", "FILE"});
  addReasoningOptions(parser);
  if (const std::optional<int> exit = parseVerbArguments(parser, arguments, "eval-tracking")) {
    return *exit;
  }
  try {
    const auto start = std::chrono::steady_clock::now();
    perceptionChoice(parser);  // a bad value is refused before anything plays
    const std::vector<Case> cases = casesFrom(parser);
    if (parser.isSet("shard")) {
      const QStringList parts = parser.value("shard").split('/');
      bool ok_k = false, ok_n = false;
      const int k = parts.size() == 2 ? parts[0].toInt(&ok_k) : -1;
      const int n = parts.size() == 2 ? parts[1].toInt(&ok_n) : 0;
      if (!ok_k || !ok_n || n < 1 || k < 0 || k >= n || !parser.isSet("json")) {
        throw InputError("--shard: expected K/N with 0 ≤ K < N, and --json");
      }
      writeFileAtomically(parser.value("json").toStdString(),
                          playShard(parser, cases, k, n).dump() + "\n");
      return 0;
    }
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const int jobs = std::min<int>(wholeNumber(parser, "jobs", cores, 1),
                                   static_cast<int>(std::max<std::size_t>(cases.size(), 1)));
    json document =
        jobs > 1 ? playInProcesses(arguments, cases.size(), jobs) : playShard(parser, cases, 0, 1);
    document["perception"] = perceptionChoice(parser).c_str();
    document["reasoning"] = !parser.isSet("no-reasoning");
    document["jobs"] = jobs;
    document["seconds"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    document["totals"] = trackingTotals(document.at("results"));
    std::printf("%s", trackingTables(document).c_str());
    if (parser.isSet("json")) {
      writeFileAtomically(parser.value("json").toStdString(), document.dump(1) + "\n");
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "anchorlab eval-tracking: %s\n", e.what());
    return 1;
  }
}

}  // namespace anchorlab::app
