#include <algorithm>
#include <chrono>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <stdexcept>

#include <anchorlab/classification/classifier_trainer.hpp>
#include <anchorlab/classification/segment_features.hpp>
#include <anchorlab/common/utc_time.hpp>
#include <anchorlab/common/version.hpp>

namespace anchorlab::classification {

StratifiedSplit stratifiedSplit(const std::vector<LabelledSegment>& segments, double train_fraction,
                                std::uint64_t seed) {
  if (!(train_fraction > 0.0 && train_fraction <= 1.0)) {
    throw std::invalid_argument("train fraction must be in (0, 1]");
  }
  std::map<std::string, std::vector<std::size_t>> by_label;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    by_label[segments[i].label].push_back(i);
  }
  // std::shuffle's result depends on the library; a plain Fisher–Yates on mt19937_64 does not.
  std::mt19937_64 rng(seed);
  StratifiedSplit split;
  for (auto& [label, members] : by_label) {
    for (std::size_t i = members.size(); i > 1; --i) {
      std::swap(members[i - 1], members[rng() % i]);
    }
    std::size_t train = static_cast<std::size_t>(train_fraction * members.size() + 0.5);
    if (members.size() >= 2) {
      train = std::clamp<std::size_t>(train, 1, members.size() - (train_fraction < 1.0 ? 1 : 0));
    }
    split.train.insert(split.train.end(), members.begin(),
                       members.begin() + static_cast<std::ptrdiff_t>(train));
    split.test.insert(split.test.end(), members.begin() + static_cast<std::ptrdiff_t>(train),
                      members.end());
  }
  std::sort(split.train.begin(), split.train.end());
  std::sort(split.test.begin(), split.test.end());
  return split;
}

std::vector<std::string> labelsOf(const std::vector<LabelledSegment>& segments) {
  std::set<std::string> labels;
  for (const LabelledSegment& segment : segments) {
    labels.insert(segment.label);
  }
  return {labels.begin(), labels.end()};
}

std::shared_ptr<FeatureClassifier> trainFeatureClassifier(
    const std::vector<LabelledSegment>& segments, const std::vector<std::size_t>& indices,
    std::vector<std::string> labels, const ForestParams& params) {
  std::vector<std::size_t> chosen = indices;
  if (chosen.empty()) {
    chosen.resize(segments.size());
    std::iota(chosen.begin(), chosen.end(), std::size_t{0});
  }
  if (chosen.empty()) {
    throw std::invalid_argument("no labelled segments to train on");
  }
  if (labels.empty()) {
    labels = labelsOf(segments);
  }
  if (params.tree_count < 1 || params.max_depth < 1 || params.min_sample_count < 1 ||
      params.active_var_count < 0) {
    throw std::invalid_argument(
        "forest needs tree_count, max_depth and min_sample_count ≥ 1 and active_var_count ≥ 0");
  }
  cv::Mat samples(static_cast<int>(chosen.size()), kFeatureCount, CV_32F);
  cv::Mat responses(static_cast<int>(chosen.size()), 1, CV_32S);
  for (std::size_t row = 0; row < chosen.size(); ++row) {
    const LabelledSegment& segment = segments.at(chosen[row]);
    const auto label = std::find(labels.begin(), labels.end(), segment.label);
    if (label == labels.end()) {
      throw std::invalid_argument(segment.source + ": label '" + segment.label +
                                  "' is not among the classifier's labels");
    }
    std::vector<float> features;
    try {
      features = segmentFeatures(segment.input());
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(segment.source + ": " + e.what());
    }
    std::copy(features.begin(), features.end(), samples.ptr<float>(static_cast<int>(row)));
    responses.at<int>(static_cast<int>(row)) = static_cast<int>(label - labels.begin());
  }
  cv::Ptr<cv::ml::RTrees> forest = cv::ml::RTrees::create();
  forest->setMaxDepth(params.max_depth);
  forest->setMinSampleCount(params.min_sample_count);
  forest->setActiveVarCount(params.active_var_count);
  forest->setCalculateVarImportance(false);
  forest->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER, params.tree_count, 0.0));
  // Categorical responses: a classification forest, not a regression one.
  cv::Mat var_type(kFeatureCount + 1, 1, CV_8U, cv::Scalar(cv::ml::VAR_ORDERED));
  var_type.at<std::uint8_t>(kFeatureCount) = cv::ml::VAR_CATEGORICAL;
  // OpenCV draws the trees' bootstrap samples and split candidates from the thread's global
  // generator: start it from its initial state, so a forest depends on its segments only, not
  // on what the process trained before.
  cv::theRNG() = cv::RNG();
  forest->train(cv::ml::TrainData::create(samples, cv::ml::ROW_SAMPLE, responses, cv::noArray(),
                                          cv::noArray(), cv::noArray(), var_type));
  return std::make_shared<FeatureClassifier>(forest, std::move(labels), "trained in memory");
}

