#pragma once

#include <opencv2/core/mat.hpp>

#include <anchorlab/classification/classifier.hpp>

namespace anchorlab::classification {

/// A segment cut out of a frame: the patch of its mask's bounding box.
struct SegmentPatch {
  /// The box in the frame's pixels.
  cv::Rect box;
  /// The frame's colour inside `box`, CV_8UC3 BGR (a deep copy, independent of the frame).
  cv::Mat bgr;
  /// The mask inside `box`, CV_8UC1, 255 on the segment's pixels and 0 elsewhere.
  cv::Mat mask;

  /// The classifier input of this patch with `attributes` (not owned; must outlive the input).
  ClassifierInput input(const anchoring::Percept* attributes) const {
    return {bgr, mask, attributes};
  }
};

/// Cuts the bounding box of `mask` (CV_8U, non-zero inside, the size of `bgr`) out of `bgr`
/// (CV_8UC3), grown by `margin_px` on each side within the image. Throws std::invalid_argument
/// for images of different sizes or types, or an empty mask.
SegmentPatch cutSegmentPatch(const cv::Mat& bgr, const cv::Mat& mask, int margin_px = 0);

}  // namespace anchorlab::classification
