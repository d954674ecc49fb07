#include <anchorlab/learning/mean_similarity_baseline.hpp>

namespace anchorlab::learning {

bool MeanSimilarityBaseline::matches(const anchoring::SimilarityVector& similarities) const {
  const int count = anchoring::featureCount(feature_set);
  double sum = 0.0;
  for (int f = 0; f < count; ++f) {
    sum += similarities[static_cast<std::size_t>(f)];
  }
  return sum / count > threshold;
}

ConfusionCounts MeanSimilarityBaseline::confusion(const std::vector<LabelledPair>& pairs) const {
  ConfusionCounts counts;
  for (const LabelledPair& pair : pairs) {
    const bool match = matches(pair.similarities);
    if (pair.label == 1) {
      ++(match ? counts.true_positives : counts.false_negatives);
    } else {
      ++(match ? counts.false_positives : counts.true_negatives);
    }
  }
  return counts;
}

}  // namespace anchorlab::learning
