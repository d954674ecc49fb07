#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <anchorlab/learning/training_run.hpp>

#include "support/synthetic_pairs.hpp"

namespace anchorlab::learning {
namespace {

using anchoring::FeatureSet;
using anchoring::MatcherKind;

// Records every report and turns cancelled after `cancel_after` of them.
class RecordingProgress : public Progress {
 public:
  explicit RecordingProgress(std::size_t cancel_after = SIZE_MAX) : cancel_after_(cancel_after) {}
  void report(double fraction, const char* step) override {
    fractions.push_back(fraction);
    steps.emplace_back(step);
  }
  bool cancelled() const override { return fractions.size() >= cancel_after_; }

  std::vector<double> fractions;
  std::vector<std::string> steps;

 private:
  std::size_t cancel_after_;
};

TrainingPlan fastPlan(Evaluation::Method method) {
  TrainingPlan plan;
  plan.kinds = {MatcherKind::kKnn, MatcherKind::kNormalBayes};
  plan.evaluation.method = method;
  plan.evaluation.folds = 4;
  plan.evaluation.seed = 7;
  return plan;
}

TEST(FoldIndices, PartitionEveryPairExactlyOnce) {
  for (std::size_t count : {10u, 11u, 97u}) {
    const auto folds = foldIndices(count, 4, 3);
    ASSERT_EQ(folds.size(), 4u);
    std::vector<int> seen(count, 0);
    std::size_t smallest = count;
    std::size_t largest = 0;
    for (const auto& fold : folds) {
      smallest = std::min(smallest, fold.size());
      largest = std::max(largest, fold.size());
      for (std::size_t index : fold) {
        ASSERT_LT(index, count);
        ++seen[index];
      }
    }
    EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int n) { return n == 1; })) << count;
    EXPECT_LE(largest - smallest, 1u) << count;
  }
  EXPECT_EQ(foldIndices(50, 5, 1), foldIndices(50, 5, 1));
  EXPECT_NE(foldIndices(50, 5, 1), foldIndices(50, 5, 2));
  EXPECT_THROW(foldIndices(50, 1, 1), std::invalid_argument);
  EXPECT_THROW(foldIndices(3, 4, 1), std::invalid_argument);
}

TEST(RunTraining, HoldoutAgreesWithEvaluateMatcherOnTheSplit) {
  const auto pairs = test::syntheticPairs(400, 5);
  const TrainingPlan plan = fastPlan(Evaluation::Method::kHoldout);
  const auto results = runTraining(pairs, plan, nullptr);
  ASSERT_EQ(results.size(), 4u);
  const Split split = splitPairs(pairs, 0.7, 7);
  // Kind major, then the plan's feature sets: A then B.
  EXPECT_EQ(results[0].kind, MatcherKind::kKnn);
  EXPECT_EQ(results[1].feature_set, FeatureSet::kWithoutTime);
  EXPECT_EQ(results[2].kind, MatcherKind::kNormalBayes);
  for (const TrainingResult& result : results) {
    ASSERT_NE(result.matcher, nullptr);
    EXPECT_EQ(result.matcher->kind(), result.kind);
    EXPECT_EQ(result.matcher->featureSet(), result.feature_set);
    const anchoring::MatchMetrics expected = evaluateMatcher(*result.matcher, split.test);
    EXPECT_EQ(result.metrics.accuracy, expected.accuracy);
    EXPECT_EQ(result.metrics.precision, expected.precision);
    EXPECT_EQ(result.metrics.recall, expected.recall);
    EXPECT_EQ(result.metrics.f1, expected.f1);
    EXPECT_EQ(result.metrics.samples, split.test.size());
    EXPECT_EQ(result.confusion.total(), split.test.size());
    EXPECT_EQ(result.training_samples, split.train.size());
    EXPECT_EQ(result.training_data_hash, hashLabelledPairs(split.train));
    EXPECT_EQ(result.training_note, "70 % of 400 pairs, split seed 7");
    EXPECT_GT(result.metrics.accuracy, 0.8);
  }
  // The same model as trainMatcher gives on the train part: deterministic kinds decide alike.
  const auto knn = trainMatcher(MatcherKind::kKnn, FeatureSet::kWithTime, split.train, {});
  EXPECT_EQ(evaluateMatcher(*knn, split.test).f1, results[0].metrics.f1);
}

TEST(RunTraining, KFoldSumsItsFoldsAndKeepsAModelOfAllPairs) {
  const auto pairs = test::syntheticPairs(203, 6);
  TrainingPlan plan = fastPlan(Evaluation::Method::kKFold);
  plan.kinds = {MatcherKind::kKnn};
  const auto results = runTraining(pairs, plan, nullptr);
  ASSERT_EQ(results.size(), 2u);
  std::size_t positives = 0;
  for (const auto& pair : pairs) {
    positives += static_cast<std::size_t>(pair.label);
  }
  const auto folds = foldIndices(pairs.size(), 4, 7);
  for (const TrainingResult& result : results) {
    const ConfusionCounts& c = result.confusion;
    EXPECT_EQ(c.total(), pairs.size());
    EXPECT_EQ(result.metrics.samples, pairs.size());
    EXPECT_EQ(c.true_positives + c.false_negatives, positives);
    EXPECT_EQ(result.training_samples, pairs.size());
    EXPECT_EQ(result.training_data_hash, hashLabelledPairs(pairs));
    EXPECT_EQ(result.training_note, "all 203 pairs, after 4-fold cross-validation with seed 7");
    // The summed counts are the folds' own, each fold tested by a model of the others.
    ConfusionCounts summed;
    for (std::size_t f = 0; f < folds.size(); ++f) {
      std::vector<LabelledPair> train;
      std::vector<LabelledPair> held_out;
      for (std::size_t g = 0; g < folds.size(); ++g) {
        for (std::size_t index : folds[g]) {
          (g == f ? held_out : train).push_back(pairs[index]);
        }
      }
      summed += countConfusion(*trainMatcher(result.kind, result.feature_set, train, {}), held_out);
    }
    EXPECT_EQ(c.true_positives, summed.true_positives);
    EXPECT_EQ(c.false_positives, summed.false_positives);
    EXPECT_EQ(c.true_negatives, summed.true_negatives);
    const anchoring::MatchMetrics from_counts = metricsOf(summed);
    EXPECT_EQ(result.metrics.f1, from_counts.f1);
    EXPECT_EQ(result.metrics.accuracy, from_counts.accuracy);
  }
}

