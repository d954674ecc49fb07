#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace anchorlab::classification {

/// The class a segment gets when the classifier does not know it (README "Unknown objects"):
/// anchors of such segments are `object-1`, `object-2`, …
inline constexpr const char* kUnknownLabel = "object";

/// The features the novelty model compares: the shape features and the colour's statistics
/// (segment_features.hpp, indices 0–19), not the histogram bins, so a cup in a colour never
/// trained on is still a cup (with the bins, 37 % of unseen simulated variants were unknown).
inline constexpr int kNoveltyFeatureCount = 20;

/// What the training segments of a feature classifier looked like, to tell a segment unlike any
/// of them. Features are standardized by the training set's mean and spread (the standard
/// deviation, but at least a twentieth of the feature's training range and 0.01, so a feature
/// nearly constant in training does not decide alone); a segment's distance is the root mean
/// square of its standardized features' differences to the nearest label's centre. A segment
/// is unknown when that distance exceeds `max_distance` or the classifier's most likely label
/// has less than `min_confidence`, both calibrated on held-out segments of the training data.
struct NoveltyModel {
  std::vector<double> mean;
  std::vector<double> scale;
  /// Per label, the centre of its training segments in standardized features.
  std::map<std::string, std::vector<double>> centres;
  double max_distance = 0.0;
  double min_confidence = 0.0;
  /// The held-out segments the thresholds were calibrated on, and the quantile of their
  /// distances that `max_distance` is a margin above.
  std::size_t calibration_samples = 0;
  double calibration_quantile = 0.995;
  double calibration_margin = 1.25;

  bool empty() const { return mean.empty(); }
  /// The distance of `features` (their first mean.size(), at least that many) to the nearest
  /// centre.
  double distance(const std::vector<float>& features) const;
  /// Whether a segment with these features, whose most likely label has `confidence`, is
  /// unknown.
  bool isUnknown(const std::vector<float>& features, double confidence) const;
};

/// Fits the standardization and the centres to `features` (rows of one length) with their
/// `labels`. Throws std::invalid_argument for no rows, rows of different lengths or a label
/// count that differs from the rows'.
NoveltyModel fitNovelty(const std::vector<std::vector<float>>& features,
                        const std::vector<std::string>& labels);

/// Sets `model`'s thresholds from held-out segments: `distances` (NoveltyModel::distance) and
/// `confidences` (the classifier's most likely label's probability). max_distance is
/// calibration_margin × the calibration_quantile of the distances; min_confidence is the
/// smaller of 0.5 and the 1st percentile of the confidences. Throws std::invalid_argument when
/// there are none.
void calibrateNovelty(NoveltyModel& model, std::vector<double> distances,
                      std::vector<double> confidences);

/// The sidecar's "novelty" object, and back; fromJson (for a classifier of `feature_count`
/// features) throws std::invalid_argument naming the field that is missing or malformed.
nlohmann::json noveltyJson(const NoveltyModel& model);
NoveltyModel noveltyFromJson(const nlohmann::json& value, int feature_count);

}  // namespace anchorlab::classification
