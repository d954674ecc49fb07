#include <algorithm>
#include <stdexcept>

#include <anchorlab/classification/feature_classifier.hpp>
#include <anchorlab/classification/segment_features.hpp>

namespace anchorlab::classification {

namespace {

// OpenCV reads a forest without checking that its trees hold together, and walks off its arrays
// on one that does not (found by fuzzing a classifier model). Every root, child and split index
// must point inside its array, children come after their parent (so no walk loops), and splits
// test a feature the forest has. (An ordered split's subset offset is 0 with no subsets.)
void checkForest(const cv::ml::RTrees& forest) {
  const std::vector<cv::ml::DTrees::Node>& nodes = forest.getNodes();
  const std::vector<cv::ml::DTrees::Split>& splits = forest.getSplits();
  const std::vector<int>& subsets = forest.getSubsets();
  const auto node_count = static_cast<int>(nodes.size());
  const auto split_count = static_cast<int>(splits.size());
  const int variables = forest.getVarCount();
  if (forest.getRoots().empty()) {
    throw std::invalid_argument("random forest has no trees");
  }
  for (const int root : forest.getRoots()) {
    if (root < 0 || root >= node_count) {
      throw std::invalid_argument("random forest has a tree root outside its nodes");
    }
  }
  for (int n = 0; n < node_count; ++n) {
    const cv::ml::DTrees::Node& node = nodes[static_cast<std::size_t>(n)];
    for (const int child : {node.left, node.right}) {
      if (child != -1 && (child <= n || child >= node_count)) {
        throw std::invalid_argument("random forest has a node whose child is not after it");
      }
    }
    if ((node.left < 0) != (node.right < 0) || (node.left >= 0 && node.split < 0) ||
        node.split >= split_count || node.split < -1) {
      throw std::invalid_argument("random forest has a node with a broken split");
    }
  }
  for (int s = 0; s < split_count; ++s) {
    const cv::ml::DTrees::Split& split = splits[static_cast<std::size_t>(s)];
    if (split.varIdx < 0 || split.varIdx >= variables ||
        (split.next != -1 && (split.next <= s || split.next >= split_count)) ||
        split.subsetOfs < -1 ||
        (!subsets.empty() && split.subsetOfs >= static_cast<int>(subsets.size()))) {
      throw std::invalid_argument("random forest has a split of a feature it does not have");
    }
  }
}

}  // namespace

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
  checkForest(*forest_);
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