TEST(RunTraining, DeterministicForASeed) {
  const auto pairs = test::syntheticPairs(300, 8);
  TrainingPlan plan = fastPlan(Evaluation::Method::kKFold);
  plan.kinds = {MatcherKind::kSvm, MatcherKind::kKnn};
  const auto first = runTraining(pairs, plan, nullptr);
  const auto second = runTraining(pairs, plan, nullptr);
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].confusion.true_positives, second[i].confusion.true_positives);
    EXPECT_EQ(first[i].confusion.false_positives, second[i].confusion.false_positives);
    EXPECT_EQ(first[i].metrics.f1, second[i].metrics.f1);
    EXPECT_NE(first[i].matcher, second[i].matcher);
  }
}

TEST(RunTraining, ReportsProgressAndStopsWhenCancelled) {
  const auto pairs = test::syntheticPairs(200, 9);
  const TrainingPlan plan = fastPlan(Evaluation::Method::kKFold);
  RecordingProgress progress;
  runTraining(pairs, plan, &progress);
  // 2 kinds × 2 sets × (4 folds + the model of all pairs), then "done".
  ASSERT_EQ(progress.fractions.size(), 21u);
  EXPECT_TRUE(std::is_sorted(progress.fractions.begin(), progress.fractions.end()));
  EXPECT_EQ(progress.fractions.front(), 0.0);
  EXPECT_EQ(progress.fractions.back(), 1.0);
  EXPECT_EQ(progress.steps[1], "knn, with_time: fold 2 of 4");

  RecordingProgress cancelling(3);
  EXPECT_THROW(runTraining(pairs, plan, &cancelling), Cancelled);
  EXPECT_EQ(cancelling.fractions.size(), 3u);
  RecordingProgress at_once(0);
  EXPECT_THROW(runTraining(pairs, fastPlan(Evaluation::Method::kHoldout), &at_once), Cancelled);
  EXPECT_TRUE(at_once.fractions.empty());
}

TEST(RunTraining, RejectsPlansAndDataItCannotTrainOn) {
  const auto pairs = test::syntheticPairs(100, 10);
  TrainingPlan plan = fastPlan(Evaluation::Method::kHoldout);
  plan.kinds.clear();
  EXPECT_THROW(runTraining(pairs, plan, nullptr), std::invalid_argument);
  plan.kinds = {MatcherKind::kRule};
  EXPECT_THROW(runTraining(pairs, plan, nullptr), std::invalid_argument);
  plan = fastPlan(Evaluation::Method::kHoldout);
  plan.evaluation.train_fraction = 1.0;
  EXPECT_THROW(runTraining(pairs, plan, nullptr), std::invalid_argument);
  plan = fastPlan(Evaluation::Method::kKFold);
  plan.evaluation.folds = 1;
  EXPECT_THROW(runTraining(pairs, plan, nullptr), std::invalid_argument);
  EXPECT_THROW(runTraining({}, fastPlan(Evaluation::Method::kHoldout), nullptr),
               std::invalid_argument);
  std::vector<LabelledPair> one_class(20);
  for (auto& pair : one_class) {
    pair.label = 1;
  }
  try {
    runTraining(one_class, fastPlan(Evaluation::Method::kKFold), nullptr);
    ADD_FAILURE() << "a single class trained";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fold 1 of 4: "), std::string::npos) << e.what();
  }
}

TEST(RunTraining, MetadataNamesTheSourcesAndTheTrainingData) {
  const auto pairs = test::syntheticPairs(100, 11);
  const auto results = runTraining(pairs, fastPlan(Evaluation::Method::kHoldout), nullptr);
  const anchoring::MatcherMetadata metadata = metadataOf(results[1], "a.sqlite, b.sqlite");
  EXPECT_EQ(metadata.kind, MatcherKind::kKnn);
  EXPECT_EQ(metadata.feature_set, FeatureSet::kWithoutTime);
  EXPECT_EQ(metadata.training_source, "a.sqlite, b.sqlite (70 % of 100 pairs, split seed 7)");
  EXPECT_EQ(metadata.training_samples, 70u);
  ASSERT_TRUE(metadata.metrics.has_value());
  EXPECT_EQ(metadata.metrics->f1, results[1].metrics.f1);
  EXPECT_FALSE(metadata.created.empty());
  EXPECT_FALSE(metadata.anchorlab_version.empty());
}

}  // namespace
}  // namespace anchorlab::learning
