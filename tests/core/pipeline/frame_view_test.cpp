#include <limits>

#include <gtest/gtest.h>

#include <anchorlab/pipeline/frame_view.hpp>
#include <anchorlab/sensing/rgbd_frame.hpp>

namespace anchorlab::pipeline {
namespace {

/// A 40 × 30 frame whose left half has no depth (NaN points), as a camera's edges do.
sensing::RgbdFrame halfValidFrame() {
  sensing::RgbdFrame frame;
  frame.bgr = cv::Mat(30, 40, CV_8UC3, cv::Scalar(10, 20, 30));
  frame.depth_mm = cv::Mat(30, 40, CV_16UC1, cv::Scalar(1000));
  frame.points = cv::Mat(30, 40, CV_32FC3, cv::Scalar(0.1F, 0.2F, 1.0F));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  frame.points(cv::Rect(0, 0, 20, 30)).setTo(cv::Scalar(nan, nan, nan));
  return frame;
}

TEST(FrameView, KeepsTheCloudInVectorsNoLargerThanItNeeds) {
  const FrameView view = makeFrameView(halfValidFrame(), 1);
  ASSERT_EQ(view.cloud_points.size(), 600u);
  ASSERT_EQ(view.cloud_rgb.size(), 600u);
  EXPECT_EQ(view.cloud_points.capacity(), 600u);
  EXPECT_EQ(view.cloud_rgb.capacity(), 600u);
  EXPECT_EQ(view.cloud_rgb.front()[0], 30);  // BGR in, RGB out
}

TEST(FrameView, CountsImagesCloudAndOutlinesInItsHeapBytes) {
  FrameView view = makeFrameView(halfValidFrame(), 1);
  const std::size_t images = 40 * 30 * 3 + 40 * 30 * 2;
  const std::size_t cloud = 600 * (sizeof(Eigen::Vector3f) + 3);
  EXPECT_EQ(heapBytesOf(view), images + cloud);

  cv::Mat mask = cv::Mat::zeros(30, 40, CV_8UC1);
  mask(cv::Rect(5, 5, 10, 8)).setTo(255);
  addOutline(view, "p0", mask);
  const PerceptOutline& outline = view.outlines.front();
  ASSERT_EQ(outline.mask.total(), 80u);
  ASSERT_FALSE(outline.contours.empty());
  EXPECT_GE(heapBytesOf(view), images + cloud + sizeof(PerceptOutline) + 80 +
                                   outline.contours.front().size() * sizeof(cv::Point));
}

}  // namespace
}  // namespace anchorlab::pipeline
