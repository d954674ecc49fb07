#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <numeric>
#include <random>
#include <stdexcept>

#include <anchorlab/common/version.hpp>
#include <anchorlab/common/utc_time.hpp>
#include <anchorlab/learning/training_run.hpp>

namespace anchorlab::learning {
namespace {

using anchoring::FeatureSet;
using anchoring::MatcherKind;

void checkPlan(const std::vector<LabelledPair>& pairs, const TrainingPlan& plan) {
  if (plan.kinds.empty() || plan.feature_sets.empty()) {
    throw std::invalid_argument("nothing to train: choose at least one kind and one feature set");
  }
  for (MatcherKind kind : plan.kinds) {
    if (kind == MatcherKind::kRule) {
      throw std::invalid_argument("the rule matcher is not trained");
    }
  }
  if (pairs.empty()) {
    throw std::invalid_argument("no labelled pairs to train on");
  }
  const Evaluation& evaluation = plan.evaluation;
  if (evaluation.method == Evaluation::Method::kHoldout &&
      !(evaluation.train_fraction > 0.0 && evaluation.train_fraction < 1.0)) {
    throw std::invalid_argument("train fraction must be in (0, 1)");
  }
  if (evaluation.method == Evaluation::Method::kHeldOut && evaluation.held_out.empty()) {
    throw std::invalid_argument("no held-out pairs to test on");
  }
}

// The step counter behind Progress: polls for cancel before each model and reports the
// fraction of models done.
class Steps {
 public:
  Steps(Progress* progress, std::size_t total) : progress_(progress), total_(total) {}

  void begin(const std::string& step) {
    if (progress_ == nullptr) {
      return;
    }
    if (progress_->cancelled()) {
      throw Cancelled();
    }
    progress_->report(static_cast<double>(done_) / static_cast<double>(total_), step.c_str());
  }
  void end() { ++done_; }
  void finish() {
    if (progress_ != nullptr) {
      progress_->report(1.0, "done");
    }
  }

