// A recorded sequence reads back exactly, in PCL's and OpenCV's own formats.
#include <fstream>

#include <opencv2/imgcodecs.hpp>
#include <pcl/io/pcd_io.h>

#include <anchorlab/cloud/pcd_sequence_source.hpp>
#include <anchorlab/cloud/pcd_sequence_writer.hpp>
#include <anchorlab/common/error.hpp>

#include "sequence_test_support.hpp"

namespace anchorlab::cloud {
namespace {

using test::SequenceTest;

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::uint64_t directoryBytes(const test::fs::path& dir) {
  std::uint64_t total = 0;
  for (const auto& entry : test::fs::directory_iterator(dir)) {
    total += entry.file_size();
  }
  return total;
}

TEST_F(SequenceTest, RecordingReadsBackExactly) {
  const std::vector<sensing::RgbdFrame> frames = test::shellGameFrames(3);
  PcdSequenceWriter writer(path("seq"), {"builtin:shell-game", 30.0, false});
  std::uint64_t bytes = 0;
  for (const sensing::RgbdFrame& frame : frames) {
    bytes += writer.write(frame);
  }
  EXPECT_EQ(writer.frameCount(), 3u);
  EXPECT_EQ(writer.byteCount(), directoryBytes(root_ / "seq"));
  EXPECT_LT(bytes, writer.byteCount());  // camera.yaml and the index header come on top

  PcdSequenceSource source(path("seq"), {});
  EXPECT_TRUE(source.isRecording());
  EXPECT_EQ(source.kind(), "sequence");
  EXPECT_EQ(source.frameCount(), 3u);
  EXPECT_EQ(source.timeRule(), "frames.csv");
  sensing::RgbdFrame read;
  for (const sensing::RgbdFrame& frame : frames) {
    ASSERT_TRUE(source.next(read));
    EXPECT_TRUE(source.warnings().empty()) << source.warnings().front();
    EXPECT_EQ(read.time_s, frame.time_s);
    EXPECT_TRUE(test::sameBytes(read.bgr, frame.bgr));
    EXPECT_TRUE(test::sameBytes(read.depth_mm, frame.depth_mm));
    std::size_t valid = 0;
    EXPECT_TRUE(test::samePoints(read.points, frame.points, &valid));
    EXPECT_GT(valid, read.points.total() / 2);
    EXPECT_EQ(read.intrinsics.width, frame.intrinsics.width);
    EXPECT_EQ(read.intrinsics.height, frame.intrinsics.height);
    EXPECT_EQ(read.intrinsics.fx, frame.intrinsics.fx);
    EXPECT_EQ(read.intrinsics.fy, frame.intrinsics.fy);
    EXPECT_EQ(read.intrinsics.cx, frame.intrinsics.cx);
    EXPECT_EQ(read.intrinsics.cy, frame.intrinsics.cy);
    EXPECT_EQ(read.camera_to_target.matrix(), frame.camera_to_target.matrix());
    EXPECT_EQ(read.target_frame, "world");
    EXPECT_TRUE(read.truth.empty());
  }
  EXPECT_FALSE(source.next(read));
  source.rewind();
  ASSERT_TRUE(source.next(read));
  EXPECT_EQ(read.time_s, frames[0].time_s);
}

TEST_F(SequenceTest, FilesAreInPclAndOpenCvFormats) {
  const std::vector<sensing::RgbdFrame> frames = test::shellGameFrames(1);
  PcdSequenceWriter(path("seq"), {"x", 30.0, false}).write(frames[0]);
  pcl::PointCloud<pcl::PointXYZRGBA> cloud;
  ASSERT_EQ(pcl::io::loadPCDFile(path("seq/frame_000000.pcd"), cloud), 0);
  EXPECT_EQ(cloud.width, 512u);
  EXPECT_EQ(cloud.height, 424u);
  EXPECT_TRUE(cloud.isOrganized());
  EXPECT_FALSE(cloud.is_dense);
  EXPECT_EQ(cloud.sensor_origin_, Eigen::Vector4f::Zero());
  EXPECT_TRUE(cloud.sensor_orientation_.isApprox(Eigen::Quaternionf::Identity()));
  const cv::Vec3b colour = frames[0].bgr.at<cv::Vec3b>(200, 250);
  EXPECT_EQ(cloud.at(250, 200).b, colour[0]);
  EXPECT_EQ(cloud.at(250, 200).r, colour[2]);
  EXPECT_NE(readText(path("seq/frame_000000.pcd")).find("DATA binary_compressed"),
            std::string::npos);
  EXPECT_TRUE(test::sameBytes(cv::imread(path("seq/frame_000000.png"), cv::IMREAD_UNCHANGED),
                              frames[0].bgr));
  EXPECT_TRUE(test::sameBytes(cv::imread(path("seq/frame_000000_depth.png"), cv::IMREAD_UNCHANGED),
                              frames[0].depth_mm));
  const std::string index = readText(path("seq/frames.csv"));
  EXPECT_EQ(index, "index,time_s,file\n0,0,frame_000000.pcd\n");
  const SequenceCamera camera = readCameraFile(path("seq/camera.yaml"));
  EXPECT_EQ(camera.fps, 30.0);
  EXPECT_EQ(camera.source, "x");
  EXPECT_EQ(camera.intrinsics.fx, frames[0].intrinsics.fx);
}

TEST_F(SequenceTest, DepthComesFromThePointsWhenTheFrameHasNone) {
  sensing::RgbdFrame frame = test::shellGameFrames(1)[0];
  const cv::Mat depth = frame.depth_mm;
  frame.depth_mm = cv::Mat();
  PcdSequenceWriter(path("seq"), {}).write(frame);
  const cv::Mat written = cv::imread(path("seq/frame_000000_depth.png"), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(written.type(), CV_16UC1);
  // The renderer rounds the same z to millimetres.
  EXPECT_LE(cv::norm(written, depth, cv::NORM_INF), 1.0);
}

TEST_F(SequenceTest, RefusesAForeignDirectoryUnlessForced) {
  test::fs::create_directories(path("mine"));
  writeText(path("mine/notes.txt"), "keep me");
  try {
    PcdSequenceWriter writer(path("mine"), {});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path("mine")), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not an anchorlab sequence"), std::string::npos);
  }
  PcdSequenceWriter forced(path("mine"), {"", 0.0, true});
  forced.write(test::shellGameFrames(1)[0]);
  EXPECT_EQ(readText(path("mine/notes.txt")), "keep me");
  EXPECT_TRUE(PcdSequenceWriter::isSequenceDirectory(path("mine")));
  writeText(path("file"), "x");
  EXPECT_THROW(PcdSequenceWriter(path("file"), {}), InputError);
}

TEST_F(SequenceTest, ANewRecordingReplacesTheOldOne) {
  const std::vector<sensing::RgbdFrame> frames = test::shellGameFrames(3);
  {
    PcdSequenceWriter writer(path("seq"), {});
    for (const sensing::RgbdFrame& frame : frames) {
      writer.write(frame);
    }
  }
  PcdSequenceWriter(path("seq"), {}).write(frames[2]);
  EXPECT_FALSE(test::fs::exists(path("seq/frame_000001.pcd")));
  EXPECT_FALSE(test::fs::exists(path("seq/frame_000002_depth.png")));
  PcdSequenceSource source(path("seq"), {});
  EXPECT_EQ(source.frameCount(), 1u);
}

TEST_F(SequenceTest, OneCameraPerSequence) {
  std::vector<sensing::RgbdFrame> frames = test::shellGameFrames(2);
  PcdSequenceWriter writer(path("seq"), {});
  writer.write(frames[0]);
  frames[1].intrinsics.fx += 1.0;
  EXPECT_THROW(writer.write(frames[1]), InputError);
  frames[1] = frames[0];
  frames[1].points = cv::Mat(4, 4, CV_32FC3);
  EXPECT_THROW(writer.write(frames[1]), InputError);
}

TEST_F(SequenceTest, BadCameraFilesNameTheField) {
  const std::vector<sensing::RgbdFrame> frames = test::shellGameFrames(1);
  PcdSequenceWriter(path("seq"), {}).write(frames[0]);
  const std::string good = readText(path("seq/camera.yaml"));
  const auto expectError = [&](const std::string& text, const std::string& message) {
    writeText(path("seq/camera.yaml"), text);
    try {
      PcdSequenceSource source(path("seq"), {});
      ADD_FAILURE() << "expected InputError for " << message;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path("seq/camera.yaml") + message), std::string::npos)
          << e.what();
    }
  };
  const auto replaced = [&good](const std::string& from, const std::string& to) {
    std::string text = good;
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  expectError(replaced("  fx: ", "  fy_: "), ": intrinsics.fx: missing");
  expectError(replaced("  width: 512", "  width: wide"), ": intrinsics.width: expected a whole");
  expectError(replaced("version: 1", "version: 7"), ": version: 7 is not one");
  expectError(replaced("    - [0, 0, 0, 1]", "    - [0, 0, 1]"),
              ": camera_to_target.matrix: expected 4 rows of 4 numbers");
  expectError("fps: [", ":1: invalid YAML");
}

TEST_F(SequenceTest, AnIndexRowCutShortIsLeftOut) {
  const std::vector<sensing::RgbdFrame> frames = test::shellGameFrames(2);
  {
    PcdSequenceWriter writer(path("seq"), {});
    writer.write(frames[0]);
    writer.write(frames[1]);
  }
  std::ofstream(path("seq/frames.csv"), std::ios::app) << "2,0.0";
  PcdSequenceSource source(path("seq"), {});
  EXPECT_EQ(source.frameCount(), 2u);
  sensing::RgbdFrame frame;
  ASSERT_TRUE(source.next(frame));
  ASSERT_EQ(source.warnings().size(), 1u);
  EXPECT_EQ(source.warnings()[0],
            path("seq/frames.csv") + ":4: incomplete last row (a write cut short), left out");
  ASSERT_TRUE(source.next(frame));
  EXPECT_TRUE(source.warnings().empty());
}

}  // namespace
}  // namespace anchorlab::cloud
