#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include <anchorlab/anchoring/learned_matcher.hpp>
#include <anchorlab/anchoring/matcher_metadata.hpp>
#include <anchorlab/learning/labelled_pair.hpp>

namespace anchorlab::learning {

/// Training parameters of the four learned kinds (DESIGN.md §1.4).
struct TrainingParams {
  /// ν of the ν-SVM, in (0, 1].
  double svm_nu = 0.1;
  /// "inter" (histogram intersection), "rbf" or "linear".
  std::string svm_kernel = "inter";
  /// Hidden layer sizes of the MLP; input and output (2) layers are added.
  std::vector<int> mlp_hidden_layers{10, 15};
  /// Back-propagation: iterations, weight-gradient scale and momentum.
  int mlp_max_iterations = 1000;
  double mlp_learning_rate = 0.1;
  double mlp_momentum = 0.1;
  /// Neighbours of the k-NN.
  int knn_k = 3;
};

/// Trains a matcher of `kind` (not kRule) on `pairs` with both labels present.
/// Throws std::invalid_argument for empty data, a single class, or bad parameters.
std::shared_ptr<anchoring::LearnedMatcher> trainMatcher(anchoring::MatcherKind kind,
                                                        anchoring::FeatureSet set,
                                                        const std::vector<LabelledPair>& pairs,
                                                        const TrainingParams& params);

/// How a matcher's decisions (score > 0: match) fall against the labels, counted in pairs; the
/// match class is the positive one.
struct ConfusionCounts {
  std::size_t true_positives = 0;
  std::size_t false_positives = 0;
  std::size_t true_negatives = 0;
  std::size_t false_negatives = 0;

  std::size_t total() const {
    return true_positives + false_positives + true_negatives + false_negatives;
  }
  ConfusionCounts& operator+=(const ConfusionCounts& other);
};

/// The decisions of `matcher` on `pairs` against their labels.
ConfusionCounts countConfusion(const anchoring::Matcher& matcher,
                               const std::vector<LabelledPair>& pairs);

/// Accuracy, and precision / recall / F1 of the match class, from counts (0 where a ratio has
/// no denominator); `samples` is the total count.
anchoring::MatchMetrics metricsOf(const ConfusionCounts& counts);

/// Accuracy, and precision / recall / F1 of the match class, of `matcher` on `pairs`.
anchoring::MatchMetrics evaluateMatcher(const anchoring::Matcher& matcher,
                                        const std::vector<LabelledPair>& pairs);

}  // namespace anchorlab::learning
