#include "run_command.hpp"

#include <cstdio>
#include <exception>
#include <optional>

#include <QCommandLineParser>

#include <anchorlab/common/atomic_file.hpp>
#include <anchorlab/common/error.hpp>
#include <anchorlab/pipeline/mot_export.hpp>
#include <anchorlab/pipeline/replay_runner.hpp>
#include <anchorlab/pipeline/run_report.hpp>

#include "app_options.hpp"
#include "query_printer.hpp"
#include "reasoning_inputs.hpp"

namespace anchorlab::app {

int runCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Plays a simulated scenario or a percept sequence headless through the anchoring system, "
      "prints a summary and "
      "writes a run report (resources/schemas/run-report.schema.json).");
  parser.addHelpOption();
  parser.addPositionalArgument("run", "The run verb.");
  addCommonOptions(parser);
  addReasoningOptions(parser);
  parser.addOption({"report", "Write the run report (JSON) to FILE.", "FILE"});
  parser.addOption({"mot",
                    "Write the hypotheses in MOTChallenge text format to FILE (one line per "
                    "percept: frame,id,bb_left,bb_top,bb_width,bb_height,conf,x,y,z) and the "
                    "anchor of each id to FILE.ids.csv. Turns on the frame views for the boxes.",
                    "FILE"});
  parser.addOption({"mot-truth",
                    "Write the ground truth in the same format to FILE (id = the object's index "
                    "in the sorted truth ids + 1) and the object of each id to FILE.ids.csv.",
                    "FILE"});
  parser.addOption({"query",
                    "Ask the reasoner GOAL (e.g. 'under(block-1, C)'; anchor ids may be written "
                    "bare) at --query-at and print every answer with its probability. "
                    "Repeatable.",
                    "GOAL"});
  parser.addOption({"query-at",
                    "Stream time of the --query answers: the first frame at or after SECONDS "
                    "(default: the last frame).",
                    "SECONDS"});
  if (const std::optional<int> exit = parseVerbArguments(parser, arguments, "run")) {
    return *exit;
  }
  if (parser.positionalArguments().size() > 1) {
    std::fprintf(stderr, "anchorlab run: unexpected argument '%s'\n",
                 qPrintable(parser.positionalArguments().at(1)));
    return 2;
  }
  try {
    const QStringList goals = parser.values("query");
    std::optional<double> query_at;
    if (parser.isSet("query-at")) {
      bool ok = false;
      query_at = parser.value("query-at").toDouble(&ok);
      if (!ok || !(*query_at >= 0.0)) {
        throw InputError("--query-at: expected seconds ≥ 0, got '" +
                         parser.value("query-at").toStdString() + "'");
      }
    }
    if (parser.isSet("query-at") && goals.isEmpty()) {
      throw InputError("--query-at needs a --query");
    }
    const CommonInputs inputs = loadCommonInputs(parser);
    if (parser.isSet("mot-truth") && inputs.source->truthIds().empty()) {
      throw InputError("--mot-truth: " + inputs.source->name() + " has no ground truth");
    }
    // The boxes of the hypotheses are the percepts' outline boxes, which only the frame views
    // carry; they cost a few milliseconds a frame, so only a run that exports pays for them.
    inputs.source->setFrameViews(parser.isSet("mot"));
    inputs.source->setTruthDetail(parser.isSet("mot-truth"));
    const std::shared_ptr<pipeline::Reasoner> reasoner =
        reasonerFrom(parser, inputs.params.reasoning);
    if (!goals.isEmpty() && !reasoner) {
      throw InputError("--query needs the reasoner, which is off");
    }
    anchoring::AnchoringSystem system(inputs.params.anchoring, inputs.matcher);
    pipeline::ReplayRunner runner(*inputs.source, system);
    runner.setReasoner(reasoner);
    pipeline::RunReportBuilder report(*inputs.source);
    pipeline::MotExport mot(inputs.source->truthIds());
    QueryPrinter queries(goals, query_at);
    std::string reasoner_status = runner.reasoner() ? runner.reasoner()->description() : "none";
    double last_time_s = 0.0;
    while (!runner.finished()) {
      const std::shared_ptr<const pipeline::Snapshot> snapshot = runner.step();
      for (const std::string& warning : snapshot->warnings) {
        std::fprintf(stderr, "anchorlab: warning: %s\n", warning.c_str());
      }
      report.addFrame(*snapshot);
      mot.addFrame(*snapshot);
      queries.afterFrame(runner, snapshot->time_s);
      reasoner_status = snapshot->reasoner;
      last_time_s = snapshot->time_s;
    }
    queries.atEnd(runner, last_time_s);
    report.setQueries(queries.answers());
    std::printf("input: %s\nmatcher: %s\nreasoner: %s\n%s\n", inputs.source->name().c_str(),
                system.matcher().description().c_str(), reasoner_status.c_str(),
                pipeline::formatSummary(report.summary()).c_str());
    if (parser.isSet("report")) {
      const std::string path = parser.value("report").toStdString();
      writeFileAtomically(path, report.report().dump(1) + "\n");
      std::printf("report: %s\n", path.c_str());
    }
    if (parser.isSet("mot")) {
      const std::string path = parser.value("mot").toStdString();
      writeFileAtomically(path, mot.hypotheses());
      writeFileAtomically(path + ".ids.csv", mot.trackIds());
      std::printf("mot: %s (ids: %s.ids.csv)\n", path.c_str(), path.c_str());
    }
    if (parser.isSet("mot-truth")) {
      const std::string path = parser.value("mot-truth").toStdString();
      writeFileAtomically(path, mot.truth());
      writeFileAtomically(path + ".ids.csv", mot.truthIds());
      std::printf("mot truth: %s (ids: %s.ids.csv)\n", path.c_str(), path.c_str());
    }
    return queries.failed() ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "anchorlab run: %s\n", e.what());
    return 1;
  }
}

}  // namespace anchorlab::app
