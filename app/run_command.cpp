#include "run_command.hpp"

#include <cstdio>
#include <exception>
#include <optional>

#include <QCommandLineParser>

#include <anchorlab/common/atomic_file.hpp>
#include <anchorlab/pipeline/replay_runner.hpp>
#include <anchorlab/pipeline/run_report.hpp>

#include "app_options.hpp"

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
  parser.addOption({"report", "Write the run report (JSON) to FILE.", "FILE"});
  if (const std::optional<int> exit = parseVerbArguments(parser, arguments, "run")) {
    return *exit;
  }
  if (parser.positionalArguments().size() > 1) {
    std::fprintf(stderr, "anchorlab run: unexpected argument '%s'\n",
                 qPrintable(parser.positionalArguments().at(1)));
    return 2;
  }
  try {
    const CommonInputs inputs = loadCommonInputs(parser);
    anchoring::AnchoringSystem system(inputs.params.anchoring, inputs.matcher);
    pipeline::ReplayRunner runner(*inputs.source, system);
    pipeline::RunReportBuilder report(*inputs.source);
    while (!runner.finished()) {
      report.addFrame(*runner.step());
    }
    std::printf("input: %s\nmatcher: %s\n%s\n", inputs.source->name().c_str(),
                system.matcher().description().c_str(),
                pipeline::formatSummary(report.summary()).c_str());
    if (parser.isSet("report")) {
      const std::string path = parser.value("report").toStdString();
      writeFileAtomically(path, report.report().dump(1) + "\n");
      std::printf("report: %s\n", path.c_str());
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "anchorlab run: %s\n", e.what());
    return 1;
  }
}

}  // namespace anchorlab::app
