#include "boundary_command.hpp"

#include <cstdio>
#include <exception>
#include <filesystem>
#include <optional>

#include <QCommandLineParser>

#include <anchorlab/common/error.hpp>
#include <anchorlab/config/stage_params.hpp>
#include <anchorlab/learning/decision_boundary.hpp>
#include <anchorlab/pipeline/matcher_choice.hpp>

#include "app_options.hpp"

namespace anchorlab::app {

int boundaryCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Draws a matcher's decision boundary as a PNG: its score over position similarity (x) × "
      "time similarity (y) with class, colour and size similarity fixed, green where it "
      "matches, red where not, the 0 contour in black.");
  parser.addHelpOption();
  parser.addPositionalArgument("boundary", "The boundary verb.");
  parser.addOption({"matcher",
                    "A model file, 'default' (the shipped model) or 'rule' (default: "
                    "matching.model of the configuration).",
                    "MODEL|default|rule"});
  parser.addOption({"out", "The picture to write (PNG).", "FILE.png"});
  parser.addOption({"fixed",
                    "The class, colour and size similarities of every point (default 0.95).", "S",
                    "0.95"});
  parser.addOption({"position-min", "Left end of the position axis (default 0.5).", "X", "0.5"});
  parser.addOption({"config", "YAML file laid over the defaults.", "FILE"});
  if (const std::optional<int> exit = parseVerbArguments(parser, arguments, "boundary")) {
    return *exit;
  }
  try {
    if (!parser.isSet("out")) {
      throw InputError("--out is required (see anchorlab boundary --help)");
    }
    learning::DecisionBoundary::Params params;
    bool ok = false;
    params.fixed_similarity = parser.value("fixed").toDouble(&ok);
    if (!ok || params.fixed_similarity < 0.0 || params.fixed_similarity > 1.0) {
      throw InputError("--fixed: expected a similarity in [0, 1], got '" +
                       parser.value("fixed").toStdString() + "'");
    }
    params.position_min = parser.value("position-min").toDouble(&ok);
    if (!ok || params.position_min < 0.0 || params.position_min >= 1.0) {
      throw InputError("--position-min: expected a similarity in [0, 1), got '" +
                       parser.value("position-min").toStdString() + "'");
    }
    const config::StageParams stage = config::readStageParams(configFrom(parser));
    const std::string choice =
        parser.isSet("matcher") ? parser.value("matcher").toStdString() : stage.matcher_choice;
    const std::shared_ptr<const anchoring::Matcher> matcher =
        pipeline::chooseMatcher(choice, stage.rule_matcher);
    const std::string out = parser.value("out").toStdString();
    // The picture is narrow: the matcher's name and kind, without its file and feature list.
    std::string kind = matcher->description();
    kind =
        kind.substr(0, kind.find("), ") == std::string::npos ? kind.size() : kind.find("), ") + 1);
    const std::string title = (choice == "default" || choice == "rule"
                                   ? choice
                                   : std::filesystem::path(choice).filename().string()) +
                              ": " + kind;
    learning::DecisionBoundary(params).writePng(*matcher, title, out);
    std::printf("drew %s to %s\n", matcher->description().c_str(), out.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "anchorlab boundary: %s\n", e.what());
    return 1;
  }
}

}  // namespace anchorlab::app
