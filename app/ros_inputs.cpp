// The ROS inputs of the command line, in builds with anchorlab_ros (ros_inputs_missing.cpp
// stands in otherwise).
#include "ros_inputs.hpp"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <exception>
#include <optional>

#include <anchorlab/common/error.hpp>
#include <anchorlab/ros/bag_export.hpp>
#include <anchorlab/ros/bag_recorder.hpp>
#include <anchorlab/ros/monitor_link.hpp>
#include <anchorlab/ros/ros_topic_source.hpp>
#include <anchorlab/ros/rosbag_source.hpp>
#include <anchorlab/sim/builtin_scenarios.hpp>
#include <anchorlab/sim/scenario_frame_source.hpp>

#include "app_options.hpp"
#include "ros_topic_options.hpp"

namespace anchorlab::app {

ros::Kinect2Topics kinect2TopicsFrom(const QCommandLineParser& parser,
                                     const std::string& resolution) {
  ros::Kinect2Topics topics;
  topics.base = parser.value("kinect2-base").toStdString();
  topics.resolution =
      parser.isSet("resolution") ? parser.value("resolution").toStdString() : resolution;
  topics.check();
  return topics;
}

ros::AnchorlabTopics nodeTopicsFrom(const std::string& ns) {
  if (ns.empty() || ns.front() != '/') {
    throw InputError("--namespace: expected a name starting with '/', got '" + ns + "'");
  }
  ros::AnchorlabTopics topics;
  topics.ns = ns;
  return topics;
}

namespace {

double rosTimeoutFrom(const QCommandLineParser& parser) {
  bool ok = false;
  const double timeout_s = parser.value("ros-timeout").toDouble(&ok);
  if (!ok || timeout_s <= 0.0) {
    throw InputError("--ros-timeout: expected seconds > 0");
  }
  return timeout_s;
}

/// The recorder SIGINT and SIGTERM stop; a lock-free atomic, so the handler may read it.
std::atomic<ros::BagRecorder*> g_stopped_by_signal{nullptr};

extern "C" void stopRecording(int /*signal*/) {
  if (ros::BagRecorder* recorder = g_stopped_by_signal.load()) {
    recorder->stop();
  }
}

/// While it lives, Ctrl+C (SIGINT) and SIGTERM stop `recorder` instead of killing the process,
/// so the bag is closed with what it holds; the previous handlers come back afterwards.
class StopOnSignals {
 public:
  explicit StopOnSignals(ros::BagRecorder& recorder) {
    g_stopped_by_signal = &recorder;
    struct sigaction action {};
    action.sa_handler = stopRecording;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &previous_int_);
    sigaction(SIGTERM, &action, &previous_term_);
  }
  ~StopOnSignals() {
    sigaction(SIGINT, &previous_int_, nullptr);
    sigaction(SIGTERM, &previous_term_, nullptr);
    g_stopped_by_signal = nullptr;
  }
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;

