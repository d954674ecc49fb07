#include <algorithm>

#include <gtest/gtest.h>

#include <anchorlab/anchoring/color_histogram.hpp>
#include <anchorlab/classification/segment_features.hpp>
#include <anchorlab/classification/segment_patch.hpp>

#include "classification_test_helpers.hpp"

namespace anchorlab::classification {
namespace {

// A 10 × 20 pure red patch whose mask is its left half: every feature can be worked out by hand.
struct HalfRed {
  anchoring::Percept attributes;
  cv::Mat bgr = cv::Mat(10, 20, CV_8UC3, cv::Scalar(0, 0, 255));
  cv::Mat mask = cv::Mat::zeros(10, 20, CV_8UC1);
  HalfRed() {
    mask.colRange(0, 10).setTo(255);
    attributes.size_m = {0.1, 0.3, 0.2};
  }
  ClassifierInput input() const { return {bgr, mask, &attributes}; }
};

float feature(const std::vector<float>& f, const std::string& name) {
  const auto& names = featureNames();
  const auto it = std::find(names.begin(), names.end(), name);
  EXPECT_NE(it, names.end()) << name;
  return f.at(static_cast<std::size_t>(it - names.begin()));
}

TEST(SegmentFeatures, LayoutHasOneNamePerFeature) {
  EXPECT_EQ(featureNames().size(), static_cast<std::size_t>(kFeatureCount));
  EXPECT_EQ(featureNames()[40], "hist_0");
}

TEST(SegmentFeatures, ShapeFeaturesByHand) {
  const HalfRed segment;
  const std::vector<float> f = segmentFeatures(segment.input());
  ASSERT_EQ(f.size(), static_cast<std::size_t>(kFeatureCount));
  EXPECT_FLOAT_EQ(feature(f, "extent_0_m"), 0.3f);  // sorted, largest first
  EXPECT_FLOAT_EQ(feature(f, "extent_1_m"), 0.2f);
  EXPECT_FLOAT_EQ(feature(f, "extent_2_m"), 0.1f);
  EXPECT_NEAR(feature(f, "ratio_1_0"), 2.0 / 3.0, 1e-6);
  EXPECT_NEAR(feature(f, "ratio_2_0"), 1.0 / 3.0, 1e-6);
  EXPECT_FLOAT_EQ(feature(f, "size_z_m"), 0.2f);
  EXPECT_FLOAT_EQ(feature(f, "mask_fill"), 0.5f);
  EXPECT_FLOAT_EQ(feature(f, "aspect_2d"), 2.0f);  // 20 wide, 10 high
  // Rows 0–2, 3–5, 6–9: each half filled. Columns 0–5 all in, 6–12 four of seven, 13–19 none.
  EXPECT_FLOAT_EQ(feature(f, "fill_top"), 0.5f);
  EXPECT_FLOAT_EQ(feature(f, "fill_middle"), 0.5f);
  EXPECT_FLOAT_EQ(feature(f, "fill_bottom"), 0.5f);
  EXPECT_FLOAT_EQ(feature(f, "fill_left"), 1.0f);
  EXPECT_NEAR(feature(f, "fill_centre"), 4.0 / 7.0, 1e-6);
  EXPECT_FLOAT_EQ(feature(f, "fill_right"), 0.0f);
}

TEST(SegmentFeatures, ColourFeaturesByHand) {
  const HalfRed segment;
  const std::vector<float> f = segmentFeatures(segment.input());
  // Pure red: hue 0°, saturation 1, value 1 on every masked pixel.
  EXPECT_NEAR(feature(f, "hue_cos_sat"), 1.0, 1e-6);
  EXPECT_NEAR(feature(f, "hue_sin_sat"), 0.0, 1e-6);
  EXPECT_NEAR(feature(f, "sat_mean"), 1.0, 1e-6);
  EXPECT_NEAR(feature(f, "sat_std"), 0.0, 1e-3);
  EXPECT_NEAR(feature(f, "value_mean"), 1.0, 1e-6);
  EXPECT_NEAR(feature(f, "value_std"), 0.0, 1e-3);
  EXPECT_FLOAT_EQ(feature(f, "hue_0"), 1.0f);
  EXPECT_FLOAT_EQ(feature(f, "sat_3"), 1.0f);
  EXPECT_FLOAT_EQ(feature(f, "value_3"), 1.0f);
  EXPECT_FLOAT_EQ(feature(f, "hist_15"), 1.0f);  // (hue 0 · 4 + sat 3) · 4 + value 3
  float sum = 0.0f;
  for (int i = 40; i < kFeatureCount; ++i) {
    sum += f[static_cast<std::size_t>(i)];
  }
  EXPECT_NEAR(sum, 1.0, 1e-5);
}

TEST(SegmentFeatures, UsesThePerceptsOwnHistogramWhenItHasOne) {
  HalfRed segment;
  segment.attributes.color_histogram =
      anchoring::histogramFromColor({240.0, 0.9, 0.9}, {1.0, 0.01, 0.01});  // blue
  const std::vector<float> f = segmentFeatures(segment.input());
  EXPECT_FLOAT_EQ(feature(f, "hue_0"), 0.0f);
  EXPECT_GT(feature(f, "hue_8"), 0.9f);
  // The pixel statistics still come from the pixels.
  EXPECT_NEAR(feature(f, "hue_cos_sat"), 1.0, 1e-6);
}

TEST(SegmentFeatures, MissingOrInconsistentInputIsARuntimeError) {
  HalfRed segment;
  ClassifierInput input = segment.input();
  input.attributes = nullptr;
  EXPECT_THROW(segmentFeatures(input), std::runtime_error);
  input = segment.input();
  input.mask_patch = cv::Mat::zeros(5, 5, CV_8UC1);
  EXPECT_THROW(segmentFeatures(input), std::runtime_error);
  input = segment.input();
  input.mask_patch = cv::Mat::zeros(10, 20, CV_8UC1);
  EXPECT_THROW(segmentFeatures(input), std::runtime_error);
  input = segment.input();
  input.bgr_patch = cv::Mat();
  EXPECT_THROW(segmentFeatures(input), std::runtime_error);
}

TEST(SegmentPatch, CutsTheMasksBoxWithAMargin) {
  cv::Mat bgr(50, 60, CV_8UC3, cv::Scalar(1, 2, 3));
  cv::Mat mask = cv::Mat::zeros(50, 60, CV_8UC1);
  mask(cv::Rect(10, 20, 5, 4)).setTo(7);
  const SegmentPatch tight = cutSegmentPatch(bgr, mask);
  EXPECT_EQ(tight.box, cv::Rect(10, 20, 5, 4));
  EXPECT_EQ(cv::countNonZero(tight.mask == 255), 20);
  const SegmentPatch wide = cutSegmentPatch(bgr, mask, 12);
  EXPECT_EQ(wide.box, cv::Rect(0, 8, 27, 28));  // clipped at the left edge
  EXPECT_EQ(cv::countNonZero(wide.mask), 20);
  EXPECT_THROW(cutSegmentPatch(bgr, cv::Mat::zeros(50, 60, CV_8UC1)), std::invalid_argument);
}

}  // namespace
}  // namespace anchorlab::classification
