#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <anchorlab/anchoring/learned_matcher.hpp>
#include <anchorlab/anchoring/matcher_metadata.hpp>
#include <anchorlab/common/progress.hpp>
#include <anchorlab/learning/labelled_pair.hpp>
#include <anchorlab/learning/matcher_trainer.hpp>

namespace anchorlab::learning {

/// How the models of a training run are measured.
struct Evaluation {
  enum class Method {
    /// The paper's way: one seeded split (splitPairs); train on `train_fraction`, test on the
    /// rest. The model kept is the one trained on the train part.
    kHoldout,
    /// `folds` seeded folds of (nearly) equal size; each fold is tested once by a model trained
    /// on the others, and the counts are summed over the folds. The model kept is then trained
    /// on all pairs. Folds are not stratified by label, like splitPairs.
    kKFold,
    /// Train on all pairs, test on `held_out` (labels from inputs the training never saw, e.g.
    /// other scenario variants and seeds). The model kept is the one trained on all pairs.
    kHeldOut,
  };
  Method method = Method::kHoldout;
  /// Holdout only: fraction of the pairs that train, in (0, 1).
  double train_fraction = 0.7;
  /// k-fold only: number of folds, at least 2 and at most the number of pairs.
  int folds = 5;
  /// Seed of the shuffle behind the split or the folds.
  std::uint64_t seed = 1;
  /// Held-out only: the test pairs (not empty).
  std::vector<LabelledPair> held_out;
};

/// The pairs a plan's models are tested on: the test part of the split (holdout), every pair
/// (k-fold, each by the model that did not train on it) or `held_out`.
std::vector<LabelledPair> testPairsOf(const std::vector<LabelledPair>& pairs,
                                      const Evaluation& evaluation);

/// What to train: every kind with every feature set, measured by `evaluation`.
struct TrainingPlan {
  /// Learned kinds (not kRule), in the order the results come back.
  std::vector<anchoring::MatcherKind> kinds;
  /// Feature sets per kind: with time is the paper's column A, without time column B.
  std::vector<anchoring::FeatureSet> feature_sets{anchoring::FeatureSet::kWithTime,
                                                  anchoring::FeatureSet::kWithoutTime};
  Evaluation evaluation;
  TrainingParams params;
};

/// The outcome for one kind × feature set.
struct TrainingResult {
  anchoring::MatcherKind kind = anchoring::MatcherKind::kSvm;
  anchoring::FeatureSet feature_set = anchoring::FeatureSet::kWithTime;
  /// Held-out metrics of the match class: on the test part (holdout) or over all test folds
  /// (k-fold; `samples` is then every pair).
  anchoring::MatchMetrics metrics;
  /// The held-out decisions behind `metrics`, summed over the folds for k-fold.
  ConfusionCounts confusion;
  /// The model to use or save: trained on the train part (holdout) or on all pairs after the
  /// folds measured it (k-fold). Not shared with any other result.
  std::shared_ptr<anchoring::LearnedMatcher> matcher;
  /// The pairs `matcher` was trained on: their hash (hashLabelledPairs) and count.
  std::string training_data_hash;
  std::size_t training_samples = 0;
  /// What `matcher` was trained on, e.g. "70 % of 1000 pairs, split seed 1" (holdout) or
  /// "all 1000 pairs, after 5-fold cross-validation with seed 1" (k-fold).
  std::string training_note;
  /// Wall time of training `matcher`, seconds (the fold models are not counted).
  double training_seconds = 0.0;
};

/// The test folds of k-fold cross-validation over `count` pairs: indices into the pairs, a
/// seeded shuffle (the generator splitPairs uses) cut into `k` folds whose sizes differ by at most
/// one; every index is in exactly one fold. Throws std::invalid_argument unless 2 ≤ k ≤ count.
std::vector<std::vector<std::size_t>> foldIndices(std::size_t count, int k, std::uint64_t seed);

/// Trains and measures every kind × feature set of `plan` on `pairs`, in plan order (kind major).
/// `progress` (may be null; owned by the caller) gets the fraction of models done and is polled
/// before every model, fold models included; when it turns cancelled, throws `Cancelled`.
/// Throws std::invalid_argument for an empty plan, the rule kind, bad evaluation parameters,
/// or data a model cannot be trained on (no pairs, a single class in a training part).
std::vector<TrainingResult> runTraining(const std::vector<LabelledPair>& pairs,
                                        const TrainingPlan& plan, Progress* progress);

/// The sidecar of a result's model: kind, feature set, training data, metrics, the current
/// UTC time and version. `sources` names where the pairs came from (files, stores); the result's
/// training note is appended in parentheses.
anchoring::MatcherMetadata metadataOf(const TrainingResult& result, const std::string& sources);

}  // namespace anchorlab::learning
