#pragma once

#include <string>
#include <vector>

#include <opencv2/ml.hpp>

#include <anchorlab/classification/classifier.hpp>
#include <anchorlab/classification/novelty_model.hpp>

namespace anchorlab::classification {

/// The feature classifier: a random forest (OpenCV `ml::RTrees`) over segmentFeatures().
///
/// Why a random forest: the features mix metres, ratios and histogram bins of very different
/// scales, which trees need no normalisation for (an RBF SVM would); it is multi-class by
/// construction; and its class votes, one per tree, are a real distribution over the labels
/// (vote fractions), where OpenCV's multi-class SVM only answers the winning label.
class FeatureClassifier : public Classifier {
 public:
  /// Takes a trained classification forest over kFeatureCount features whose responses are
  /// indices into `labels`. `source` names the model file in describe(). Throws
  /// std::invalid_argument for an untrained model, another feature count, no labels, or a
  /// response index outside `labels`.
  FeatureClassifier(cv::Ptr<cv::ml::RTrees> forest, std::vector<std::string> labels,
                    std::string source);

  /// Vote fractions of the trees for every label (labels no tree voted for get 0); with a
  /// novelty model, {kUnknownLabel: 1} for a segment it calls unknown.
  ClassDistribution classify(const ClassifierInput& input) const override;
  /// The same for a feature vector already computed (kFeatureCount values).
  ClassDistribution classifyFeatures(const std::vector<float>& features) const;
  /// The index into labels() of the most voted label, for each row of `features`
  /// (CV_32F, kFeatureCount columns).
  std::vector<int> predictIndices(const cv::Mat& features) const;

  /// The trained labels, and kUnknownLabel last with a novelty model.
  const std::vector<std::string>& labels() const override { return answers_; }
  /// The labels the forest was trained on, in response order.
  const std::vector<std::string>& trainedLabels() const { return labels_; }
  /// Lets the classifier answer unknown (NoveltyModel); an empty model switches that off.
  void setNovelty(NoveltyModel novelty);
  const NoveltyModel& novelty() const { return novelty_; }
  /// E.g. "feature random forest (100 trees, 6 labels) models/classifier/default.yml".
  std::string describe() const override;

  const cv::Ptr<cv::ml::RTrees>& model() const { return forest_; }
  int treeCount() const;
  const std::string& source() const { return source_; }

 private:
  cv::Ptr<cv::ml::RTrees> forest_;
  std::vector<std::string> labels_;
  std::vector<std::string> answers_;
  std::string source_;
  NoveltyModel novelty_;
};

}  // namespace anchorlab::classification
