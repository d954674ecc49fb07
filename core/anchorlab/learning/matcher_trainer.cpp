#include <stdexcept>

#include <anchorlab/anchoring/knn_matcher.hpp>
#include <anchorlab/anchoring/mlp_matcher.hpp>
#include <anchorlab/anchoring/normal_bayes_matcher.hpp>
#include <anchorlab/anchoring/svm_matcher.hpp>
#include <anchorlab/learning/matcher_trainer.hpp>

namespace anchorlab::learning {
namespace {

using anchoring::FeatureSet;
using anchoring::MatcherKind;

cv::Mat labelColumn(const std::vector<LabelledPair>& pairs) {
  cv::Mat labels(static_cast<int>(pairs.size()), 1, CV_32S);
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    labels.at<int>(static_cast<int>(i)) = pairs[i].label;
  }
  return labels;
}

std::vector<anchoring::SimilarityVector> vectorsOf(const std::vector<LabelledPair>& pairs) {
  std::vector<anchoring::SimilarityVector> vectors;
  vectors.reserve(pairs.size());
  for (const LabelledPair& pair : pairs) {
    vectors.push_back(pair.similarities);
  }
  return vectors;
}

int svmKernel(const std::string& name) {
  if (name == "inter") {
    return cv::ml::SVM::INTER;
  }
  if (name == "rbf") {
    return cv::ml::SVM::RBF;
  }
  if (name == "linear") {
    return cv::ml::SVM::LINEAR;
  }
  throw std::invalid_argument("unknown SVM kernel '" + name + "' (expected inter, rbf or linear)");
}

std::shared_ptr<anchoring::LearnedMatcher> trainSvm(const cv::Mat& samples, const cv::Mat& labels,
                                                    FeatureSet set, const TrainingParams& params) {
  if (!(params.svm_nu > 0.0 && params.svm_nu <= 1.0)) {
    throw std::invalid_argument("SVM nu must be in (0, 1]");
  }
  cv::Ptr<cv::ml::SVM> svm = cv::ml::SVM::create();
  svm->setType(cv::ml::SVM::NU_SVC);
  svm->setNu(params.svm_nu);
  svm->setKernel(svmKernel(params.svm_kernel));
  svm->setTermCriteria(
      cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 10000, 1e-6));
  svm->train(samples, cv::ml::ROW_SAMPLE, labels);
  return std::make_shared<anchoring::SvmMatcher>(svm, set, "trained in memory");
}

std::shared_ptr<anchoring::LearnedMatcher> trainMlp(const cv::Mat& samples, const cv::Mat& labels,
                                                    FeatureSet set, const TrainingParams& params) {
  std::vector<int> layers{samples.cols};
  for (int hidden : params.mlp_hidden_layers) {
    if (hidden < 1) {
      throw std::invalid_argument("MLP hidden layers need at least one neuron");
    }
    layers.push_back(hidden);
  }
  layers.push_back(2);
  cv::Ptr<cv::ml::ANN_MLP> mlp = cv::ml::ANN_MLP::create();
  mlp->setLayerSizes(layers);
  mlp->setActivationFunction(cv::ml::ANN_MLP::SIGMOID_SYM);
  mlp->setTrainMethod(cv::ml::ANN_MLP::BACKPROP, params.mlp_learning_rate, params.mlp_momentum);
  mlp->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS,
                                        params.mlp_max_iterations, 1e-6));
  // One-hot targets: column 0 no match, column 1 match.
  cv::Mat targets = cv::Mat::zeros(samples.rows, 2, CV_32F);
  for (int r = 0; r < samples.rows; ++r) {
    targets.at<float>(r, labels.at<int>(r) == 1 ? 1 : 0) = 1.0f;
  }
  mlp->train(samples, cv::ml::ROW_SAMPLE, targets);
  return std::make_shared<anchoring::MlpMatcher>(mlp, set, "trained in memory");
}

}  // namespace

