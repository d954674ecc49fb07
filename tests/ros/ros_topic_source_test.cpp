// Live topics against a real roscore on a free loopback port: a bag exported from the shell game
// played by `rosbag play` arrives as frames; the source says what it waits for without a master,
// and subscribes again when the master restarts.
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>

#include <ros/init.h>
#include <ros/master.h>

#include <anchorlab/ros/bag_export.hpp>
#include <anchorlab/ros/ros_topic_source.hpp>

#include "child_process.hpp"
#include "ros_master.hpp"
#include "ros_test_support.hpp"

namespace anchorlab::ros {
namespace {

using test::waitFor;

TEST(RosTopicSource, FramesFromRosbagPlayAndARestartedMaster) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("anchorlab-ros-live-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const int port = test::useLoopbackMaster(dir);
  const std::string uri = "http://127.0.0.1:" + std::to_string(port);

  // The player waits until the source is connected on the four topics (nothing is latched; a
  // fixed `-d 1` lost every frame on a loaded machine), and stays after the last message (`-k`):
  // on exit it drops the 16 MB clouds it has not sent. `-r 0.25` leaves them time to cross. Two
  // short bags of the shell game, the second stamped later (a camera that went on).
  auto frames = test::shellGameFrames(8);
  BagExportParams params;
  exportBag(*frames, (dir / "first.bag").string(), params);
  params.start_s += 100;
  exportBag(*frames, (dir / "second.bag").string(), params);
  const std::string log = (dir / "ros.log").string();
  const Kinect2Topics topics;
  const auto play = [&](const std::string& bag) {
    return std::make_unique<test::ChildProcess>(
        std::vector<std::string>{"rosbag", "play", "-q", "-k", "--wait-for-subscribers", "-r",
                                 "0.25", (dir / bag).string(), "--topics", topics.points(),
                                 topics.color(), topics.depth(), topics.cameraInfo()},
        log);
  };

  RosTopicSource source(Kinect2Topics{});
  source.setTimeout(30.0);
  ASSERT_TRUE(waitFor([&] { return source.status().find("waiting for the ROS master") == 0; }, 5))
      << source.status();
  EXPECT_NE(source.status().find(uri), std::string::npos) << source.status();

  auto roscore = std::make_unique<test::ChildProcess>(
      std::vector<std::string>{"roscore", "-p", std::to_string(port)}, log);
  ASSERT_TRUE(waitFor([&] { return source.subscriptions() == 1; }, 30)) << source.status();
  ASSERT_TRUE(
      waitFor([&] { return source.status().find("(no publisher)") != std::string::npos; }, 5))
      << source.status();

  auto player = play("first.bag");
  sensing::RgbdFrame frame;
  ASSERT_TRUE(source.next(frame)) << (source.warnings().empty() ? "" : source.warnings().back());
  EXPECT_EQ(frame.bgr.cols, 960);
  EXPECT_EQ(frame.points.rows, 540);
  EXPECT_GT(frame.intrinsics.fx, 0.0);
  EXPECT_EQ(frame.target_frame, "camera");
  const double first_time = frame.time_s;
  ASSERT_TRUE(source.next(frame));
  EXPECT_GT(frame.time_s, first_time);
  player.reset();

  // The master goes away and comes back: the source subscribes again and frames flow.
  roscore.reset();
  ASSERT_TRUE(waitFor([&] { return source.status().find("waiting for the ROS master") == 0; }, 10))
      << source.status();
  roscore = std::make_unique<test::ChildProcess>(
      std::vector<std::string>{"roscore", "-p", std::to_string(port)}, log);
  ASSERT_TRUE(waitFor([&] { return source.subscriptions() == 2; }, 30)) << source.status();
  player = play("second.bag");
  // Frames of the first bag still kept come first; then the second bag's, 100 s on.
  bool second_bag = false;
  for (int i = 0; i < 12 && !second_bag; ++i) {
    ASSERT_TRUE(source.next(frame)) << (source.warnings().empty() ? "" : source.warnings().back());
    second_bag = frame.time_s > 99.0;
  }
  EXPECT_TRUE(second_bag);

  source.stop();
  EXPECT_FALSE(source.next(frame));
  player.reset();
  roscore.reset();
  std::filesystem::remove_all(dir);
}

// A consumer slower than the camera gets the newest frame, not a queue of old ones, and the
// source counts what it skipped.
TEST(RosTopicSource, ABehindConsumerGetsTheNewestFrameAndTheSkippedCount) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("anchorlab-ros-skip-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  // roscpp reads the master's address once per process: after the test above, its master's
  // port is the one to serve again.
  int port = 0;
  if (::ros::isInitialized()) {
    const std::string uri = ::ros::master::getURI();
    port = std::stoi(uri.substr(uri.rfind(':') + 1));
    ::setenv("ROS_HOME", dir.c_str(), 1);
    ::setenv("ROS_LOG_DIR", dir.c_str(), 1);
  } else {
    port = test::useLoopbackMaster(dir);
  }
  auto frames = test::shellGameFrames(6);
  exportBag(*frames, (dir / "six.bag").string(), BagExportParams{});
  const std::string log = (dir / "ros.log").string();
  const Kinect2Topics topics;
  auto roscore = std::make_unique<test::ChildProcess>(
      std::vector<std::string>{"roscore", "-p", std::to_string(port)}, log);
  RosTopicSource source(Kinect2Topics{});
  source.setKeptFrames(1);
  source.setTimeout(2.0);
  ASSERT_TRUE(waitFor([&] { return source.subscriptions() == 1; }, 30)) << source.status();
  auto player = std::make_unique<test::ChildProcess>(
      std::vector<std::string>{"rosbag", "play", "-q", "-k", "--wait-for-subscribers", "-r", "0.25",
                               (dir / "six.bag").string(), "--topics", topics.points(),
                               topics.color(), topics.depth(), topics.cameraInfo()},
      log);
  // Nothing is taken while the six frames come: five are dropped for the newer ones.
  ASSERT_TRUE(waitFor([&] { return source.skippedFrames() == 5; }, 60)) << source.status();
  sensing::RgbdFrame frame;
  ASSERT_TRUE(source.next(frame));
  EXPECT_EQ(source.skippedFrames(), 5u);
  // Only the newest was kept: nothing is left to take.
  EXPECT_FALSE(source.next(frame));
  source.stop();
  player.reset();
  roscore.reset();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace anchorlab::ros
