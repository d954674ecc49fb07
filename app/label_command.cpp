#include "label_command.hpp"

#include <cstdio>
#include <exception>
#include <optional>

#include <QCommandLineParser>

#include <anchorlab/common/error.hpp>
#include <anchorlab/config/stage_params.hpp>
#include <anchorlab/learning/oracle_labeller.hpp>
#include <anchorlab/pipeline/matcher_choice.hpp>
#include <anchorlab/pipeline/scenario_source.hpp>
#include <anchorlab/sim/scenario_variants.hpp>

#include "app_options.hpp"
#include "reasoning_inputs.hpp"

namespace anchorlab::app {

int labelCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Plays simulated scenarios and labels every acquire / re-acquire decision as the "
      "annotation view would, with the simulator's truth as the annotator: the true anchor of "
      "a percept 1, the other candidates 0. Writes a label store (SQLite).");
  parser.addHelpOption();
  parser.addPositionalArgument("label", "The label verb.");
  parser.addOption({"scenario",
                    "A shipped scenario by name, a scenario file, or 'all' (every "
                    "shipped scenario). May be given more than once.",
                    "NAME|FILE|all"});
  parser.addOption({"variants",
                    "Randomised variants of each scenario (colours, poses, light, "
                    "seeds); variant 0 is the scenario itself. Default 1.",
                    "N", "1"});
  parser.addOption({"seed", "Overrides the scenarios' seeds.", "S"});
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
    if (!parser.isSet("scenario") || !parser.isSet("out")) {
      throw InputError("--scenario and --out are required (see anchorlab label --help)");
    }
    bool ok = false;
    const int variants = parser.value("variants").toInt(&ok);
    if (!ok || variants < 1) {
      throw InputError("--variants: expected a whole number ≥ 1");
    }
    const std::optional<std::uint64_t> seed = seedFrom(parser);
    const config::StageParams params = config::readStageParams(configFrom(parser));
    std::vector<sim::Scenario> scenarios = scenariosFrom(parser.values("scenario"));
    // The candidates the view would show are ranked by the matcher in use.
    const std::shared_ptr<const anchoring::Matcher> matcher = pipeline::chooseMatcher(
        parser.isSet("matcher") ? parser.value("matcher").toStdString() : params.matcher_choice,
        params.rule_matcher);
    learning::LabelStore store = learning::LabelStore::open(parser.value("out").toStdString());
    const learning::OracleLabeller labeller({}, params.anchoring, matcher);
    learning::OracleLabeller::Counts total;
    for (sim::Scenario& scenario : scenarios) {
      if (seed) {
        scenario.seed = *seed;  // the variants derive their seeds from the scenario's
      }
      for (int v = 0; v < variants; ++v) {
        const sim::Scenario variant = sim::scenarioVariant(scenario, static_cast<std::uint64_t>(v));
        pipeline::ScenarioSource source(variant, std::nullopt, params.oracle);
        const std::string session = variant.name + " seed " + std::to_string(variant.seed);
        // A fresh reasoner per variant, as a run of it would have.
        const std::shared_ptr<pipeline::Reasoner> reasoner = reasonerFrom(parser, params.reasoning);
        const auto counts = labeller.label(source, store, session, reasoner.get());
        std::printf(
            "%-28s %4zu frames %5zu decisions %6zu pairs (%zu positive, %zu reappearances)\n",
            session.c_str(), counts.frames, counts.decisions, counts.rows, counts.positives,
            counts.reappearances);
        total.frames += counts.frames;
        total.decisions += counts.decisions;
        total.rows += counts.rows;
        total.positives += counts.positives;
        total.reappearances += counts.reappearances;
      }
    }
    std::printf("added %zu decisions, %zu pairs (%zu positive) to %s, which now holds %zu pairs\n",
                total.decisions, total.rows, total.positives, store.path().c_str(),
                store.rowCount());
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
