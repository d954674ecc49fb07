#pragma once

#include <string>

#include <opencv2/core/mat.hpp>

#include <anchorlab/anchoring/percept.hpp>
#include <anchorlab/classification/classifier.hpp>

namespace anchorlab::classification {

/// One training example of the feature classifier: what a classifier sees of a segment, and
/// the segment's true class.
struct LabelledSegment {
  /// The segment's bounding box cut from the colour image, CV_8UC3 BGR.
  cv::Mat bgr_patch;
  /// Of the patch's size, CV_8UC1, non-zero on the segment's pixels.
  cv::Mat mask_patch;
  /// Attributes as the attribute extractor gives them (size in metres at least; an empty
  /// colour histogram is computed from the patch).
  anchoring::Percept attributes;
  /// The true class, e.g. "cup".
  std::string label;
  /// Where it came from, for messages, e.g. "builtin:shell-game#1 frame 40 cup-a" or a file.
  std::string source;

  /// The classifier input of this segment (points into this object).
  ClassifierInput input() const { return {bgr_patch, mask_patch, &attributes}; }
};

}  // namespace anchorlab::classification
