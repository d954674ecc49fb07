#include <cmath>

#include <gtest/gtest.h>

#include <anchorlab/pipeline/truth_region.hpp>

namespace anchorlab::pipeline {
namespace {

TEST(TruthRegion, BoxPixelsAndCentreOfEachVisibleObject) {
  // 6 × 4 image: object "a" (1) on columns 1–2 of rows 0–1, object "b" (2) at (4, 3) with no
  // depth return, object "c" (3) nowhere.
  cv::Mat instance(4, 6, CV_16UC1, cv::Scalar(0));
  cv::Mat points(4, 6, CV_32FC3, cv::Scalar(0, 0, 0));
  for (int v = 0; v < 2; ++v) {
    for (int u = 1; u < 3; ++u) {
      instance.at<std::uint16_t>(v, u) = 1;
      points.at<cv::Vec3f>(v, u) = {static_cast<float>(u), static_cast<float>(v), 2.0f};
    }
  }
  instance.at<std::uint16_t>(3, 4) = 2;
  points.at<cv::Vec3f>(3, 4) = {0.0f, 0.0f, std::nanf("")};
  Eigen::Isometry3d shift = Eigen::Isometry3d::Identity();
  shift.translation() = Eigen::Vector3d(10, 0, 0);
  const auto regions = truthRegions(instance, points, shift, {"a", "b", "c"});
  ASSERT_EQ(regions.size(), 2u);
  const TruthRegion& a = regions.at("a");
  EXPECT_EQ(a.box, cv::Rect(1, 0, 2, 2));
  EXPECT_EQ(a.pixels, 4);
  // Mean of (1,0,2), (2,0,2), (1,1,2), (2,1,2) = (1.5, 0.5, 2), moved 10 m along x.
  EXPECT_TRUE(a.centre_m.isApprox(Eigen::Vector3d(11.5, 0.5, 2.0)));
  const TruthRegion& b = regions.at("b");
  EXPECT_EQ(b.box, cv::Rect(4, 3, 1, 1));
  EXPECT_FALSE(b.centre_m.allFinite());
  EXPECT_TRUE(truthRegions(cv::Mat(), points, shift, {"a"}).empty());
}

}  // namespace
}  // namespace anchorlab::pipeline
