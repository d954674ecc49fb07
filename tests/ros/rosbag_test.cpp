#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <rosbag/bag.h>
#include <std_msgs/String.h>
#include <unistd.h>

#include <anchorlab/common/error.hpp>
#include <anchorlab/ros/bag_export.hpp>
#include <anchorlab/ros/bag_structure.hpp>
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

TEST_F(RosbagTest, ABagCutInTheMiddleOfAChunkIsRefusedBeforeRosbagReadsIt) {
  auto frames = test::shellGameFrames(4);
  BagExportParams params;
  params.compress = false;
  exportBag(*frames, path("whole.bag"), params);
  EXPECT_EQ(bagStructureProblem(path("whole.bag")), "");
  params.compress = true;
  exportBag(*frames, path("lz4.bag"), params);
  EXPECT_EQ(bagStructureProblem(path("lz4.bag")), "");
  {
    // bz2, as `rosbag record --bz2` writes it.
    rosbag::Bag bag(path("bz2.bag"), rosbag::bagmode::Write);
    bag.setCompression(rosbag::compression::BZ2);
    std_msgs::String hello;
    hello.data = "hello";
    for (int i = 0; i < 50; ++i) {
      bag.write("/chatter", ::ros::Time(1.0 + i), hello);
    }
  }
  EXPECT_EQ(bagStructureProblem(path("bz2.bag")), "");
  // Cut halfway: inside the first chunk (a recording killed before it closed its bag).
  const auto size = std::filesystem::file_size(path("whole.bag"));
  std::filesystem::copy_file(path("whole.bag"), path("cut.bag"));
  std::filesystem::resize_file(path("cut.bag"), size / 2);
  try {
    RosbagSource source(path("cut.bag"), Kinect2Topics{});
    FAIL() << "played a bag cut in a chunk";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path("cut.bag") + ": not a readable rosbag ("),
              std::string::npos)
        << e.what();
  }
}

TEST_F(RosbagTest, LengthsThatOverrunTheirRecordAreRefused) {
  // The fuzzer's finding: a connection record whose field is longer than its header made
  // rosbag_storage read past its buffer (ros::Header::parse).
  const std::string finding =
      std::string(ANCHORLAB_SOURCE_DIR) + "/tests/fuzz/corpus/rosbag/finding-header-overflow.bag";
  EXPECT_NE(bagStructureProblem(finding), "");
  EXPECT_THROW(RosbagSource(finding, Kinect2Topics{}), InputError);
  // Bytes of a one-frame bag's index changed, every 8th of its last 200: refused or read,
  // never a crash (under ASan too).
  auto frames = test::shellGameFrames(1);
  BagExportParams params;
  params.compress = false;
  exportBag(*frames, path("small.bag"), params);
  std::ifstream in(path("small.bag"), std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  for (std::size_t at = bytes.size() - 200; at < bytes.size(); at += 8) {
    std::string damaged = bytes;
    damaged[at] = static_cast<char>(damaged[at] ^ 0x5a);
    std::ofstream(path("damaged.bag"), std::ios::binary | std::ios::trunc) << damaged;
    try {
      RosbagSource source(path("damaged.bag"), Kinect2Topics{});
      sensing::RgbdFrame frame;
      while (source.next(frame)) {
      }
    } catch (const InputError&) {
    }
  }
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
