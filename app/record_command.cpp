#include "record_command.hpp"

#include <chrono>
#include <cstdio>
#include <exception>
#include <optional>

#include <QCommandLineParser>

#include <anchorlab/cloud/pcd_sequence_writer.hpp>
#include <anchorlab/common/error.hpp>
#include <anchorlab/sim/builtin_scenarios.hpp>
#include <anchorlab/sim/scenario_frame_source.hpp>

#include "app_options.hpp"
#include "ros_inputs.hpp"

namespace anchorlab::app {
namespace {

struct Limits {
  std::optional<std::size_t> frames;
  std::optional<double> duration_s;
};

Limits readLimits(const QCommandLineParser& parser) {
  Limits limits;
  bool ok = false;
  if (parser.isSet("frames") && parser.isSet("duration")) {
    throw InputError("give --frames or --duration, not both");
  }
  if (parser.isSet("frames")) {
    const qulonglong frames = parser.value("frames").toULongLong(&ok);
    if (!ok || frames < 1) {
      throw InputError("--frames: expected a whole number ≥ 1, got '" +
                       parser.value("frames").toStdString() + "'");
    }
    limits.frames = static_cast<std::size_t>(frames);
  }
  if (parser.isSet("duration")) {
    const double duration = parser.value("duration").toDouble(&ok);
    if (!ok || !(duration >= 0.0)) {
      throw InputError("--duration: expected seconds ≥ 0, got '" +
                       parser.value("duration").toStdString() + "'");
    }
    limits.duration_s = duration;
  }
  return limits;
}

/// record --ros: the live topics to the bag --out.
int recordRos(const QCommandLineParser& parser) {
  for (const char* option : {"scenario", "seed", "camera", "force"}) {
    if (parser.isSet(option)) {
      std::fprintf(stderr, "anchorlab record: --%s does not apply to --ros\n", option);
      return 2;
    }
  }
  if (!parser.isSet("out")) {
    std::fprintf(stderr, "anchorlab record: --ros needs --out OUT.bag\n");
    return 2;
  }
  try {
    const Limits limits = readLimits(parser);
    if (limits.duration_s && *limits.duration_s <= 0.0) {
      throw InputError("--duration: with --ros, expected seconds > 0");
    }
    return recordRosBag(parser, limits.frames, limits.duration_s);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "anchorlab record: %s\n", e.what());
    return 1;
  }
}

}  // namespace

int recordCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Renders a simulated scenario and records it as a sequence directory in PCL's own "
      "formats: frame_NNNNNN.pcd (organized XYZRGBA, binary compressed), frame_NNNNNN.png "
      "(colour), frame_NNNNNN_depth.png (16-bit, mm), camera.yaml and frames.csv. It opens in "
      "pcl_viewer and plays back as a sequence (README \"Recorded sequences\"). With --ros it "
      "records the live kinect2_bridge topics and /tf_static to the rosbag --out instead, "
      "until --frames, --duration (seconds from the first message), --ros-timeout quiet "
      "seconds or Ctrl+C.");
  parser.addHelpOption();
  parser.addPositionalArgument("record", "The record verb.");
  parser.addOption({"scenario", "A shipped scenario by name, or a scenario file.", "NAME|FILE"});
  parser.addOption({"seed", "Overrides the scenario's seed (shuffles, jitter, noise).", "S"});
  parser.addOption({"camera",
                    "Overrides the scenario's Kinect2 stream: sd (512×424) or qhd (960×540).",
                    "sd|qhd"});
  parser.addOption(
      {"out", "The sequence directory (created when absent); with --ros, the bag.", "DIR|BAG"});
  parser.addOption({"frames", "Record the first N frames only.", "N"});
  parser.addOption({"duration", "Record the frames from 0 to S seconds only.", "S"});
  parser.addOption({"force",
                    "Write into a non-empty directory that is not an anchorlab sequence (its "
                    "other files stay)."});
  addRosOptions(parser);
  if (const std::optional<int> exit = parseVerbArguments(parser, arguments, "record")) {
    return *exit;
  }
  if (parser.positionalArguments().size() > 1) {
    std::fprintf(stderr, "anchorlab record: unexpected argument '%s'\n",
                 qPrintable(parser.positionalArguments().at(1)));
    return 2;
  }
  if (parser.isSet("ros")) {
    return recordRos(parser);
  }
  for (const char* option : {"ros-timeout", "kinect2-base", "resolution"}) {
    if (parser.isSet(option)) {
      std::fprintf(stderr, "anchorlab record: --%s applies to --ros only\n", option);
      return 2;
    }
  }
  if (!parser.isSet("scenario") || !parser.isSet("out")) {
    std::fprintf(stderr,
                 "anchorlab record: --scenario and --out are required (see anchorlab record "
                 "--help)\n");
    return 2;
  }
  try {
    const Limits limits = readLimits(parser);
    const std::optional<std::uint64_t> seed = seedFrom(parser);
    sim::Scenario scenario = sim::resolveScenario(parser.value("scenario").toStdString());
    if (parser.isSet("camera")) {
      const QString camera = parser.value("camera");
      if (camera != "sd" && camera != "qhd") {
        throw InputError("--camera: expected sd or qhd, got '" + camera.toStdString() + "'");
      }
      scenario.camera_preset = camera.toStdString();
    }
    sim::ScenarioFrameSource source(scenario, seed);
    const std::string dir = parser.value("out").toStdString();
    std::optional<cloud::PcdSequenceWriter> writer;
    try {
      writer.emplace(dir, cloud::PcdSequenceWriter::Params{source.name(), scenario.fps,
                                                           parser.isSet("force")});
    } catch (const InputError& e) {
      throw InputError(std::string(e.what()) +
                       (parser.isSet("force") ? "" : " (--force writes into it anyway)"));
    }
    std::chrono::steady_clock::duration writing{};
    sensing::RgbdFrame frame;
    double last_time_s = 0.0;
    while ((!limits.frames || writer->frameCount() < *limits.frames) && source.next(frame)) {
      if (limits.duration_s && frame.time_s > *limits.duration_s + 1e-9) {
        break;
      }
      const auto start = std::chrono::steady_clock::now();
      writer->write(frame);
      writing += std::chrono::steady_clock::now() - start;
      last_time_s = frame.time_s;
    }
    const std::size_t frames = writer->frameCount();
    const double ms = std::chrono::duration<double, std::milli>(writing).count();
    std::printf("input: %s (seed %llu, %s %d×%d)\n", source.name().c_str(),
                static_cast<unsigned long long>(source.player().seed()),
                scenario.camera_preset.c_str(), frame.intrinsics.width, frame.intrinsics.height);
    std::printf(
        "recorded %zu frames (0 to %.3f s) to %s: %llu bytes, %llu a frame, %.1f ms a "
        "frame to write\n",
        frames, last_time_s, dir.c_str(), static_cast<unsigned long long>(writer->byteCount()),
        static_cast<unsigned long long>(frames ? writer->byteCount() / frames : 0),
        frames ? ms / static_cast<double>(frames) : 0.0);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "anchorlab record: %s\n", e.what());
    return 1;
  }
}

}  // namespace anchorlab::app
