#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <rosbag/bag.h>
#include <std_msgs/String.h>
#include <unistd.h>

#include <anchorlab/common/error.hpp>
#include <anchorlab/ros/bag_export.hpp>
#include <anchorlab/ros/kinect2_messages.hpp>
#include <anchorlab/ros/rosbag_source.hpp>

#include "ros_test_support.hpp"

namespace anchorlab::ros {
namespace {

struct RosbagTest : ::testing::Test {
  RosbagTest()
      : dir(std::filesystem::temp_directory_path() /
            ("anchorlab-rosbag-" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(dir);
  }
  ~RosbagTest() override { std::filesystem::remove_all(dir); }
  std::string path(const std::string& name) const { return (dir / name).string(); }

  std::filesystem::path dir;
};

TEST_F(RosbagTest, AnExportedScenarioReadsBackFrameForFrameInTheWorldFrame) {
  auto frames = test::shellGameFrames(6);
  ASSERT_EQ(exportBag(*frames, path("shell.bag"), {}), 6u);
  EXPECT_FALSE(std::filesystem::exists(path("shell.bag.part")));

  RosbagSource bag(path("shell.bag"), Kinect2Topics{});
  EXPECT_EQ(bag.kind(), "bag");
  EXPECT_EQ(bag.frameCount(), 6u);
  frames->rewind();
  sensing::RgbdFrame original;
  sensing::RgbdFrame read;
  std::size_t count = 0;
  while (frames->next(original)) {
    ASSERT_TRUE(bag.next(read)) << "frame " << count;
    EXPECT_TRUE(bag.warnings().empty());
    EXPECT_NEAR(read.time_s, original.time_s, 1e-6);  // stamps keep nanoseconds
    EXPECT_EQ(read.target_frame, "world");
    EXPECT_TRUE(read.camera_to_target.isApprox(original.camera_to_target, 1e-9));
    EXPECT_EQ(cv::norm(read.bgr, original.bgr, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(read.depth_mm, original.depth_mm, cv::NORM_INF), 0.0);
    EXPECT_TRUE(read.truth.empty());  // a bag carries no simulator truth
    ++count;
  }
  EXPECT_FALSE(bag.next(read));
  bag.rewind();
  ASSERT_TRUE(bag.next(read));
  EXPECT_NEAR(read.time_s, 0.0, 1e-9);
}

TEST_F(RosbagTest, ABagWithoutTheTopicsSaysWhatItHolds) {
  {
    rosbag::Bag bag(path("chatter.bag"), rosbag::bagmode::Write);
    std_msgs::String hello;
    hello.data = "hello";
    bag.write("/chatter", ::ros::Time(1.0), hello);
  }
  try {
    RosbagSource source(path("chatter.bag"), Kinect2Topics{});
    FAIL() << "accepted a bag without kinect2 topics";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path("chatter.bag")), std::string::npos) << message;
    EXPECT_NE(message.find("/kinect2/qhd/points"), std::string::npos) << message;
    EXPECT_NE(message.find("it holds /chatter"), std::string::npos) << message;
  }
  // The sd topics of a bag written for qhd are missing too.
  auto frames = test::shellGameFrames(1);
  exportBag(*frames, path("qhd.bag"), {});
  EXPECT_THROW(RosbagSource(path("qhd.bag"), Kinect2Topics{"/kinect2", "sd"}), InputError);
  EXPECT_THROW(RosbagSource(path("qhd.bag"), Kinect2Topics{"/kinect2", "4k"}), InputError);
}

TEST_F(RosbagTest, AFileThatIsNotABagIsOneLine) {
  std::ofstream(path("junk.bag")) << "not a bag at all";
  try {
    RosbagSource source(path("junk.bag"), Kinect2Topics{});
    FAIL() << "accepted junk";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path("junk.bag")), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  EXPECT_THROW(RosbagSource(path("absent.bag"), Kinect2Topics{}), InputError);
}

TEST_F(RosbagTest, IncompleteAndBadFramesAreSkippedWithAWarning) {
  auto frames = test::shellGameFrames(3);
  const Kinect2Topics topics;
  {
    rosbag::Bag bag(path("gaps.bag"), rosbag::bagmode::Write);
    sensing::RgbdFrame frame;
    for (int i = 0; frames->next(frame); ++i) {
      const ::ros::Time stamp(1.7e9 + frame.time_s);
      Kinect2Messages m = toMessages(frame, stamp, "cam");
      if (i == 1) {
        m.color.encoding = "mono8";  // frame 1: unreadable
      }
      bag.write(topics.cameraInfo(), stamp, m.info);
      bag.write(topics.color(), stamp, m.color);
      if (i != 0) {
        bag.write(topics.depth(), stamp, m.depth);  // frame 0: no depth image
      }
      bag.write(topics.points(), stamp, m.points);
    }
  }
  RosbagSource source(path("gaps.bag"), topics);
  sensing::RgbdFrame frame;
  ASSERT_TRUE(source.next(frame));
  EXPECT_EQ(frame.target_frame, "camera");  // no pose in this bag
  std::string warnings;
  for (const std::string& w : source.warnings()) {
    warnings += w + "\n";
  }
  EXPECT_NE(warnings.find("lacks some of its four messages"), std::string::npos) << warnings;
  EXPECT_NE(warnings.find("encoding 'mono8'"), std::string::npos) << warnings;
  EXPECT_FALSE(source.next(frame));
}

}  // namespace
}  // namespace anchorlab::ros
