// The ROS inputs of the command line in a build without Debian's ROS 1 packages: they say so.
#include <cstdio>

#include <anchorlab/common/error.hpp>

#include "ros_inputs.hpp"

namespace anchorlab::app {
namespace {

constexpr const char* kNoRos =
    "this anchorlab was built without ROS (install Debian's ROS 1 packages, see "
    "packaging/debian-packages.txt, and rebuild)";

}  // namespace

void addBagOptions(QCommandLineParser& parser) {
  parser.addOption({"bag", "A rosbag to play (needs a build with ROS).", "FILE"});
  addRosOptions(parser);
}

void addRosOptions(QCommandLineParser& parser) {
  parser.addOption({"ros", "Live kinect2_bridge topics (needs a build with ROS)."});
  parser.addOption(
      {"ros-timeout", "With --ros: seconds without a frame that end it.", "SECONDS", "10"});
  parser.addOption({"kinect2-base", "Base of the kinect2_bridge topics.", "NAME", "/kinect2"});
  parser.addOption({"resolution", "kinect2_bridge resolution: sd, qhd or hd.", "RES"});
}

std::unique_ptr<sensing::FrameSource> rosFrames(const QCommandLineParser& /*parser*/) {
  throw InputError(std::string("--ros: ") + kNoRos);
}

int recordRosBag(const QCommandLineParser& /*parser*/, std::optional<std::size_t> /*frames*/,
                 std::optional<double> /*duration_s*/) {
  throw InputError(std::string("--ros: ") + kNoRos);
}

std::unique_ptr<sensing::FrameSource> bagFramesAt(const std::string& /*path*/,
                                                  const QCommandLineParser& /*parser*/) {
  throw InputError(std::string("--bag: ") + kNoRos);
}

int exportCommand(const QStringList& /*arguments*/) {
  std::fprintf(stderr, "anchorlab export: %s\n", kNoRos);
  return 1;
}

std::unique_ptr<pipeline::RemoteAnchoring> monitorLink(const QCommandLineParser& /*parser*/,
                                                       const std::string& /*ns*/) {
  throw InputError(std::string("--monitor: ") + kNoRos);
}

int rosNodeCommand(const QStringList& /*arguments*/) {
  std::fprintf(stderr, "anchorlab ros: %s\n", kNoRos);
  return 1;
}

}  // namespace anchorlab::app
