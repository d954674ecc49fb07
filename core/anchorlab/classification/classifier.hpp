#pragma once

#include <map>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include <anchorlab/anchoring/percept.hpp>

namespace anchorlab::classification {

/// What a classifier sees of one segment.
struct ClassifierInput {
  /// The segment's bounding box cut from the colour image, CV_8UC3, BGR.
  cv::Mat bgr_patch;
  /// Of the patch's size, CV_8UC1, non-zero on the segment's pixels.
  cv::Mat mask_patch;
  /// The segment's attributes (position, size, colour histogram and word) as the attribute
  /// extractor computed them; class fields not yet set.
  const anchoring::Percept* attributes = nullptr;
};

/// Probability per class label, summing to 1 (empty when the classifier has no answer).
using ClassDistribution = std::map<std::string, double>;

/// Image patch + mask + attributes → distribution over labels (the paper's `pclass`, `φclass`).
/// Implementations are immutable once loaded and safe to call from one thread at a time.
class Classifier {
 public:
  virtual ~Classifier() = default;

  /// The distribution over labels() for `input`. Throws std::runtime_error when the model
  /// cannot run on it (the caller falls back to another classifier).
  virtual ClassDistribution classify(const ClassifierInput& input) const = 0;
  /// Every label the classifier can answer.
  virtual const std::vector<std::string>& labels() const = 0;
  /// One line for the status bar and reports, e.g. "feature SVM models/classifier/default.yml".
  virtual std::string describe() const = 0;
};

}  // namespace anchorlab::classification
