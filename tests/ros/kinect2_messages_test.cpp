#include <cmath>
#include <cstring>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <anchorlab/common/error.hpp>
#include <anchorlab/ros/kinect2_messages.hpp>

#include "ros_test_support.hpp"

namespace anchorlab::ros {
namespace {

sensing::RgbdFrame firstFrame() {
  auto frames = test::shellGameFrames(1);
  sensing::RgbdFrame frame;
  EXPECT_TRUE(frames->next(frame));
  return frame;
}

bool samePoints(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) {
    return false;
  }
  for (int v = 0; v < a.rows; ++v) {
    for (int u = 0; u < a.cols; ++u) {
      const cv::Vec3f& p = a.at<cv::Vec3f>(v, u);
      const cv::Vec3f& q = b.at<cv::Vec3f>(v, u);
      for (int i = 0; i < 3; ++i) {
        if (!(p[i] == q[i] || (std::isnan(p[i]) && std::isnan(q[i])))) {
          return false;
        }
      }
    }
  }
  return true;
}

TEST(Kinect2Messages, AFrameSurvivesTheRoundTrip) {
  const sensing::RgbdFrame frame = firstFrame();
  const Kinect2Messages m = toMessages(frame, ::ros::Time(1.7e9), "kinect2_rgb_optical_frame");
  EXPECT_EQ(m.points.height, static_cast<std::uint32_t>(frame.points.rows));
  EXPECT_EQ(m.points.width, static_cast<std::uint32_t>(frame.points.cols));
  EXPECT_EQ(m.color.encoding, "bgr8");
  EXPECT_EQ(m.depth.encoding, "16UC1");
  EXPECT_EQ(m.points.header.stamp, m.color.header.stamp);
  EXPECT_EQ(m.info.header.frame_id, "kinect2_rgb_optical_frame");

  const sensing::RgbdFrame back = fromMessages(m.points, m.color, m.depth, m.info, 2.5, "test");
  EXPECT_DOUBLE_EQ(back.time_s, 2.5);
  EXPECT_EQ(back.target_frame, "camera");
  EXPECT_TRUE(samePoints(back.points, frame.points));
  EXPECT_EQ(cv::norm(back.bgr, frame.bgr, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(back.depth_mm, frame.depth_mm, cv::NORM_INF), 0.0);
  EXPECT_EQ(back.intrinsics.width, frame.intrinsics.width);
  EXPECT_DOUBLE_EQ(back.intrinsics.fx, frame.intrinsics.fx);
  EXPECT_DOUBLE_EQ(back.intrinsics.cy, frame.intrinsics.cy);
}

TEST(Kinect2Messages, ReadsRgb8AndTheColourOfPclsPackedField) {
  const sensing::RgbdFrame frame = firstFrame();
  Kinect2Messages m = toMessages(frame, ::ros::Time(1.7e9), "cam");
  // An rgb8 image is the same picture.
  cv::Mat rgb;
  cv::cvtColor(frame.bgr, rgb, cv::COLOR_BGR2RGB);
  std::memcpy(m.color.data.data(), rgb.data, m.color.data.size());
  m.color.encoding = "rgb8";
  const sensing::RgbdFrame back = fromMessages(m.points, m.color, m.depth, m.info, 0.0, "test");
  EXPECT_EQ(cv::norm(back.bgr, frame.bgr, cv::NORM_INF), 0.0);
  // The cloud's packed rgb holds B, G, R as PCL writes it.
  const int v = frame.bgr.rows / 2;
  const int u = frame.bgr.cols / 2;
  const std::uint8_t* packed = &m.points.data[v * m.points.row_step + u * m.points.point_step + 16];
  EXPECT_EQ(packed[0], frame.bgr.at<cv::Vec3b>(v, u)[0]);
  EXPECT_EQ(packed[2], frame.bgr.at<cv::Vec3b>(v, u)[2]);
}

/// Expects fromMessages to refuse `m` with a message containing `text`.
void expectRefused(const Kinect2Messages& m, const std::string& text) {
  try {
    fromMessages(m.points, m.color, m.depth, m.info, 0.0, "in.bag: stamp 1");
    ADD_FAILURE() << "accepted; expected: " << text;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("in.bag: stamp 1"), std::string::npos) << e.what();
  }
}

TEST(Kinect2Messages, BadMessagesAreRefusedWithWhatIsWrong) {
  const Kinect2Messages good = toMessages(firstFrame(), ::ros::Time(1.7e9), "cam");

  Kinect2Messages m = good;
  m.points.width *= m.points.height;
  m.points.height = 1;
  expectRefused(m, "unorganized");

  m = good;
  m.color.encoding = "mono8";
  expectRefused(m, "image_color_rect: encoding 'mono8'");

  m = good;
  m.depth.encoding = "32FC1";
  expectRefused(m, "image_depth_rect: encoding '32FC1'");

  m = good;
  m.info.width = 512;
  m.info.height = 424;
  expectRefused(m, "camera_info is 512 × 424 but the cloud is");

  m = good;
  m.color.width /= 2;
  expectRefused(m, "image_color_rect is");

  m = good;
  m.points.data.resize(m.points.data.size() / 2);
  expectRefused(m, "bytes do not hold");

  m = good;
  m.depth.data.resize(10);
  expectRefused(m, "shorter than its");

  m = good;
  m.points.fields.erase(m.points.fields.begin() + 2);  // no z
  expectRefused(m, "float32 fields x, y and z");
}

}  // namespace
}  // namespace anchorlab::ros
