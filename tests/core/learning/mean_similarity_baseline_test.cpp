#include <gtest/gtest.h>

#include <anchorlab/learning/mean_similarity_baseline.hpp>

namespace anchorlab::learning {
namespace {

TEST(MeanSimilarityBaselineTest, MatchesAboveTheMean) {
  const MeanSimilarityBaseline with_time;
  EXPECT_TRUE(with_time.matches({0.9, 0.9, 0.3, 0.9, 0.1}));    // mean 0.62
  EXPECT_FALSE(with_time.matches({0.6, 0.6, 0.6, 0.6, 0.6}));   // not strictly above
  EXPECT_FALSE(with_time.matches({0.9, 0.9, 0.2, 0.9, 0.05}));  // mean 0.59
  // Without time, the fifth similarity is not counted.
  const MeanSimilarityBaseline without{0.6, anchoring::FeatureSet::kWithoutTime};
  EXPECT_TRUE(without.matches({0.9, 0.9, 0.2, 0.9, 0.0}));  // (0.9+0.9+0.2+0.9)/4 = 0.725
}

TEST(MeanSimilarityBaselineTest, CountsAgainstTheLabels) {
  const std::vector<LabelledPair> pairs = {
      {{1, 1, 1, 1, 1}, 1},            // true positive
      {{1, 1, 1, 1, 1}, 0},            // false positive: a twin the mean cannot tell apart
      {{0, 0, 0, 0, 0}, 0},            // true negative
      {{0.9, 0.9, 0.1, 0.9, 0.1}, 1},  // false negative: mean 0.58, moved while hidden
      {{0.9, 0.9, 0.9, 0.9, 0.1}, 1},  // true positive
  };
  const ConfusionCounts counts = MeanSimilarityBaseline{}.confusion(pairs);
  EXPECT_EQ(counts.true_positives, 2u);
  EXPECT_EQ(counts.false_positives, 1u);
  EXPECT_EQ(counts.true_negatives, 1u);
  EXPECT_EQ(counts.false_negatives, 1u);
  const anchoring::MatchMetrics m = metricsOf(counts);
  EXPECT_DOUBLE_EQ(m.accuracy, 0.6);
  EXPECT_DOUBLE_EQ(m.f1, 2.0 / 3.0);
}

}  // namespace
}  // namespace anchorlab::learning
