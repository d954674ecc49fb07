// Recording live topics against a real roscore on a free loopback port, with `rosbag play` of a
// bag exported from the shell game as the camera: the recorded bag holds the played frames as
// they were; stop(), a master restart and the timeout; a bag that cannot be written.
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <future>
#include <iterator>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/PointCloud2.h>

#include <anchorlab/common/error.hpp>
#include <anchorlab/ros/bag_export.hpp>
#include <anchorlab/ros/bag_recorder.hpp>
#include <anchorlab/ros/rosbag_source.hpp>

#include "child_process.hpp"
#include "ros_master.hpp"
#include "ros_test_support.hpp"

namespace anchorlab::ros {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kExported = 8;

class BagRecorderTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("anchorlab-ros-record-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    port_ = test::useLoopbackMaster(dir_);
    auto frames = test::shellGameFrames(kExported);
    exportBag(*frames, original().string(), BagExportParams{});
    startMaster();
  }
  static void TearDownTestSuite() {
    roscore_.reset();
    fs::remove_all(dir_);
  }

  static fs::path original() { return dir_ / "original.bag"; }
  static void startMaster() {
    roscore_ = std::make_unique<test::ChildProcess>(
        std::vector<std::string>{"roscore", "-p", std::to_string(port_)}, log());
  }
  static std::string log() { return (dir_ / "ros.log").string(); }
  /// The player waits until the recorder is connected on every topic (`--wait-for-subscribers`;
  /// a fixed `-d 1` lost the first frames on a loaded machine), and stays after the last message
  /// (`-k`) until the test ends it: on exit it drops the clouds it has not sent yet, which under
  /// load were the last four.
  static std::unique_ptr<test::ChildProcess> play() {
    return std::make_unique<test::ChildProcess>(
        std::vector<std::string>{"rosbag", "play", "-q", "-k", "--wait-for-subscribers", "-r",
                                 "0.25", original().string()},
        log());
  }

  static fs::path dir_;
  static int port_;
  static std::unique_ptr<test::ChildProcess> roscore_;
};

fs::path BagRecorderTest::dir_;
int BagRecorderTest::port_ = 0;
std::unique_ptr<test::ChildProcess> BagRecorderTest::roscore_;

/// Header stamp and bag (receipt) time of each cloud in the bag at `path`.
std::vector<std::pair<::ros::Time, ::ros::Time>> cloudTimes(const fs::path& path) {
  rosbag::Bag bag(path.string(), rosbag::bagmode::Read);
  std::vector<std::pair<::ros::Time, ::ros::Time>> times;
  for (const rosbag::MessageInstance& m :
       rosbag::View(bag, rosbag::TopicQuery(Kinect2Topics{}.points()))) {
    times.emplace_back(m.instantiate<sensor_msgs::PointCloud2>()->header.stamp, m.getTime());
  }
  return times;
}

bool sameBytes(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && a.isContinuous() && b.isContinuous() &&
         std::memcmp(a.data, b.data, a.total() * a.elemSize()) == 0;
}