namespace {

std::vector<float> featuresOf(const LabelledSegment& segment) {
  try {
    return segmentFeatures(segment.input());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(segment.source + ": " + e.what());
  }
}

}  // namespace

namespace {

// The novelty model's standardization and centres, fitted to the segments at `indices`.
NoveltyModel fitCentres(const std::vector<LabelledSegment>& segments,
                        const std::vector<std::size_t>& indices) {
  std::vector<std::vector<float>> features;
  std::vector<std::string> labels;
  for (const std::size_t index : indices) {
    std::vector<float> row = featuresOf(segments.at(index));
    row.resize(kNoveltyFeatureCount);
    features.push_back(std::move(row));
    labels.push_back(segments.at(index).label);
  }
  return fitNovelty(features, labels);
}

// Appends, for each segment at `indices`, its distance to `model`'s centres and the confidence
// of `classifier`'s most likely label.
void collectEvidence(const FeatureClassifier& classifier, const NoveltyModel& model,
                     const std::vector<LabelledSegment>& segments,
                     const std::vector<std::size_t>& indices, std::vector<double>& distances,
                     std::vector<double>& confidences) {
  for (const std::size_t index : indices) {
    const std::vector<float> held = featuresOf(segments.at(index));
    distances.push_back(model.distance(held));
    double top = 0.0;
    for (const auto& [label, p] : classifier.classifyFeatures(held)) {
      top = std::max(top, p);
    }
    confidences.push_back(top);
  }
}

}  // namespace

NoveltyModel fitNoveltyModel(const FeatureClassifier& classifier,
                             const std::vector<LabelledSegment>& segments,
                             const std::vector<std::size_t>& train,
                             const std::vector<std::size_t>& held_out) {
  if (train.empty() || held_out.empty()) {
    throw std::invalid_argument(
        "the unknown class needs training and held-out segments to calibrate on");
  }
  NoveltyModel model = fitCentres(segments, train);
  std::vector<double> distances;
  std::vector<double> confidences;
  collectEvidence(classifier, model, segments, held_out, distances, confidences);
  calibrateNovelty(model, std::move(distances), std::move(confidences));
  return model;
}

NoveltyModel fitNoveltyModelCrossValidated(const FeatureClassifier& classifier,
                                           const std::vector<LabelledSegment>& segments,
                                           const std::vector<std::size_t>& train,
                                           const std::vector<std::size_t>& held_out,
                                           const std::vector<std::string>& labels,
                                           const ForestParams& params, int folds,
                                           std::uint64_t seed) {
  if (train.empty() || held_out.empty() || folds < 2) {
    throw std::invalid_argument(
        "the unknown class needs training and held-out segments and two folds to calibrate on");
  }
  NoveltyModel model = fitCentres(segments, train);
  std::vector<double> distances;
  std::vector<double> confidences;
  collectEvidence(classifier, model, segments, held_out, distances, confidences);
  // Folds of the training part, each label dealt round them after a seeded shuffle.
  std::map<std::string, std::vector<std::size_t>> by_label;
  for (const std::size_t index : train) {
    by_label[segments.at(index).label].push_back(index);
  }
  std::mt19937_64 rng(seed);
  std::vector<std::vector<std::size_t>> fold_members(static_cast<std::size_t>(folds));
  std::size_t dealt = 0;
  for (auto& [label, members] : by_label) {
    for (std::size_t i = members.size(); i > 1; --i) {
      std::swap(members[i - 1], members[rng() % i]);
    }
    for (const std::size_t index : members) {
      fold_members[dealt++ % fold_members.size()].push_back(index);
    }
  }
  for (std::size_t f = 0; f < fold_members.size(); ++f) {
    std::vector<std::size_t> rest;
    for (std::size_t g = 0; g < fold_members.size(); ++g) {
      if (g != f) {
        rest.insert(rest.end(), fold_members[g].begin(), fold_members[g].end());
      }
    }
    if (fold_members[f].empty() || rest.empty()) {
      continue;
    }
    const auto fold_classifier = trainFeatureClassifier(segments, rest, labels, params);
    collectEvidence(*fold_classifier, fitCentres(segments, rest), segments, fold_members[f],
                    distances, confidences);
  }
  calibrateNovelty(model, std::move(distances), std::move(confidences));
  return model;
}

