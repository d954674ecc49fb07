#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <anchorlab/classification/novelty_model.hpp>

namespace anchorlab::classification {

/// Held-out quality of a classifier.
struct ClassifierMetrics {
  /// Fraction of the held-out segments whose most likely label is the true one.
  double accuracy = 0.0;
  /// Held-out segments.
  std::size_t samples = 0;
  /// confusion[t][p]: held-out segments of true label t (index into the labels) answered p.
  std::vector<std::vector<std::size_t>> confusion;
};

/// The sidecar written beside a feature classifier as `<model>.meta.json` (schema
/// resources/schemas/classifier-metadata.schema.json). Unlike a matcher's, it is required: the
/// labels live only here (the forest answers label indices).
struct ClassifierMetadata {
  /// "random_forest", the only kind so far.
  std::string kind = "random_forest";
  /// The labels, in the order of the forest's responses (0, 1, …).
  std::vector<std::string> labels;
  /// segment_features.hpp's layout version and feature count the model was trained with.
  int feature_layout_version = 0;
  int feature_count = 0;
  /// Where the training segments came from (scenarios, directories), free text.
  std::string training_source;
  /// Training segments, in total and per label.
  std::size_t training_samples = 0;
  std::map<std::string, std::size_t> training_counts;
  /// Seed of the stratified 70/30 split.
  std::uint64_t split_seed = 0;
  std::optional<ClassifierMetrics> metrics;
  /// How unlike its training segments a segment may be before it is unknown; models trained
  /// before it existed have none and never answer unknown.
  std::optional<NoveltyModel> novelty;
  /// ISO-8601 UTC time of training.
  std::string created;
  /// anchorlab version that wrote it.
  std::string anchorlab_version;
};

}  // namespace anchorlab::classification
