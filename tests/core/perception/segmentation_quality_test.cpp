#include <gtest/gtest.h>

#include <anchorlab/perception/segmentation_quality.hpp>

namespace anchorlab::perception {
namespace {

// A 10 × 10 frame with two objects: A in rows 0–3 (40 px), B in rows 6–9 (40 px).
sensing::RgbdFrame twoObjects() {
  sensing::RgbdFrame frame;
  frame.points = cv::Mat(10, 10, CV_32FC3, cv::Scalar(0, 0, 1));
  frame.bgr = cv::Mat(10, 10, CV_8UC3, cv::Scalar::all(0));
  frame.truth.instance = cv::Mat::zeros(10, 10, CV_16UC1);
  frame.truth.instance.rowRange(0, 4).setTo(1);
  frame.truth.instance.rowRange(6, 10).setTo(2);
  frame.truth.object_ids = {"a", "b"};
  frame.truth.visible_fraction = {1.0, 1.0};
  frame.truth.class_labels = {"cup", "ball"};
  return frame;
}

Segment rows(int first, int last) {
  Segment segment;
  for (int v = first; v <= last; ++v) {
    for (int u = 0; u < 10; ++u) {
      segment.pixel_indices.push_back(v * 10 + u);
    }
  }
  return segment;
}

TEST(SegmentationQualityTest, ExactSegmentsAreFoundWithIouOne) {
  const SegmentationQuality q = scoreSegmentation(twoObjects(), {rows(0, 3), rows(6, 9)});
  EXPECT_EQ(q.expected, 2u);
  EXPECT_EQ(q.found, 2u);
  EXPECT_DOUBLE_EQ(q.meanIou(), 1.0);
  EXPECT_EQ(q.merged + q.split + q.missed + q.poor + q.spurious, 0u);
}

TEST(SegmentationQualityTest, OneSegmentOverBothIsMergedAndPoor) {
  // rows 0–9: IoU with A = 40 / 100.
  const SegmentationQuality q = scoreSegmentation(twoObjects(), {rows(0, 9)});
  EXPECT_EQ(q.merged, 1u);
  EXPECT_EQ(q.poor, 2u);
  EXPECT_EQ(q.found, 0u);
  EXPECT_DOUBLE_EQ(q.foundFraction(), 0.0);
}

TEST(SegmentationQualityTest, HalvesAreSplitAndAbsentObjectsMissed) {
  const SegmentationQuality q = scoreSegmentation(twoObjects(), {rows(0, 1), rows(2, 3)});
  EXPECT_EQ(q.split, 1u);
  EXPECT_EQ(q.missed, 1u);
}

TEST(SegmentationQualityTest, BackgroundSegmentsAreSpuriousAndHiddenObjectsNotExpected) {
  sensing::RgbdFrame frame = twoObjects();
  frame.truth.visible_fraction[1] = 0.5;  // below 0.7: not expected
  const SegmentationQuality q = scoreSegmentation(frame, {rows(0, 3), rows(4, 5)});
  EXPECT_EQ(q.expected, 1u);
  EXPECT_EQ(q.found, 1u);
  EXPECT_EQ(q.spurious, 1u);
  EXPECT_EQ(majorityObject(frame.truth, rows(4, 5)), -1);
  EXPECT_EQ(majorityObject(frame.truth, rows(2, 4)), 0);
}

TEST(SegmentationQualityTest, PixelsWithoutAReturnDoNotCount) {
  // Half of A has no depth: a segment of the other half is still a perfect find.
  sensing::RgbdFrame frame = twoObjects();
  frame.points.rowRange(0, 2).setTo(cv::Scalar::all(std::numeric_limits<float>::quiet_NaN()));
  const SegmentationQuality q = scoreSegmentation(frame, {rows(2, 3), rows(6, 9)});
  EXPECT_EQ(q.found, 2u);
  EXPECT_DOUBLE_EQ(q.meanIou(), 1.0);
}

TEST(SegmentationQualityTest, AFrameWithoutTruthIsRefused) {
  sensing::RgbdFrame frame = twoObjects();
  frame.truth = {};
  EXPECT_THROW(scoreSegmentation(frame, {}), std::invalid_argument);
}

}  // namespace
}  // namespace anchorlab::perception