 private:
  Progress* progress_;
  std::size_t total_;
  std::size_t done_ = 0;
};

std::string stepName(MatcherKind kind, FeatureSet set) {
  return std::string(anchoring::matcherKindName(kind)) + ", " + anchoring::featureSetName(set);
}

// Trains the model to keep and records how long it took and on what.
void trainKept(TrainingResult& result, const std::vector<LabelledPair>& pairs,
               const TrainingParams& params) {
  const auto start = std::chrono::steady_clock::now();
  result.matcher = trainMatcher(result.kind, result.feature_set, pairs, params);
  result.training_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.training_data_hash = hashLabelledPairs(pairs);
  result.training_samples = pairs.size();
}

std::string percentOf(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", fraction * 100.0);
  return text;
}

std::vector<TrainingResult> runHoldout(const std::vector<LabelledPair>& pairs,
                                       const TrainingPlan& plan, Progress* progress) {
  const Evaluation& evaluation = plan.evaluation;
  const bool held_out = evaluation.method == Evaluation::Method::kHeldOut;
  const Split split = held_out ? Split{pairs, evaluation.held_out}
                               : splitPairs(pairs, evaluation.train_fraction, evaluation.seed);
  const std::string note =
      held_out ? "all " + std::to_string(pairs.size()) + " pairs; tested on " +
                     std::to_string(evaluation.held_out.size()) + " held-out pairs"
               : percentOf(evaluation.train_fraction) + " % of " + std::to_string(pairs.size()) +
                     " pairs, split seed " + std::to_string(evaluation.seed);
  Steps steps(progress, plan.kinds.size() * plan.feature_sets.size());
  std::vector<TrainingResult> results;
  for (MatcherKind kind : plan.kinds) {
    for (FeatureSet set : plan.feature_sets) {
      steps.begin(stepName(kind, set));
      TrainingResult result;
      result.kind = kind;
      result.feature_set = set;
      trainKept(result, split.train, plan.params);
      result.confusion = countConfusion(*result.matcher, split.test);
      result.metrics = metricsOf(result.confusion);
      result.training_note = note;
      results.push_back(std::move(result));
      steps.end();
    }
  }
  steps.finish();
  return results;
}

std::vector<TrainingResult> runKFold(const std::vector<LabelledPair>& pairs,
                                     const TrainingPlan& plan, Progress* progress) {
  const Evaluation& evaluation = plan.evaluation;
  const auto folds = foldIndices(pairs.size(), evaluation.folds, evaluation.seed);
  // The train and test parts of each fold, built once for every model.
  std::vector<Split> parts(folds.size());
  for (std::size_t f = 0; f < folds.size(); ++f) {
    for (std::size_t g = 0; g < folds.size(); ++g) {
      auto& part = g == f ? parts[f].test : parts[f].train;
      for (std::size_t index : folds[g]) {
        part.push_back(pairs[index]);
      }
    }
  }
  const std::string k = std::to_string(evaluation.folds);
  const std::string note = "all " + std::to_string(pairs.size()) + " pairs, after " + k +
                           "-fold cross-validation with seed " + std::to_string(evaluation.seed);
  Steps steps(progress, plan.kinds.size() * plan.feature_sets.size() * (folds.size() + 1));
  std::vector<TrainingResult> results;
  for (MatcherKind kind : plan.kinds) {
    for (FeatureSet set : plan.feature_sets) {
      TrainingResult result;
      result.kind = kind;
      result.feature_set = set;
      for (std::size_t f = 0; f < parts.size(); ++f) {
        const std::string fold = "fold " + std::to_string(f + 1) + " of " + k;
        steps.begin(stepName(kind, set) + ": " + fold);
        try {
          const auto matcher = trainMatcher(kind, set, parts[f].train, plan.params);
          result.confusion += countConfusion(*matcher, parts[f].test);
        } catch (const std::invalid_argument& e) {
          throw std::invalid_argument(fold + ": " + e.what());
        }
        steps.end();
      }
      result.metrics = metricsOf(result.confusion);
      steps.begin(stepName(kind, set) + ": all pairs");
      trainKept(result, pairs, plan.params);
      result.training_note = note;
      results.push_back(std::move(result));
      steps.end();
    }
  }
  steps.finish();
  return results;
}


}  // namespace

std::vector<std::vector<std::size_t>> foldIndices(std::size_t count, int k, std::uint64_t seed) {
  if (k < 2 || static_cast<std::size_t>(k) > count) {
    throw std::invalid_argument("k-fold needs 2 ≤ k ≤ " + std::to_string(count) +
                                " (the number of pairs), got " + std::to_string(k));
  }
  std::vector<std::size_t> order(count);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::mt19937_64 generator(seed);
  std::shuffle(order.begin(), order.end(), generator);
  std::vector<std::vector<std::size_t>> folds(static_cast<std::size_t>(k));
  std::size_t begin = 0;
  for (std::size_t f = 0; f < folds.size(); ++f) {
    const std::size_t size = count / folds.size() + (f < count % folds.size() ? 1 : 0);
    folds[f].assign(order.begin() + begin, order.begin() + begin + size);
    begin += size;
  }
  return folds;
}

std::vector<TrainingResult> runTraining(const std::vector<LabelledPair>& pairs,
                                        const TrainingPlan& plan, Progress* progress) {
  checkPlan(pairs, plan);
  return plan.evaluation.method == Evaluation::Method::kKFold ? runKFold(pairs, plan, progress)
                                                              : runHoldout(pairs, plan, progress);
}

std::vector<LabelledPair> testPairsOf(const std::vector<LabelledPair>& pairs,
                                      const Evaluation& evaluation) {
  switch (evaluation.method) {
    case Evaluation::Method::kHoldout:
      return splitPairs(pairs, evaluation.train_fraction, evaluation.seed).test;
    case Evaluation::Method::kKFold:
      return pairs;
    case Evaluation::Method::kHeldOut:
      break;
  }
  return evaluation.held_out;
}

anchoring::MatcherMetadata metadataOf(const TrainingResult& result, const std::string& sources) {
  anchoring::MatcherMetadata metadata;
  metadata.kind = result.kind;
  metadata.feature_set = result.feature_set;
  metadata.training_data_hash = result.training_data_hash;
  metadata.training_samples = result.training_samples;
  metadata.training_source = sources + " (" + result.training_note + ")";
  metadata.metrics = result.metrics;
  metadata.created = utcTimestamp();
  metadata.anchorlab_version = versionString();
  return metadata;
}

}  // namespace anchorlab::learning
