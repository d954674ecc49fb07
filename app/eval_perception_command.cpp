#include "eval_perception_command.hpp"

#include <cstdio>
#include <exception>
#include <memory>
#include <optional>

#include <QCommandLineParser>
#include <nlohmann/json.hpp>

#include <anchorlab/cloud/naive_segmenter.hpp>
#include <anchorlab/cloud/organized_segmenter.hpp>
#include <anchorlab/common/atomic_file.hpp>
#include <anchorlab/common/error.hpp>
#include <anchorlab/config/stage_params.hpp>
#include <anchorlab/perception/segmentation_quality.hpp>
#include <anchorlab/sim/scenario_frame_source.hpp>

#include "app_options.hpp"

namespace anchorlab::app {
namespace {

struct ScenarioScore {
  std::string name;
  perception::SegmentationQuality quality;
  double total_ms = 0.0;
};

std::unique_ptr<perception::Segmenter> makeSegmenter(const std::string& kind,
                                                     const config::StageParams& params) {
  if (kind == "organized") {
    return std::make_unique<cloud::OrganizedSegmenter>(params.segmentation);
  }
  if (kind == "naive") {
    return std::make_unique<cloud::NaiveSegmenter>(
        cloud::NaiveSegmenter::Params::like(params.segmentation));
  }
  throw InputError("--segmenter: expected organized or naive, got '" + kind + "'");
}

ScenarioScore scoreScenario(const sim::Scenario& scenario, const perception::Segmenter& segmenter,
                            std::optional<std::uint64_t> seed, std::size_t every,
                            const perception::QualityParams& quality) {
  const sim::ScenarioFrameSource source(scenario, seed);
  ScenarioScore score;
  // A shipped scenario by its name, a file by its path.
  score.name = scenario.source.rfind("builtin:", 0) == 0 ? scenario.name : scenario.source;
  sensing::RgbdFrame frame;
  for (std::size_t i = 0; i < source.frameCount(); i += every) {
    source.renderFrame(i, frame);
    const perception::SegmentationResult result = segmenter.segment(frame);
    for (const auto& stage : result.stage_ms) {
      score.total_ms += stage.second;
    }
    score.quality += perception::scoreSegmentation(frame, result.segments, quality);
  }
  return score;
}

void printRow(const ScenarioScore& score) {
  const perception::SegmentationQuality& q = score.quality;
  std::printf("%-20s %6zu %8zu %7.1f%% %6zu %6zu %6zu %6zu %8zu %6.3f %8.1f\n", score.name.c_str(),
              q.frames, q.expected, 100.0 * q.foundFraction(), q.split, q.missed, q.poor, q.merged,
              q.spurious, q.meanIou(), q.frames ? score.total_ms / q.frames : 0.0);
}

nlohmann::json toJson(const ScenarioScore& score) {
  const perception::SegmentationQuality& q = score.quality;
  return {{"scenario", score.name},
          {"frames", q.frames},
          {"expected", q.expected},
          {"found", q.found},
          {"found_fraction", q.foundFraction()},
          {"split", q.split},
          {"missed", q.missed},
          {"poor", q.poor},
          {"merged", q.merged},
          {"spurious", q.spurious},
          {"segments", q.segments},
          {"mean_iou", q.meanIou()},
          {"ms_per_frame", q.frames ? score.total_ms / q.frames : 0.0}};
}

}  // namespace

int evalPerceptionCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Segments simulated scenarios and scores the segments against the simulator's truth. An "
      "object at least 70 % visible is found when exactly one segment holds ≥ 10 % of its "
      "pixels and that segment's mask overlaps it with IoU ≥ 0.7; split when two or more "
      "segments hold it, missed when none does, poor when the one segment's IoU is lower. A "
      "segment holding two or more objects is merged; one that is mostly background, spurious.");
  parser.addHelpOption();
  parser.addPositionalArgument("eval-perception", "The eval-perception verb.");
  parser.addOption({"scenario",
                    "A shipped scenario by name, a scenario file, or 'all' (the "
                    "default). May be given more than once.",
                    "NAME|FILE|all"});
  parser.addOption({"seed", "Overrides the scenarios' seeds.", "S"});
  parser.addOption({"every", "Score every N-th frame (default 1: all).", "N", "1"});
  parser.addOption({"segmenter",
                    "organized (the default: PCL's organized pipeline) or naive "
                    "(voxel grid, RANSAC, k-d tree clustering).",
                    "organized|naive", "organized"});
  parser.addOption({"config", "YAML file laid over the defaults.", "FILE"});
  parser.addOption({"json", "Also write the figures as JSON to FILE.", "FILE"});
  if (const std::optional<int> exit = parseVerbArguments(parser, arguments, "eval-perception")) {
    return *exit;
  }
  try {
    const config::Config config = configFrom(parser);
    const config::StageParams params = config::readStageParams(config);
    bool ok = false;
    const int every = parser.value("every").toInt(&ok);
    if (!ok || every < 1) {
      throw InputError("--every: expected a whole number ≥ 1");
    }
    const std::optional<std::uint64_t> seed = seedFrom(parser);
    const std::vector<sim::Scenario> scenarios =
        scenariosFrom(parser.isSet("scenario") ? parser.values("scenario") : QStringList{"all"});
    const std::unique_ptr<perception::Segmenter> segmenter =
        makeSegmenter(parser.value("segmenter").toStdString(), params);
    std::printf("segmenter: %s\n", segmenter->name().c_str());
    std::printf("%-20s %6s %8s %8s %6s %6s %6s %6s %8s %6s %8s\n", "scenario", "frames", "expected",
                "found", "split", "missed", "poor", "merged", "spurious", "IoU", "ms/frame");
    ScenarioScore total;
    total.name = "all";
    nlohmann::json rows = nlohmann::json::array();
    for (const sim::Scenario& scenario : scenarios) {
      const ScenarioScore score =
          scoreScenario(scenario, *segmenter, seed, static_cast<std::size_t>(every), {});
      printRow(score);
      rows.push_back(toJson(score));
      total.quality += score.quality;
      total.total_ms += score.total_ms;
    }
    printRow(total);
    if (parser.isSet("json")) {
      const nlohmann::json document = {{"segmenter", segmenter->name()},
                                       {"every", every},
                                       {"scenarios", rows},
                                       {"total", toJson(total)}};
      writeFileAtomically(parser.value("json").toStdString(), document.dump(1) + "\n");
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "anchorlab eval-perception: %s\n", e.what());
    return 1;
  }
}

}  // namespace anchorlab::app
