// Directories of PCD files as other tools write them, and every kind of bad frame.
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

// A tilted plane 1–2 m away seen by a 64×48 pinhole camera (fx 60, fy 62, cx 31.5, cy 23.7),
// coloured by pixel, with a hole of no returns; `shade` changes the colours from file to file.
pcl::PointCloud<pcl::PointXYZRGB> syntheticCloud(int shade) {
  pcl::PointCloud<pcl::PointXYZRGB> cloud(64, 48);
  for (int v = 0; v < 48; ++v) {
    for (int u = 0; u < 64; ++u) {
      pcl::PointXYZRGB& p = cloud.at(u, v);
      const float z = 1.0f + 0.01f * u + 0.005f * v;
      p.x = (u - 31.5f) * z / 60.0f;
      p.y = (v - 23.7f) * z / 62.0f;
      p.z = z;
      p.r = static_cast<std::uint8_t>(u * 4);
      p.g = static_cast<std::uint8_t>(v * 5);
      p.b = static_cast<std::uint8_t>(shade);
      if (u > 10 && u < 20 && v > 10 && v < 15) {
        p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
      }
    }
  }
  cloud.is_dense = false;
  return cloud;
}

std::string headOf(const std::string& path, std::size_t bytes) {
  std::ifstream in(path, std::ios::binary);
  std::string text(bytes, '\0');
  in.read(text.data(), static_cast<std::streamsize>(bytes));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string errorOf(const std::string& dir) {
  try {
    PcdSequenceSource source(dir, {});
    sensing::RgbdFrame frame;
    while (source.next(frame)) {
    }
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST_F(SequenceTest, PlainPcdDirectoryPlaysInNaturalOrder) {
  // Binary, ASCII and compressed, XYZRGB: as pcl::io writes them for other tools.
  ASSERT_EQ(pcl::io::savePCDFileBinary(path("cloud_10.pcd"), syntheticCloud(10)), 0);
  ASSERT_EQ(pcl::io::savePCDFileASCII(path("cloud_9.pcd"), syntheticCloud(9)), 0);
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(path("cloud_12.pcd"), syntheticCloud(12)), 0);
  writeText(path("notes.txt"), "not a frame");
  PcdSequenceSource source(root_.string(), {15.0});
  EXPECT_FALSE(source.isRecording());
  EXPECT_EQ(source.frameCount(), 3u);
  EXPECT_EQ(source.timeRule(), "frame numbers in the file names at 15 fps");
  const int shades[] = {9, 10, 12};
  const double times[] = {0.0, 1.0 / 15.0, 3.0 / 15.0};  // cloud_11 is not there: a gap
  for (int i = 0; i < 3; ++i) {
    sensing::RgbdFrame frame;
    ASSERT_TRUE(source.next(frame));
    EXPECT_TRUE(source.warnings().empty()) << source.warnings().front();
    EXPECT_DOUBLE_EQ(frame.time_s, times[i]);
    ASSERT_EQ(frame.bgr.size(), cv::Size(64, 48));
    EXPECT_EQ(frame.bgr.at<cv::Vec3b>(30, 40), cv::Vec3b(shades[i], 150, 160));
    EXPECT_TRUE(std::isnan(frame.points.at<cv::Vec3f>(12, 15)[2]));
    EXPECT_EQ(frame.depth_mm.at<std::uint16_t>(12, 15), 0);
    EXPECT_EQ(frame.depth_mm.at<std::uint16_t>(0, 0), 1000);
    EXPECT_EQ(frame.target_frame, "camera");
    EXPECT_TRUE(frame.camera_to_target.matrix().isIdentity());
    EXPECT_NEAR(frame.intrinsics.fx, 60.0, 1e-3);
    EXPECT_NEAR(frame.intrinsics.fy, 62.0, 1e-3);
    EXPECT_NEAR(frame.intrinsics.cx, 31.5, 1e-3);
    EXPECT_NEAR(frame.intrinsics.cy, 23.7, 1e-3);
    EXPECT_EQ(frame.intrinsics.width, 64);
  }
  ASSERT_TRUE(source.intrinsicsEstimate().has_value());
  EXPECT_LT(source.intrinsicsEstimate()->rms_px, 1e-4);
  sensing::RgbdFrame frame;
  EXPECT_FALSE(source.next(frame));
}

TEST_F(SequenceTest, XyzrgbaCloudsWithDateTimeNamesPlay) {
  pcl::PointCloud<pcl::PointXYZRGBA> cloud;
  pcl::copyPointCloud(syntheticCloud(7), cloud);
  ASSERT_EQ(pcl::io::savePCDFileBinary(path("frame_20120101T101010.123456.pcd"), cloud), 0);
  ASSERT_EQ(pcl::io::savePCDFileBinary(path("frame_20120101T101011.023456.pcd"), cloud), 0);
  PcdSequenceSource source(root_.string(), {});
  EXPECT_EQ(source.timeRule(), "date-time in the file names");
  sensing::RgbdFrame frame;
  ASSERT_TRUE(source.next(frame));
  ASSERT_TRUE(source.next(frame));
  EXPECT_NEAR(frame.time_s, 0.9, 1e-9);
  EXPECT_EQ(frame.bgr.at<cv::Vec3b>(30, 40), cv::Vec3b(7, 150, 160));
}

TEST_F(SequenceTest, BadFramesAreSkippedWithAWarningNamingTheFile) {
  const auto save = [this](const std::string& name) {
    ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed(path(name), syntheticCloud(1)), 0);
  };
  save("f_0.pcd");
  save("f_1.pcd");
  // Truncated: half of a compressed file.
  const std::string whole = headOf(path("f_1.pcd"), 1 << 20);
  writeText(path("f_1.pcd"), whole.substr(0, whole.size() / 2));
  // Wrong fields: x y z only.
  pcl::PointCloud<pcl::PointXYZ> xyz;
  pcl::copyPointCloud(syntheticCloud(1), xyz);
  ASSERT_EQ(pcl::io::savePCDFileBinary(path("f_2.pcd"), xyz), 0);
  // Unorganized: the same points in one row.
  pcl::PointCloud<pcl::PointXYZRGB> row = syntheticCloud(1);
  row.width = static_cast<std::uint32_t>(row.size());
  row.height = 1;
  ASSERT_EQ(pcl::io::savePCDFileBinary(path("f_3.pcd"), row), 0);
  // Not a PCD file at all, and an uncompressed one cut short.
  writeText(path("f_4.pcd"), "PNG? no, just text\n");
  save("f_5.pcd");
  ASSERT_EQ(pcl::io::savePCDFileBinary(path("f_6.pcd"), syntheticCloud(1)), 0);
  writeText(path("f_6.pcd"), headOf(path("f_6.pcd"), 2000));
  save("f_7.pcd");

  PcdSequenceSource source(root_.string(), {});
  EXPECT_EQ(source.frameCount(), 8u);
  std::vector<std::string> warnings;
  std::vector<double> times;
  sensing::RgbdFrame frame;
  while (source.next(frame)) {
    times.push_back(frame.time_s);
    warnings.insert(warnings.end(), source.warnings().begin(), source.warnings().end());
  }
  EXPECT_EQ(times, (std::vector<double>{0.0, 5.0 / 30.0, 7.0 / 30.0}));
  const std::vector<std::string> expected = {
      path("f_1.pcd") + ": truncated: ",
      path("f_2.pcd") + ": wrong fields (x y z): no rgb or rgba field, skipped",
      path("f_3.pcd") + ": unorganized cloud (3072×1); a frame needs an organized one",
      path("f_4.pcd") + ": not a readable PCD file (no DATA line)", path("f_6.pcd") + ": truncated: "};
  ASSERT_EQ(warnings.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(warnings[i].rfind(expected[i], 0), 0u) << warnings[i];
    EXPECT_EQ(warnings[i].substr(warnings[i].size() - 9), ", skipped") << warnings[i];
  }
}

TEST_F(SequenceTest, BadRecordedFramesAreSkipped) {
  const std::vector<sensing::RgbdFrame> frames = test::shellGameFrames(5);
  {
    PcdSequenceWriter writer(path("seq"), {});
    for (const sensing::RgbdFrame& frame : frames) {
      writer.write(frame);
    }
  }
  test::fs::remove(path("seq/frame_000001.pcd"));
  cv::imwrite(path("seq/frame_000002.png"), cv::Mat(10, 10, CV_8UC3, cv::Scalar(1, 2, 3)));
  test::fs::remove(path("seq/frame_000003_depth.png"));
  writeText(path("seq/frame_000004_depth.png"), "garbage");
  PcdSequenceSource source(path("seq"), {});
  EXPECT_EQ(source.frameCount(), 4u);
  sensing::RgbdFrame frame;
  ASSERT_TRUE(source.next(frame));
  EXPECT_EQ(frame.time_s, frames[0].time_s);
  ASSERT_EQ(source.warnings().size(), 1u);
  EXPECT_EQ(source.warnings()[0],
            path("seq/frame_000001.pcd") + ": listed in frames.csv but missing, skipped");
  // Frame 2's colour image is of another size: skipped; frame 3 has no depth PNG: played.
  ASSERT_TRUE(source.next(frame));
  EXPECT_EQ(frame.time_s, frames[3].time_s);
  ASSERT_EQ(source.warnings().size(), 2u);
  EXPECT_EQ(source.warnings()[0], path("seq/frame_000002.pcd") +
                                      ": frame_000002.png is 10×10, the cloud 512×424, skipped");
  EXPECT_EQ(source.warnings()[1],
            path("seq/frame_000003_depth.png") + ": missing; depth from the cloud");
  EXPECT_LE(cv::norm(frame.depth_mm, frames[3].depth_mm, cv::NORM_INF), 1.0);
  EXPECT_FALSE(source.next(frame));
  ASSERT_EQ(source.warnings().size(), 1u);
  EXPECT_EQ(source.warnings()[0], path("seq/frame_000004.pcd") +
                                      ": frame_000004_depth.png is not a readable PNG, skipped");
}

TEST_F(SequenceTest, ARecordingWithoutItsIndexPlaysByFrameNumber) {
  const std::vector<sensing::RgbdFrame> frames = test::shellGameFrames(3);
  {
    PcdSequenceWriter writer(path("seq"), {"", 30.0, false});
    for (const sensing::RgbdFrame& frame : frames) {
      writer.write(frame);
    }
  }
  test::fs::remove(path("seq/frames.csv"));
  test::fs::remove(path("seq/frame_000001.pcd"));
  PcdSequenceSource source(path("seq"), {});
  EXPECT_EQ(source.frameCount(), 2u);
  sensing::RgbdFrame frame;
  ASSERT_TRUE(source.next(frame));
  ASSERT_EQ(source.warnings().size(), 1u);
  EXPECT_EQ(source.warnings()[0], path("seq/frames.csv") +
                                      ": missing; times from the frame numbers in the file names "
                                      "at 30 fps");
  ASSERT_TRUE(source.next(frame));
  EXPECT_NEAR(frame.time_s, frames[2].time_s, 1e-12);
  EXPECT_EQ(frame.intrinsics.fx, frames[2].intrinsics.fx);
}

TEST_F(SequenceTest, DirectoriesWithoutAPlayableFrameAreErrors) {
  EXPECT_EQ(errorOf(path("none")), path("none") + ": no such directory");
  EXPECT_EQ(errorOf(root_.string()), root_.string() + ": no .pcd frames to play");
  pcl::PointCloud<pcl::PointXYZRGB> row = syntheticCloud(1);
  row.width = static_cast<std::uint32_t>(row.size());
  row.height = 1;
  ASSERT_EQ(pcl::io::savePCDFileBinary(path("a.pcd"), row), 0);
  ASSERT_EQ(pcl::io::savePCDFileBinary(path("b.pcd"), row), 0);
  EXPECT_EQ(errorOf(root_.string()),
            root_.string() +
                ": the .pcd files hold unorganized clouds (height 1: a.pcd is 3072×1); a "
                "sequence needs organized clouds (width × height, as a depth camera gives them)");
  writeText(path("b.pcd"), "junk");
  EXPECT_EQ(errorOf(root_.string()),
            root_.string() +
                ": no playable frame among 2 .pcd files (a.pcd: unorganized cloud "
                "(3072×1); a frame needs an organized one (width × height, as a "
                "depth camera gives it))");
  // Headers that look right over data that is not: found only when played.
  test::fs::remove(path("a.pcd"));
  ASSERT_EQ(pcl::io::savePCDFileBinary(path("b.pcd"), syntheticCloud(1)), 0);
  std::string text = headOf(path("b.pcd"), 1 << 20);
  text.replace(text.find("DATA binary"), 11, "DATA ascii ");
  writeText(path("b.pcd"), text);
  const std::string error = errorOf(root_.string());
  EXPECT_EQ(error.rfind(root_.string() + ": no playable frame among 1 .pcd files (first: ", 0), 0u)
      << error;
}

}  // namespace
}  // namespace anchorlab::cloud