std::string topLabel(const ClassDistribution& distribution) {
  std::string best;
  double best_p = -1.0;
  for (const auto& [label, p] : distribution) {
    if (p > best_p) {
      best = label;
      best_p = p;
    }
  }
  return best;
}

ClassifierMetrics evaluateClassifier(const Classifier& classifier,
                                     const std::vector<LabelledSegment>& segments,
                                     const std::vector<std::size_t>& indices,
                                     const std::vector<std::string>& labels) {
  ClassifierMetrics metrics;
  metrics.samples = indices.size();
  metrics.confusion.assign(labels.size(), std::vector<std::size_t>(labels.size(), 0));
  std::size_t right = 0;
  for (std::size_t index : indices) {
    const LabelledSegment& segment = segments.at(index);
    const auto truth = std::find(labels.begin(), labels.end(), segment.label);
    const std::string answer = topLabel(classifier.classify(segment.input()));
    const auto answered = std::find(labels.begin(), labels.end(), answer);
    if (truth == labels.end() || answered == labels.end()) {
      continue;
    }
    ++metrics.confusion[static_cast<std::size_t>(truth - labels.begin())]
                       [static_cast<std::size_t>(answered - labels.begin())];
    right += truth == answered ? 1 : 0;
  }
  metrics.accuracy = indices.empty() ? 0.0 : static_cast<double>(right) / indices.size();
  return metrics;
}

HeldOutTraining trainWithHeldOut(const std::vector<LabelledSegment>& segments,
                                 double train_fraction, std::uint64_t seed,
                                 const ForestParams& params) {
  using Clock = std::chrono::steady_clock;
  HeldOutTraining result;
  result.labels = labelsOf(segments);
  if (result.labels.size() < 2) {
    throw std::invalid_argument("segments of at least two labels are needed, got " +
                                std::to_string(result.labels.size()));
  }
  result.split = stratifiedSplit(segments, train_fraction, seed);
  if (result.split.test.empty()) {
    throw std::invalid_argument(
        "no segment is left to measure on: label each class at least twice");
  }
  for (const LabelledSegment& segment : segments) {
    ++result.counts[segment.label];
  }
  for (std::size_t index : result.split.train) {
    ++result.train_counts[segments[index].label];
  }
  const auto train_start = Clock::now();
  result.classifier = trainFeatureClassifier(segments, result.split.train, result.labels, params);
  result.training_seconds =
      std::chrono::duration<double>(Clock::now() - train_start).count();
  const auto test_start = Clock::now();
  result.metrics = evaluateClassifier(*result.classifier, segments, result.split.test, result.labels);
  result.classify_ms = std::chrono::duration<double, std::milli>(Clock::now() - test_start).count() /
                       static_cast<double>(result.split.test.size());
  // A person's few labels leave few held-out segments, and the thresholds' quantiles of a few
  // dozen are their extremes: then the training part's out-of-fold answers count too.
  result.classifier->setNovelty(
      result.split.test.size() < kCrossValidatedCalibrationBelow
          ? fitNoveltyModelCrossValidated(*result.classifier, segments, result.split.train,
                                          result.split.test, result.labels, params, 5, seed)
          : fitNoveltyModel(*result.classifier, segments, result.split.train, result.split.test));
  result.with_unknown =
      evaluateClassifier(*result.classifier, segments, result.split.test, result.labels);
  return result;
}

ClassifierMetadata metadataOf(const HeldOutTraining& trained, const std::string& sources,
                              std::uint64_t seed) {
  ClassifierMetadata metadata;
  metadata.training_source = sources;
  metadata.training_samples = trained.split.train.size();
  metadata.training_counts = trained.train_counts;
  metadata.split_seed = seed;
  metadata.metrics = trained.with_unknown;
  metadata.novelty = trained.classifier->novelty();
  metadata.created = utcTimestamp();
  metadata.anchorlab_version = versionString();
  return metadata;
}

}  // namespace anchorlab::classification
