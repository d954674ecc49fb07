// Intrinsics recovered from organized clouds: simulated frames of known intrinsics, and a real
// Kinect (v1) frame from PCL's test data.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/core.hpp>

#include <anchorlab/cloud/intrinsics_estimate.hpp>
#include <anchorlab/cloud/pcd_sequence_source.hpp>

#include "sequence_test_support.hpp"

namespace anchorlab::cloud {
namespace {

using test::SequenceTest;

TEST(IntrinsicsEstimate, SimulatedFramesGiveBackTheirIntrinsics) {
  for (const char* preset : {"sd", "qhd"}) {
    const sensing::RgbdFrame frame = test::shellGameFrames(1, preset)[0];
    const IntrinsicsEstimate estimate = estimateIntrinsics(frame.points);
    ASSERT_TRUE(estimate.ok) << preset;
    const sensing::CameraIntrinsics& k = frame.intrinsics;
    const sensing::CameraIntrinsics& e = estimate.intrinsics;
    const double error = std::max({std::abs(e.fx - k.fx), std::abs(e.fy - k.fy),
                                   std::abs(e.cx - k.cx), std::abs(e.cy - k.cy)});
    std::printf(
        "%s: fx %.6f fy %.6f cx %.6f cy %.6f, largest error %.2g px, rms %.2g px, %zu of "
        "%zu points\n",
        preset, e.fx, e.fy, e.cx, e.cy, error, estimate.rms_px, estimate.points_used,
        estimate.valid_points);
    EXPECT_LT(error, 1e-3);
    EXPECT_EQ(estimate.intrinsics.width, k.width);
    EXPECT_EQ(estimate.intrinsics.height, k.height);
    EXPECT_NEAR(estimate.intrinsics.fx, k.fx, 0.01);
    EXPECT_NEAR(estimate.intrinsics.fy, k.fy, 0.01);
    EXPECT_NEAR(estimate.intrinsics.cx, k.cx, 0.01);
    EXPECT_NEAR(estimate.intrinsics.cy, k.cy, 0.01);
    EXPECT_LT(estimate.rms_px, 0.01);
  }
}

TEST(IntrinsicsEstimate, TooFewPointsGiveNoEstimate) {
  cv::Mat points(48, 64, CV_32FC3, cv::Scalar::all(std::numeric_limits<float>::quiet_NaN()));
  for (int u = 0; u < 50; ++u) {
    points.at<cv::Vec3f>(10, u) = cv::Vec3f(0.01f * u, 0.0f, 1.0f);
  }
  const IntrinsicsEstimate estimate = estimateIntrinsics(points);
  EXPECT_FALSE(estimate.ok);
  EXPECT_EQ(estimate.valid_points, 50u);
  EXPECT_EQ(estimate.intrinsics.fx, 0.0);
  EXPECT_EQ(estimate.intrinsics.width, 64);
}

// PCL's milk_cartoon_all_small_clorox.pcd (BSD-3-Clause, © Willow Garage / Open Perception),
// copied into tests/data.
TEST_F(SequenceTest, RealKinectFramePlaysWithPlausibleIntrinsics) {
  ASSERT_NO_FATAL_FAILURE(copyRealKinectFrame());
  PcdSequenceSource source(root_.string(), {});
  sensing::RgbdFrame frame;
  ASSERT_TRUE(source.next(frame));
  EXPECT_TRUE(source.warnings().empty());
  ASSERT_EQ(frame.points.cols, 640);
  ASSERT_EQ(frame.points.rows, 480);
  std::size_t valid = 0;
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      valid += std::isfinite(frame.points.at<cv::Vec3f>(v, u)[2]) ? 1 : 0;
    }
  }
  EXPECT_EQ(valid, 241407u);
  ASSERT_TRUE(source.intrinsicsEstimate().has_value());
  const IntrinsicsEstimate& estimate = *source.intrinsicsEstimate();
  const sensing::CameraIntrinsics& k = frame.intrinsics;
  std::printf(
      "real Kinect frame: fx %.4f fy %.4f cx %.4f cy %.4f, rms %.2g px, %zu of %zu "
      "points\n",
      k.fx, k.fy, k.cx, k.cy, estimate.rms_px, estimate.points_used, estimate.valid_points);
  EXPECT_EQ(estimate.valid_points, 241407u);
  EXPECT_NEAR(k.fx, 525.0, 15.0);
  EXPECT_NEAR(k.fy, 525.0, 15.0);
  EXPECT_NEAR(k.cx, 320.0, 10.0);
  EXPECT_NEAR(k.cy, 240.0, 10.0);
  EXPECT_LT(estimate.rms_px, 0.1);
  // The floor, the bottles and the carton are in colour, not black.
  EXPECT_GT(cv::mean(frame.bgr)[0], 20.0);
}

}  // namespace
}  // namespace anchorlab::cloud
