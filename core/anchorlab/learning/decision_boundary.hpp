#pragma once

#include <string>

#include <opencv2/core.hpp>

#include <anchorlab/anchoring/matcher.hpp>

namespace anchorlab::learning {

/// A picture of a matcher's decision boundary: its score over position similarity (x, left to
/// right) × time similarity (y, bottom to top), with the class, colour and size similarities
/// fixed. Green where it matches (score > 0), red where not, darker the farther the score is
/// from 0; the 0 contour in black; axes with ticks every 0.1.
class DecisionBoundary {
 public:
  struct Params {
    /// The class, colour and size similarities every pixel shares, in [0, 1].
    double fixed_similarity = 0.95;
    /// Ranges of the axes, similarities in [0, 1], min < max.
    double position_min = 0.5;
    double position_max = 1.0;
    double time_min = 0.0;
    double time_max = 1.0;
    /// Side of the square plot area, pixels (≥ 50).
    int plot_px = 400;
    /// |score| at which the colour saturates (> 0).
    double score_scale = 1.0;
  };

  /// Throws std::invalid_argument for parameters out of range.
  explicit DecisionBoundary(Params params);

  /// The scores on the plot's grid: plot_px × plot_px, CV_64F, row 0 at time_max.
  cv::Mat scores(const anchoring::Matcher& matcher) const;
  /// The whole picture (BGR, 8 bit): plot, axes, labels and a title line naming the matcher.
  cv::Mat draw(const anchoring::Matcher& matcher, const std::string& title) const;
  /// draw() written as PNG through a temporary file. Throws InputError when it cannot write.
  void writePng(const anchoring::Matcher& matcher, const std::string& title,
                const std::string& path) const;

 private:
  Params params_;
};

}  // namespace anchorlab::learning
