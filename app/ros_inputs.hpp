#pragma once

#include <cstddef>
#include <memory>
#include <optional>

#include <QCommandLineParser>
#include <QStringList>

#include <anchorlab/pipeline/remote_anchoring.hpp>
#include <anchorlab/sensing/frame_source.hpp>

namespace anchorlab::app {

/// Adds --bag and the options of addRosOptions.
void addBagOptions(QCommandLineParser& parser);
/// Adds --ros, --ros-timeout, --kinect2-base and --resolution (the kinect2_bridge topics).
void addRosOptions(QCommandLineParser& parser);

/// Live frames from kinect2_bridge's topics on ROS_MASTER_URI (--ros); the input ends after
/// --ros-timeout seconds without a frame.
std::unique_ptr<sensing::FrameSource> rosFrames(const QCommandLineParser& parser);
/// The frames of the bag at `path` (kinect2_bridge layout), with the topics of `parser`.
/// Throws InputError naming the file, or saying that this build has no ROS.
std::unique_ptr<sensing::FrameSource> bagFramesAt(const std::string& path,
                                                  const QCommandLineParser& parser);

/// `anchorlab record --ros --out OUT.bag`: records the live kinect2_bridge topics and
/// /tf_static of ROS_MASTER_URI to OUT.bag (ros::BagRecorder) until `frames` complete frames,
/// `duration_s` seconds from the first message, --ros-timeout quiet seconds, or SIGINT / SIGTERM
/// (which stop it cleanly, keeping what it wrote), and prints what it recorded. Returns the exit
/// code: 1 when nothing came. Throws InputError naming the bag, or saying that this build has
/// no ROS.
int recordRosBag(const QCommandLineParser& parser, std::optional<std::size_t> frames,
                 std::optional<double> duration_s);

/// `anchorlab export --scenario NAME|FILE --bag OUT.bag [--seed S]`: a simulated scenario
/// written as kinect2_bridge would publish it, so `rosbag play` and RViz show it.
int exportCommand(const QStringList& arguments);

/// `anchorlab ros`: the anchoring system as a ROS node (live topics in; markers, particles and
/// snapshots out; annotation requests answered).
int rosNodeCommand(const QStringList& arguments);

/// The window's monitor mode: the `anchorlab ros` node of namespace `ns` and the camera topics
/// of --kinect2-base / --resolution on ROS_MASTER_URI. Throws InputError in a build without
/// ROS, or for a namespace that does not start with '/'.
std::unique_ptr<pipeline::RemoteAnchoring> monitorLink(const QCommandLineParser& parser,
                                                       const std::string& ns);

}  // namespace anchorlab::app