 private:
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

}  // namespace

void addBagOptions(QCommandLineParser& parser) {
  parser.addOption({"bag",
                    "A rosbag in kinect2_bridge layout (cloud, colour and depth images, camera "
                    "info; a camera pose on /tf_static) to play instead of a scenario.",
                    "FILE"});
  addRosOptions(parser);
}

void addRosOptions(QCommandLineParser& parser) {
  parser.addOption({"ros",
                    "Live frames from kinect2_bridge's topics on the ROS master of "
                    "ROS_MASTER_URI instead of a scenario."});
  parser.addOption({"ros-timeout",
                    "With --ros: the input ends after this many seconds without a frame "
                    "(record: without a message; default 10).",
                    "SECONDS", "10"});
  parser.addOption({"kinect2-base", "Base of the kinect2_bridge topics (default /kinect2).", "NAME",
                    "/kinect2"});
  parser.addOption({"resolution", "kinect2_bridge resolution: sd, qhd (default) or hd.", "RES"});
}

std::unique_ptr<sensing::FrameSource> rosFrames(const QCommandLineParser& parser) {
  auto source = std::make_unique<ros::RosTopicSource>(kinect2TopicsFrom(parser, "qhd"));
  source->setTimeout(rosTimeoutFrom(parser));
  // Behind the camera, take the newest frame rather than a queue of older ones (the skipped
  // frames are counted in the run's summary and the window's status bar).
  source->setKeptFrames(1);
  return source;
}

int recordRosBag(const QCommandLineParser& parser, std::optional<std::size_t> frames,
                 std::optional<double> duration_s) {
  ros::BagRecorderParams params;
  params.topics = kinect2TopicsFrom(parser, "qhd");
  params.timeout_s = rosTimeoutFrom(parser);
  params.max_frames = frames.value_or(0);
  params.max_duration_s = duration_s.value_or(0.0);
  const std::string out = parser.value("out").toStdString();
  ros::BagRecorder recorder(out, params);
  const StopOnSignals stop_on_signals(recorder);
  std::fprintf(stderr, "anchorlab record: recording %s/%s/… and %s to %s (Ctrl+C stops)\n",
               params.topics.base.c_str(), params.topics.resolution.c_str(),
               ros::Kinect2Topics::kTfStatic, out.c_str());
  const ros::BagRecording recording = recorder.record([](const std::string& status) {
    std::fprintf(stderr, "anchorlab record: %s\n", status.c_str());
  });
  for (const std::string& warning : recording.warnings) {
    std::fprintf(stderr, "warning: %s\n", warning.c_str());
  }
  if (recording.messages == 0) {
    std::fprintf(stderr, "anchorlab record: nothing recorded, no bag written: %s\n",
                 recording.ended.c_str());
    return 1;
  }
  std::printf(
      "recorded %zu frames, %zu messages to %s: %llu bytes, %.1f ms a frame to write; "
      "ended: %s\n",
      recording.frames, recording.messages, recording.path.c_str(),
      static_cast<unsigned long long>(recording.bytes),
      recording.frames ? 1000.0 * recording.writing_s / recording.frames : 0.0,
      recording.ended.c_str());
  return 0;
}

std::unique_ptr<sensing::FrameSource> bagFramesAt(const std::string& path,
                                                  const QCommandLineParser& parser) {
  return std::make_unique<ros::RosbagSource>(path, kinect2TopicsFrom(parser, "qhd"));
}

std::unique_ptr<pipeline::RemoteAnchoring> monitorLink(const QCommandLineParser& parser,
                                                       const std::string& ns) {
  return std::make_unique<ros::MonitorLink>(nodeTopicsFrom(ns), kinect2TopicsFrom(parser, "qhd"));
}

int exportCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Writes a simulated scenario as a rosbag in kinect2_bridge layout: per frame the organized "
      "cloud, the registered colour and depth images and the camera info on "
      "BASE/RES/{points,image_color_rect,image_depth_rect,camera_info}, and the camera's pose "
      "on /tf_static. `rosbag play` and RViz show it; `anchorlab run --bag` plays it.");
  parser.addHelpOption();
  parser.addPositionalArgument("export", "The export verb.");
  parser.addOption({"scenario", "A shipped scenario by name, or a scenario file.", "NAME|FILE"});
  parser.addOption({"seed", "Overrides the scenario's seed.", "S"});
  parser.addOption({"bag", "The bag to write (replaced when it exists).", "OUT.bag"});
  parser.addOption({"kinect2-base", "Base of the topics (default /kinect2).", "NAME", "/kinect2"});
  parser.addOption({"frames", "Write only the first N frames.", "N"});
  parser.addOption({"uncompressed", "Write without LZ4 chunk compression."});
  parser.addOption({"resolution",
                    "Resolution in the topic names (default: the scenario camera's, sd or qhd).",
                    "RES"});
  if (const std::optional<int> exit = parseVerbArguments(parser, arguments, "export")) {
    return *exit;
  }
  try {
    if (!parser.isSet("scenario") || !parser.isSet("bag")) {
      throw InputError("--scenario and --bag are required (see anchorlab export --help)");
    }
    const std::optional<std::uint64_t> seed = seedFrom(parser);
    sim::Scenario scenario = sim::resolveScenario(parser.value("scenario").toStdString());
    ros::BagExportParams params;
    params.topics = kinect2TopicsFrom(parser, scenario.camera_preset);
    params.compress = !parser.isSet("uncompressed");
    if (parser.isSet("frames")) {
      bool ok = false;
      params.max_frames = parser.value("frames").toULongLong(&ok);
      if (!ok || params.max_frames == 0) {
        throw InputError("--frames: expected a whole number ≥ 1");
      }
    }
    sim::ScenarioFrameSource frames(std::move(scenario), seed);
    const std::string out = parser.value("bag").toStdString();
    const std::size_t written = ros::exportBag(frames, out, params);
    std::printf("wrote %zu frames of %s to %s on %s/%s/…\n", written, frames.name().c_str(),
                out.c_str(), params.topics.base.c_str(), params.topics.resolution.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "anchorlab export: %s\n", e.what());
    return 1;
  }
}

}  // namespace anchorlab::app
