#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <anchorlab/classification/classifier_metadata.hpp>
#include <anchorlab/classification/feature_classifier.hpp>
#include <anchorlab/classification/labelled_segment.hpp>

namespace anchorlab::classification {

/// Training parameters of the feature classifier's random forest.
struct ForestParams {
  /// Trees in the forest (each one vote).
  int tree_count = 60;
  /// Deepest split of a tree.
  int max_depth = 12;
  /// A node with fewer training segments than this is not split.
  int min_sample_count = 2;
  /// Features tried at each split; 0 takes √(feature count), OpenCV's default.
  int active_var_count = 0;
};

/// Indices of a stratified split: per label, `train_fraction` of its segments (rounded, at
/// least one when the label has two or more) train, the rest test; shuffled by `seed`.
struct StratifiedSplit {
  std::vector<std::size_t> train;
  std::vector<std::size_t> test;
};

/// Splits `segments` by label. Deterministic for `seed`. Throws std::invalid_argument for a
/// fraction outside (0, 1].
StratifiedSplit stratifiedSplit(const std::vector<LabelledSegment>& segments, double train_fraction,
                                std::uint64_t seed);

/// The sorted distinct labels of `segments`.
std::vector<std::string> labelsOf(const std::vector<LabelledSegment>& segments);

/// Trains a feature classifier on the segments at `indices` (all when empty) over `labels`
/// (labelsOf(segments) when empty). Throws std::invalid_argument for no segments, a segment
/// whose label is not in `labels`, or bad parameters; std::runtime_error naming the segment's
/// source when its features cannot be computed.
std::shared_ptr<FeatureClassifier> trainFeatureClassifier(
    const std::vector<LabelledSegment>& segments, const std::vector<std::size_t>& indices,
    std::vector<std::string> labels, const ForestParams& params);

/// Accuracy and confusion matrix (over `labels`, rows true, columns answered) of `classifier`
/// on the segments at `indices`. A segment whose answer is empty or outside `labels` counts as
/// wrong and is left out of the matrix.
ClassifierMetrics evaluateClassifier(const Classifier& classifier,
                                     const std::vector<LabelledSegment>& segments,
                                     const std::vector<std::size_t>& indices,
                                     const std::vector<std::string>& labels);

/// The novelty model of `classifier` (README "Unknown objects"): fitted to the features of the
/// segments at `train`, its thresholds calibrated on those at `held_out` (the classifier's own
/// confidences there). Throws std::invalid_argument when either is empty, std::runtime_error
/// naming a segment whose features cannot be computed.
NoveltyModel fitNoveltyModel(const FeatureClassifier& classifier,
                             const std::vector<LabelledSegment>& segments,
                             const std::vector<std::size_t>& train,
                             const std::vector<std::size_t>& held_out);

/// A classifier trained on a stratified split and measured on the rest, with its unknown class
/// calibrated on the same held-out segments: what `train-classifier` and the training dialog
/// report.
struct HeldOutTraining {
  std::vector<std::string> labels;
  StratifiedSplit split;
  /// Segments per label, all and in the training part.
  std::map<std::string, std::size_t> counts;
  std::map<std::string, std::size_t> train_counts;
  /// Trained on the training part, with its novelty model set.
  std::shared_ptr<FeatureClassifier> classifier;
  /// On the held-out part, without and with the unknown class.
  ClassifierMetrics metrics;
  ClassifierMetrics with_unknown;
  double training_seconds = 0.0;
  double classify_ms = 0.0;
};

/// Trains on `train_fraction` of each label's segments (stratifiedSplit with `seed`) and
/// measures on the rest; the unknown class is calibrated on the rest, and with fewer than
/// kCrossValidatedCalibrationBelow of them on the training part's out-of-fold answers too. Throws std::invalid_argument for fewer than two labels or no
/// held-out segment (each label needs two segments for one to be held out), plus what
/// trainFeatureClassifier and fitNoveltyModel throw.
HeldOutTraining trainWithHeldOut(const std::vector<LabelledSegment>& segments,
                                 double train_fraction, std::uint64_t seed,
                                 const ForestParams& params);

/// As fitNoveltyModel, with more evidence for the thresholds: besides the held-out segments'
/// distances and confidences, those of each training segment answered by a forest and centres
/// fitted without its fold (`folds` stratified folds of `train`, dealt after a shuffle by
/// `seed`, forests with `params` over `labels`). For small training sets, whose held-out part
/// is too small to estimate a 99.5 % quantile. Throws std::invalid_argument for empty parts or
/// fewer than two folds.
NoveltyModel fitNoveltyModelCrossValidated(const FeatureClassifier& classifier,
                                           const std::vector<LabelledSegment>& segments,
                                           const std::vector<std::size_t>& train,
                                           const std::vector<std::size_t>& held_out,
                                           const std::vector<std::string>& labels,
                                           const ForestParams& params, int folds,
                                           std::uint64_t seed);

/// trainWithHeldOut calibrates the unknown class cross-validated (5 folds) when fewer held-out
/// segments than this are left.
inline constexpr std::size_t kCrossValidatedCalibrationBelow = 200;

/// The sidecar of `trained`'s classifier: trained on `sources` with split seed `seed`, its
/// held-out figures with the unknown class, its novelty model, created now by this version.
ClassifierMetadata metadataOf(const HeldOutTraining& trained, const std::string& sources,
                              std::uint64_t seed);

/// The most likely label of a distribution (the first of equals in label order), or "" when
/// it is empty.
std::string topLabel(const ClassDistribution& distribution);

}  // namespace anchorlab::classification
