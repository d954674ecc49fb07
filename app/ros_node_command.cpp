// `anchorlab ros`: the anchoring system as a ROS node (built with anchorlab_ros only).
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <optional>
#include <thread>

#include <QCommandLineParser>
#include <signal.h>
#include <sys/types.h>

#include <anchorlab/common/error.hpp>
#include <anchorlab/pipeline/annotation_protocol.hpp>
#include <anchorlab/pipeline/matcher_choice.hpp>
#include <anchorlab/pipeline/perceiving_source.hpp>
#include <anchorlab/pipeline/replay_runner.hpp>
#include <anchorlab/pipeline/run_stats_log.hpp>
#include <anchorlab/ros/node_link.hpp>
#include <anchorlab/ros/ros_topic_source.hpp>

#include "app_options.hpp"
#include "perception_inputs.hpp"
#include "reasoning_inputs.hpp"
#include "ros_inputs.hpp"
#include "ros_topic_options.hpp"

namespace anchorlab::app {
namespace {

std::atomic<bool> g_stop{false};

void onSignal(int /*signal*/) {
  g_stop = true;
}

/// How long the loop waits for a frame before it looks at requests again: a frozen node or a
/// quiet camera still answers the monitor within this.
constexpr double kPollS = 0.05;

struct NodeOptions {
  ros::Kinect2Topics camera;
  ros::AnchorlabTopics topics;
  /// Exit after this long without a frame; ≤ 0: run until SIGINT / SIGTERM.
  double idle_exit_s = 0.0;
  /// Exit when this process is gone (the window that started the node); 0: never.
  pid_t parent = 0;
  /// Where to append the run's figures once a minute (pipeline::RunStatsLog); empty: nowhere.
  std::string stats_path;
};

NodeOptions nodeOptionsFrom(const QCommandLineParser& parser) {
  NodeOptions options;
  options.camera = kinect2TopicsFrom(parser, "qhd");
  options.topics = nodeTopicsFrom(parser.value("namespace").toStdString());
  if (parser.isSet("ros-timeout")) {
    bool ok = false;
    options.idle_exit_s = parser.value("ros-timeout").toDouble(&ok);
    if (!ok || options.idle_exit_s <= 0.0) {
      throw InputError("--ros-timeout: expected seconds > 0");
    }
  }
  if (parser.isSet("parent-pid")) {
    bool ok = false;
    options.parent = static_cast<pid_t>(parser.value("parent-pid").toInt(&ok));
    if (!ok || options.parent <= 0) {
      throw InputError("--parent-pid: expected a process id");
    }
  }
  options.stats_path = parser.value("stats").toStdString();
  return options;
}

bool alive(pid_t pid) {
  return ::kill(pid, 0) == 0 || errno == EPERM;
}

void printWarnings(const std::vector<std::string>& warnings) {
  for (const std::string& warning : warnings) {
    std::fprintf(stderr, "anchorlab ros: warning: %s\n", warning.c_str());
  }
}

/// The node's loop: frames in, snapshots out, annotation requests answered between frames.
int runNode(const QCommandLineParser& parser) {
  const NodeOptions options = nodeOptionsFrom(parser);
  const config::StageParams params = config::readStageParams(configFrom(parser));
  const std::shared_ptr<const anchoring::Matcher> matcher = pipeline::chooseMatcher(
      parser.isSet("matcher") ? parser.value("matcher").toStdString() : params.matcher_choice,
      params.rule_matcher);
  const std::shared_ptr<pipeline::Reasoner> reasoner = reasonerFrom(parser, params.reasoning);

  auto frames = std::make_unique<ros::RosTopicSource>(options.camera);
  ros::RosTopicSource& camera = *frames;
  // A node behind the camera answers for the newest frame, not for one that waited.
  camera.setKeptFrames(1);
  // No timeout of the source's own: the loop polls with waitForFrame.
  pipeline::PerceivingSource perceiving(
      std::move(frames), makePerception(params),
      [](const std::string& warning) { printWarnings({warning}); });
  // Outlines and the camera pose go into each snapshot for monitors.
  perceiving.setFrameViews(true);
  anchoring::AnchoringSystem system(params.anchoring, matcher);
  pipeline::ReplayRunner runner(system);
  runner.setReasoner(reasoner);
  pipeline::AnnotationServer annotation;
  ros::NodeLink link(options.topics);
  std::optional<pipeline::RunStatsLog> stats;
  if (!options.stats_path.empty()) {
    stats.emplace(options.stats_path, 60.0);
  }
  std::printf("anchorlab ros: %s/%s/… → %s/{markers,particles,snapshot}; matcher %s; reasoner %s\n",
              options.camera.base.c_str(), options.camera.resolution.c_str(),
              options.topics.ns.c_str(), matcher->description().c_str(),
              reasoner ? reasoner->description().c_str() : "none");
  std::fflush(stdout);

  int advertised_for = camera.subscriptions();
  std::string status;
  std::size_t processed = 0;
  auto idle_since = std::chrono::steady_clock::now();
  std_msgs::Header last_header;
  std::shared_ptr<const pipeline::Snapshot> last;
  while (!g_stop) {
    if (options.parent > 0 && !alive(options.parent)) {
      // The window that started this node is gone (even if killed): so is its node.
      std::fprintf(stderr, "anchorlab ros: process %d is gone; exiting\n", options.parent);
      break;
    }
    if (camera.subscriptions() != advertised_for) {
      // The master restarted: the camera source subscribed again, so must we.
      link.advertise();
      advertised_for = camera.subscriptions();
      std::fprintf(stderr, "anchorlab ros: master back at %s; advertised again\n",
                   ::ros::master::getURI().c_str());
    }
    for (const pipeline::AnnotationRequest& request : link.takeRequests()) {
      const pipeline::AnnotationReply reply = annotation.handle(request, system);
      link.reply(reply);
      if (reply.snapshot) {
        // The re-decided frame (with the frame's view) for every other listener too: RViz,
        // other monitors.
        link.publish(*reply.snapshot, last_header);
      }
    }
    printWarnings(link.takeWarnings());
    if (camera.status() != status) {
      status = camera.status();
      std::fprintf(stderr, "anchorlab ros: %s\n", status.c_str());
    }
    if (annotation.frozen()) {
      // A monitor is annotating the newest frame: it must stay the newest.
      camera.dropPending();
      std::this_thread::sleep_for(std::chrono::duration<double>(kPollS));
      idle_since = std::chrono::steady_clock::now();
      continue;
    }
    if (!camera.waitForFrame(kPollS)) {
      const double idle_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - idle_since).count();
      if (options.idle_exit_s > 0.0 && idle_s > options.idle_exit_s) {
        std::fprintf(stderr, "anchorlab ros: no frame for %.1f s; exiting\n", idle_s);
        break;
      }
      continue;
    }
    pipeline::PerceptFrame frame;
    if (!perceiving.next(frame)) {
      continue;
    }
    printWarnings(camera.warnings());
    idle_since = std::chrono::steady_clock::now();
    for (const std::string& correction : annotation.beforeFrame(system)) {
      std::printf("anchorlab ros: %s (a decision about an earlier frame)\n", correction.c_str());
    }
    last = runner.process(std::move(frame));
    annotation.afterFrame(runner.lastFrame().percepts, runner.lastDecision(), last);
    printWarnings(last->warnings);
    last_header.stamp = camera.lastStamp().value_or(::ros::Time());
    // Positions are in the parent frame of the camera's /tf_static pose when there is one.
    last_header.frame_id = last->view && last->view->target_frame != "camera"
                               ? last->view->target_frame
                               : camera.lastFrameId();
    link.publish(*last, last_header, camera.lastFrameId());
    ++processed;
    if (stats) {
      stats->add(*last, {{"anchors", static_cast<double>(system.world().anchors().size())},
                         {"refused_requests", static_cast<double>(link.refusedRequests())}});
    }
  }
  std::printf("anchorlab ros: %zu frames processed, %zu anchors\n", processed,
              system.world().anchors().size());
  return 0;
}

}  // namespace

int rosNodeCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Runs the anchoring system headless as a ROS node on the master of ROS_MASTER_URI: "
      "kinect2_bridge's topics in; anchor markers (visualization_msgs/MarkerArray) on "
      "NS/markers, the particles (sensor_msgs/PointCloud2) on NS/particles and each frame's "
      "snapshot (std_msgs/String, resources/schemas/live-snapshot.schema.json) on NS/snapshot "
      "out. A window in monitor mode (anchorlab --monitor) shows it and annotates against it "
      "through NS/annotation/{request,reply}. Stops on Ctrl+C.");
  parser.addHelpOption();
  parser.addPositionalArgument("ros", "The ros verb.");
  parser.addOption(
      {"config", "YAML file laid over the defaults (resources/config/anchorlab.yaml).", "FILE"});
  parser.addOption({"matcher", "Matcher: rule, or a trained model file.", "rule|FILE"});
  addReasoningOptions(parser);
  parser.addOption({"kinect2-base", "Base of the kinect2_bridge topics (default /kinect2).", "NAME",
                    "/kinect2"});
  parser.addOption({"resolution", "kinect2_bridge resolution: sd, qhd (default) or hd.", "RES"});
  parser.addOption(
      {"namespace", "Namespace of the node's topics (default /anchorlab).", "NS", "/anchorlab"});
  parser.addOption({"ros-timeout",
                    "Exit after this many seconds without a frame (default: run until Ctrl+C).",
                    "SECONDS"});
  parser.addOption({"stats",
                    "Append the run's figures to FILE once a minute, a JSON line each (frames, "
                    "skipped frames, per-stage times, resident memory; README \"Soak\").",
                    "FILE"});
  parser.addOption({"parent-pid",
                    "Exit when process PID is gone (the window's own node, anchorlab --ros).",
                    "PID"});
  if (const std::optional<int> exit = parseVerbArguments(parser, arguments, "ros")) {
    return *exit;
  }
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  try {
    return runNode(parser);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "anchorlab ros: %s\n", e.what());
    return 1;
  }
}

}  // namespace anchorlab::app