std::shared_ptr<anchoring::LearnedMatcher> trainMatcher(MatcherKind kind, FeatureSet set,
                                                        const std::vector<LabelledPair>& pairs,
                                                        const TrainingParams& params) {
  if (pairs.empty()) {
    throw std::invalid_argument("no labelled pairs to train on");
  }
  bool has_match = false;
  bool has_no_match = false;
  for (const LabelledPair& pair : pairs) {
    if (pair.label != 0 && pair.label != 1) {
      throw std::invalid_argument("labels must be 0 or 1");
    }
    (pair.label == 1 ? has_match : has_no_match) = true;
  }
  if (!has_match || !has_no_match) {
    throw std::invalid_argument("training needs both match (1) and no-match (0) labels");
  }
  const cv::Mat samples = anchoring::featureRows(vectorsOf(pairs), set);
  const cv::Mat labels = labelColumn(pairs);
  switch (kind) {
    case MatcherKind::kSvm:
      return trainSvm(samples, labels, set, params);
    case MatcherKind::kMlp:
      return trainMlp(samples, labels, set, params);
    case MatcherKind::kKnn: {
      if (params.knn_k < 1) {
        throw std::invalid_argument("k-NN k must be at least 1");
      }
      cv::Ptr<cv::ml::KNearest> knn = cv::ml::KNearest::create();
      knn->setDefaultK(params.knn_k);
      knn->setIsClassifier(true);
      knn->train(samples, cv::ml::ROW_SAMPLE, labels);
      return std::make_shared<anchoring::KnnMatcher>(knn, set, "trained in memory");
    }
    case MatcherKind::kNormalBayes: {
      cv::Ptr<cv::ml::NormalBayesClassifier> bayes = cv::ml::NormalBayesClassifier::create();
      bayes->train(samples, cv::ml::ROW_SAMPLE, labels);
      return std::make_shared<anchoring::NormalBayesMatcher>(bayes, set, "trained in memory");
    }
    case MatcherKind::kRule:
      break;
  }
  throw std::invalid_argument("the rule matcher is not trained");
}

ConfusionCounts& ConfusionCounts::operator+=(const ConfusionCounts& other) {
  true_positives += other.true_positives;
  false_positives += other.false_positives;
  true_negatives += other.true_negatives;
  false_negatives += other.false_negatives;
  return *this;
}

ConfusionCounts countConfusion(const anchoring::Matcher& matcher,
                               const std::vector<LabelledPair>& pairs) {
  ConfusionCounts counts;
  if (pairs.empty()) {
    return counts;
  }
  std::vector<double> scores;
  matcher.scoreBatch(anchoring::featureRows(vectorsOf(pairs), matcher.featureSet()), scores);
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const bool predicted = scores[i] > 0.0;
    const bool actual = pairs[i].label == 1;
    ++(predicted ? (actual ? counts.true_positives : counts.false_positives)
                 : (actual ? counts.false_negatives : counts.true_negatives));
  }
  return counts;
}

anchoring::MatchMetrics metricsOf(const ConfusionCounts& counts) {
  anchoring::MatchMetrics metrics;
  metrics.samples = counts.total();
  if (metrics.samples == 0) {
    return metrics;
  }
  const auto tp = static_cast<double>(counts.true_positives);
  const auto fp = static_cast<double>(counts.false_positives);
  const auto tn = static_cast<double>(counts.true_negatives);
  const auto fn = static_cast<double>(counts.false_negatives);
  metrics.accuracy = (tp + tn) / static_cast<double>(metrics.samples);
  metrics.precision = tp + fp > 0 ? tp / (tp + fp) : 0.0;
  metrics.recall = tp + fn > 0 ? tp / (tp + fn) : 0.0;
  metrics.f1 = metrics.precision + metrics.recall > 0
                   ? 2 * metrics.precision * metrics.recall / (metrics.precision + metrics.recall)
                   : 0.0;
  return metrics;
}

anchoring::MatchMetrics evaluateMatcher(const anchoring::Matcher& matcher,
                                        const std::vector<LabelledPair>& pairs) {
  return metricsOf(countConfusion(matcher, pairs));
}

}  // namespace anchorlab::learning
