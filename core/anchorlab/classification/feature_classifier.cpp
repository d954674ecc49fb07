#include <algorithm>
#include <stdexcept>

#include <anchorlab/classification/feature_classifier.hpp>
#include <anchorlab/classification/segment_features.hpp>

namespace anchorlab::classification {

FeatureClassifier::FeatureClassifier(cv::Ptr<cv::ml::RTrees> forest,
                                     std::vector<std::string> labels, std::string source)
    : forest_(std::move(forest)),
      labels_(std::move(labels)),
      answers_(labels_),
      source_(std::move(source)) {
  if (!forest_ || !forest_->isTrained() || !forest_->isClassifier()) {
    throw std::invalid_argument("feature classifier needs a trained classification forest");
  }
  if (forest_->getVarCount() != kFeatureCount) {
    throw std::invalid_argument("model takes " + std::to_string(forest_->getVarCount()) +
                                " features; the feature classifier (layout " +
                                std::to_string(kFeatureLayoutVersion) + ") takes " +
                                std::to_string(kFeatureCount));
  }
  if (labels_.empty()) {
    throw std::invalid_argument("feature classifier needs at least one label");
  }
  // The vote table's first row holds the class responses the forest knows.
  cv::Mat votes;
  forest_->getVotes(cv::Mat::zeros(1, kFeatureCount, CV_32F), votes, 0);
  for (int c = 0; c < votes.cols; ++c) {
    const int index = votes.at<int>(0, c);
    if (index < 0 || index >= static_cast<int>(labels_.size())) {
      throw std::invalid_argument("model answers class " + std::to_string(index) + " but has " +
                                  std::to_string(labels_.size()) + " labels");
    }
  }
}

ClassDistribution FeatureClassifier::classify(const ClassifierInput& input) const {
  return classifyFeatures(segmentFeatures(input));
}

ClassDistribution FeatureClassifier::classifyFeatures(const std::vector<float>& features) const {
  if (features.size() != static_cast<std::size_t>(kFeatureCount)) {
    throw std::runtime_error("feature classifier takes " + std::to_string(kFeatureCount) +
                             " features, got " + std::to_string(features.size()));
  }
  cv::Mat votes;
  forest_->getVotes(cv::Mat(1, kFeatureCount, CV_32F, const_cast<float*>(features.data())), votes,
                    0);
  ClassDistribution distribution;
  for (const std::string& label : labels_) {
    distribution[label] = 0.0;
  }
  double total = 0.0;
  for (int c = 0; c < votes.cols; ++c) {
    total += votes.at<int>(1, c);
  }
  if (total <= 0.0) {
    return {};
  }
  double top = 0.0;
  for (int c = 0; c < votes.cols; ++c) {
    double& p = distribution[labels_[static_cast<std::size_t>(votes.at<int>(0, c))]];
    p += votes.at<int>(1, c) / total;
    top = std::max(top, p);
  }
  if (!novelty_.empty() && novelty_.isUnknown(features, top)) {
    return {{kUnknownLabel, 1.0}};
  }
  return distribution;
}

void FeatureClassifier::setNovelty(NoveltyModel novelty) {
  if (!novelty.empty() && novelty.mean.size() > static_cast<std::size_t>(kFeatureCount)) {
    throw std::invalid_argument("novelty model of " + std::to_string(novelty.mean.size()) +
                                " features for a classifier of " + std::to_string(kFeatureCount));
  }
  novelty_ = std::move(novelty);
  answers_ = labels_;
  if (!novelty_.empty()) {
    answers_.push_back(kUnknownLabel);
  }
}

std::vector<int> FeatureClassifier::predictIndices(const cv::Mat& features) const {
  cv::Mat predicted;
  forest_->predict(features, predicted);
  std::vector<int> indices(static_cast<std::size_t>(features.rows));
  for (int r = 0; r < features.rows; ++r) {
    indices[static_cast<std::size_t>(r)] = cvRound(predicted.at<float>(r));
  }
  return indices;
}

int FeatureClassifier::treeCount() const {
  return static_cast<int>(forest_->getRoots().size());
}

std::string FeatureClassifier::describe() const {
  return "feature random forest (" + std::to_string(treeCount()) + " trees, " +
         std::to_string(labels_.size()) + " labels" + (novelty_.empty() ? "" : ", or unknown") +
         ") " + source_;
}

}  // namespace anchorlab::classification
