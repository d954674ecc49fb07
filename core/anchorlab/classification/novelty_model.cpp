#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <anchorlab/classification/novelty_model.hpp>

namespace anchorlab::classification {
namespace {

constexpr double kRangeFraction = 0.05;
constexpr double kMinScale = 0.01;

double quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  const auto index = static_cast<std::size_t>(
      std::min<double>(static_cast<double>(values.size() - 1), std::floor(q * values.size())));
  return values[index];
}

std::vector<double> numbers(const nlohmann::json& value, const std::string& field,
                            std::size_t count) {
  if (!value.is_array() || value.size() != count) {
    throw std::invalid_argument("novelty." + field + ": expected " + std::to_string(count) +
                                " numbers");
  }
  std::vector<double> out;
  for (const nlohmann::json& x : value) {
    if (!x.is_number()) {
      throw std::invalid_argument("novelty." + field + ": expected numbers");
    }
    out.push_back(x.get<double>());
  }
  return out;
}

}  // namespace

double NoveltyModel::distance(const std::vector<float>& features) const {
  if (features.size() < mean.size()) {
    throw std::invalid_argument("novelty model takes " + std::to_string(mean.size()) +
                                " features, got " + std::to_string(features.size()));
  }
  double best = std::numeric_limits<double>::infinity();
  for (const auto& [label, centre] : centres) {
    double sum = 0.0;
    for (std::size_t f = 0; f < mean.size(); ++f) {
      const double z = (features[f] - mean[f]) / scale[f] - centre[f];
      sum += z * z;
    }
    best = std::min(best, std::sqrt(sum / static_cast<double>(mean.size())));
  }
  return best;
}

bool NoveltyModel::isUnknown(const std::vector<float>& features, double confidence) const {
  return confidence < min_confidence || distance(features) > max_distance;
}

NoveltyModel fitNovelty(const std::vector<std::vector<float>>& features,
                        const std::vector<std::string>& labels) {
  if (features.empty() || features.size() != labels.size()) {
    throw std::invalid_argument("novelty model: needs one label per feature row, and rows");
  }
  const std::size_t count = features.front().size();
  NoveltyModel model;
  model.mean.assign(count, 0.0);
  std::vector<double> square(count, 0.0);
  std::vector<double> low(count, std::numeric_limits<double>::infinity());
  std::vector<double> high(count, -std::numeric_limits<double>::infinity());
  for (const std::vector<float>& row : features) {
    if (row.size() != count) {
      throw std::invalid_argument("novelty model: feature rows of different lengths");
    }
    for (std::size_t f = 0; f < count; ++f) {
      model.mean[f] += row[f];
      square[f] += static_cast<double>(row[f]) * row[f];
      low[f] = std::min<double>(low[f], row[f]);
      high[f] = std::max<double>(high[f], row[f]);
    }
  }
  const auto n = static_cast<double>(features.size());
  model.scale.resize(count);
  for (std::size_t f = 0; f < count; ++f) {
    model.mean[f] /= n;
    const double variance = std::max(0.0, square[f] / n - model.mean[f] * model.mean[f]);
    model.scale[f] =
        std::max({std::sqrt(variance), kRangeFraction * (high[f] - low[f]), kMinScale});
  }
  std::map<std::string, std::size_t> members;
  for (std::size_t row = 0; row < features.size(); ++row) {
    std::vector<double>& centre = model.centres[labels[row]];
    centre.resize(count, 0.0);
    for (std::size_t f = 0; f < count; ++f) {
      centre[f] += (features[row][f] - model.mean[f]) / model.scale[f];
    }
    ++members[labels[row]];
  }
  for (auto& [label, centre] : model.centres) {
    for (double& x : centre) {
      x /= static_cast<double>(members[label]);
    }
  }
  return model;
}

void calibrateNovelty(NoveltyModel& model, std::vector<double> distances,
                      std::vector<double> confidences) {
  if (distances.empty() || confidences.empty()) {
    throw std::invalid_argument("novelty model: no held-out segments to calibrate on");
  }
  model.calibration_samples = distances.size();
  model.max_distance =
      model.calibration_margin * quantile(std::move(distances), model.calibration_quantile);
  model.min_confidence = std::min(0.5, quantile(std::move(confidences), 0.01));
}

nlohmann::json noveltyJson(const NoveltyModel& model) {
  return {{"mean", model.mean},
          {"scale", model.scale},
          {"centres", model.centres},
          {"max_distance", model.max_distance},
          {"min_confidence", model.min_confidence},
          {"calibration_samples", model.calibration_samples},
          {"calibration_quantile", model.calibration_quantile},
          {"calibration_margin", model.calibration_margin}};
}

NoveltyModel noveltyFromJson(const nlohmann::json& value, int feature_count) {
  if (!value.is_object()) {
    throw std::invalid_argument("novelty: expected an object");
  }
  NoveltyModel model;
  for (const char* field : {"mean", "scale", "centres", "max_distance", "min_confidence",
                            "calibration_samples", "calibration_quantile", "calibration_margin"}) {
    if (!value.contains(field)) {
      throw std::invalid_argument(std::string("novelty.") + field + ": missing");
    }
  }
  if (!value.at("mean").is_array() || value.at("mean").empty() ||
      value.at("mean").size() > static_cast<std::size_t>(feature_count)) {
    throw std::invalid_argument("novelty.mean: expected 1 to " + std::to_string(feature_count) +
                                " numbers");
  }
  const std::size_t count = value.at("mean").size();
  model.mean = numbers(value.at("mean"), "mean", count);
  model.scale = numbers(value.at("scale"), "scale", count);
  if (std::any_of(model.scale.begin(), model.scale.end(), [](double s) { return !(s > 0.0); })) {
    throw std::invalid_argument("novelty.scale: every value must be > 0");
  }
  if (!value.at("centres").is_object() || value.at("centres").empty()) {
    throw std::invalid_argument("novelty.centres: expected an object of labels");
  }
  for (const auto& [label, centre] : value.at("centres").items()) {
    model.centres[label] = numbers(centre, "centres." + label, count);
  }
  for (const auto& [field, target] :
       {std::pair<const char*, double*>{"max_distance", &model.max_distance},
        {"min_confidence", &model.min_confidence},
        {"calibration_quantile", &model.calibration_quantile},
        {"calibration_margin", &model.calibration_margin}}) {
    if (!value.at(field).is_number()) {
      throw std::invalid_argument(std::string("novelty.") + field + ": expected a number");
    }
    *target = value.at(field).get<double>();
  }
  if (!value.at("calibration_samples").is_number_unsigned()) {
    throw std::invalid_argument("novelty.calibration_samples: expected a count");
  }
  model.calibration_samples = value.at("calibration_samples").get<std::size_t>();
  return model;
}

}  // namespace anchorlab::classification
