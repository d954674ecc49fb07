#pragma once

#include <vector>

#include <anchorlab/anchoring/similarity.hpp>
#include <anchorlab/learning/labelled_pair.hpp>
#include <anchorlab/learning/matcher_trainer.hpp>

namespace anchorlab::learning {

/// The untrained baseline that shows whether labels teach anything: match when the mean of the
/// similarities exceeds a threshold. If it is near 100 % on held-out labels, the labels are easy.
struct MeanSimilarityBaseline {
  /// Match when the mean is strictly above this.
  double threshold = 0.6;
  /// Which similarities are averaged: all five (with time) or the first four.
  anchoring::FeatureSet feature_set = anchoring::FeatureSet::kWithTime;

  /// Whether the baseline calls `similarities` a match.
  bool matches(const anchoring::SimilarityVector& similarities) const;
  /// Its decisions on `pairs` against their labels.
  ConfusionCounts confusion(const std::vector<LabelledPair>& pairs) const;
};

}  // namespace anchorlab::learning