TEST_F(BagRecorderTest, RecordsThePlayedFramesAsTheyWere) {
  const fs::path recorded = dir_ / "recorded.bag";
  BagRecorderParams params;
  params.max_frames = kExported;
  params.timeout_s = 60.0;
  BagRecorder recorder(recorded.string(), params);
  auto recording = std::async(std::launch::async, [&] { return recorder.record(); });
  ASSERT_TRUE(test::waitFor(
      [&] { return recorder.status().find("(no publisher)") != std::string::npos; }, 30))
      << recorder.status();
  auto player = play();
  if (recording.wait_for(std::chrono::seconds(60)) != std::future_status::ready) {
    const std::string status = recorder.status();
    recorder.stop();
    const BagRecording partial = recording.get();
    std::string warnings;
    for (const std::string& w : partial.warnings) {
      warnings += "\n  " + w;
    }
    FAIL() << "after 60 s: " << status << "; " << partial.frames << " frames, " << partial.messages
           << " messages" << warnings;
  }
  const BagRecording result = recording.get();
  player.reset();

  EXPECT_EQ(result.frames, kExported);
  EXPECT_EQ(result.ended, std::to_string(kExported) + " frames, as asked");
  // The four messages of each frame, and the camera pose once.
  EXPECT_EQ(result.messages, kExported * 4 + 1);
  EXPECT_EQ(result.path, recorded.string());
  EXPECT_EQ(result.bytes, fs::file_size(recorded));
  EXPECT_FALSE(fs::exists(recorded.string() + ".active"));
  EXPECT_TRUE(result.warnings.empty()) << result.warnings.front();

  // Header stamps as published; bag times are when they came, as `rosbag record` writes them.
  const auto played = cloudTimes(original());
  const auto kept = cloudTimes(recorded);
  ASSERT_EQ(kept.size(), kExported);
  for (std::size_t i = 0; i < kept.size(); ++i) {
    EXPECT_EQ(kept[i].first, played[i].first) << i;
    EXPECT_GT(kept[i].second, kept[i].first + ::ros::Duration(3600.0)) << i;
  }

  RosbagSource before(original().string(), Kinect2Topics{});
  RosbagSource after(recorded.string(), Kinect2Topics{});
  EXPECT_EQ(after.frameCount(), kExported);
  sensing::RgbdFrame a;
  sensing::RgbdFrame b;
  for (std::size_t i = 0; i < kExported; ++i) {
    ASSERT_TRUE(before.next(a));
    ASSERT_TRUE(after.next(b)) << i;
    EXPECT_EQ(b.time_s, a.time_s) << i;
    EXPECT_EQ(b.target_frame, "world") << i;
    EXPECT_TRUE(b.camera_to_target.isApprox(a.camera_to_target, 1e-12)) << i;
    EXPECT_EQ(b.intrinsics.fx, a.intrinsics.fx) << i;
    EXPECT_EQ(b.intrinsics.cx, a.intrinsics.cx) << i;
    EXPECT_TRUE(sameBytes(b.bgr, a.bgr)) << i;
    EXPECT_TRUE(sameBytes(b.depth_mm, a.depth_mm)) << i;
    EXPECT_TRUE(sameBytes(b.points, a.points)) << i;  // NaNs included
  }
  EXPECT_FALSE(after.next(b));
}

TEST_F(BagRecorderTest, SubscribesAgainAfterAMasterRestartAndStopsWhenTold) {
  const fs::path recorded = dir_ / "stopped.bag";
  BagRecorderParams params;
  params.timeout_s = 60.0;
  BagRecorder recorder(recorded.string(), params);
  auto recording = std::async(std::launch::async, [&] { return recorder.record(); });
  ASSERT_TRUE(test::waitFor([&] { return recorder.subscriptions() == 1; }, 30))
      << recorder.status();

  roscore_.reset();
  ASSERT_TRUE(
      test::waitFor([&] { return recorder.status().find("waiting for the ROS master") == 0; }, 10))
      << recorder.status();
  startMaster();
  ASSERT_TRUE(test::waitFor([&] { return recorder.subscriptions() == 2; }, 30))
      << recorder.status();
  ASSERT_TRUE(test::waitFor(
      [&] { return recorder.status().find("(no publisher)") != std::string::npos; }, 10))
      << recorder.status();

  auto player = play();
  ASSERT_TRUE(test::waitFor([&] { return recorder.status() == "recording"; }, 30))
      << recorder.status();
  recorder.stop();
  ASSERT_EQ(recording.wait_for(std::chrono::seconds(5)), std::future_status::ready);
  const BagRecording result = recording.get();
  player.reset();

  EXPECT_EQ(result.ended, "stopped");
  EXPECT_GE(result.frames, 1u);
  EXPECT_FALSE(fs::exists(recorded.string() + ".active"));
  // A closed bag, whose complete frames are the ones counted.
  RosbagSource after(recorded.string(), Kinect2Topics{});
  sensing::RgbdFrame frame;
  std::size_t frames = 0;
  while (after.next(frame)) {
    ++frames;
  }
  EXPECT_EQ(frames, result.frames);
}

TEST_F(BagRecorderTest, WithoutMessagesItSaysWhatItWaitedForAndLeavesNoBag) {
  const fs::path quiet = dir_ / "quiet.bag";
  std::ofstream(quiet) << "an older file";
  BagRecorderParams params;
  params.timeout_s = 1.5;
  BagRecorder recorder(quiet.string(), params);
  const BagRecording result = recorder.record();
  EXPECT_EQ(result.ended,
            "nothing came for 1.5 s (waiting for /kinect2/qhd/points (no publisher))");
  EXPECT_EQ(result.messages, 0u);
  EXPECT_TRUE(result.path.empty());
  EXPECT_FALSE(fs::exists(quiet.string() + ".active"));
  std::ifstream kept(quiet);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(kept), {}), "an older file");
}

TEST(BagRecorder, ABagThatCannotBeWrittenIsAnInputErrorNamingIt) {
  const std::string path = "/nonexistent-anchorlab-folder/out.bag";
  try {
    BagRecorder recorder(path, BagRecorderParams{});
    FAIL() << "opened " << path;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace anchorlab::ros
