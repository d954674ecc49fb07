#include <cmath>
#include <stdexcept>

#include <anchorlab/anchoring/svm_matcher.hpp>

namespace anchorlab::anchoring {
namespace {

const char* kernelName(int kernel) {
  switch (kernel) {
    case cv::ml::SVM::LINEAR:
      return "LINEAR";
    case cv::ml::SVM::POLY:
      return "POLY";
    case cv::ml::SVM::RBF:
      return "RBF";
    case cv::ml::SVM::SIGMOID:
      return "SIGMOID";
    case cv::ml::SVM::CHI2:
      return "CHI2";
    case cv::ml::SVM::INTER:
      return "INTER";
    default:
      return "CUSTOM";
  }
}

// OpenCV's raw value is positive for the first of the two sorted class labels, which is
// "no match" for labels {0, 1}. The model does not expose its labels, so read the sign off the
// support vectors: the first one whose raw value is not ~0 says which side predicts 1.
double matchOrientation(const cv::ml::SVM& svm) {
  const cv::Mat vectors = svm.getSupportVectors();
  for (int r = 0; r < vectors.rows; ++r) {
    const cv::Mat row = vectors.row(r);
    const float raw = svm.predict(row, cv::noArray(), cv::ml::StatModel::RAW_OUTPUT);
    if (std::abs(raw) < 1e-6f) {
      continue;
    }
    const float label = svm.predict(row);
    return (label == 1.0f) == (raw > 0.0f) ? 1.0 : -1.0;
  }
  throw std::invalid_argument("SVM decision values are all 0; cannot tell match from no match");
}

// OpenCV reads a model file without checking that its parts fit together, and predicts out of
// bounds on one that does not (found by fuzzing a matcher model): the decision function's
// coefficients and support-vector indices must agree, the indices point at support vectors,
// and every number is finite.
void checkConsistent(const cv::ml::SVM& svm) {
  const cv::Mat vectors = svm.getSupportVectors();
  if (vectors.empty() || vectors.type() != CV_32F || vectors.cols != svm.getVarCount()) {
    throw std::invalid_argument("SVM's support vectors do not match its feature count");
  }
  cv::Mat alpha;
  cv::Mat indices;
  double rho = 0.0;
  try {
    rho = svm.getDecisionFunction(0, alpha, indices);
  } catch (const cv::Exception& e) {
    throw std::invalid_argument("SVM has no decision function (" + e.err + ")");
  }
  if (alpha.empty() || alpha.total() != indices.total()) {
    throw std::invalid_argument("SVM's decision function has " + std::to_string(alpha.total()) +
                                " coefficients for " + std::to_string(indices.total()) +
                                " support vectors");
  }
  alpha.convertTo(alpha, CV_64F);
  indices.convertTo(indices, CV_32S);
  for (std::size_t k = 0; k < indices.total(); ++k) {
    const int index = indices.at<int>(static_cast<int>(k));
    if (index < 0 || index >= vectors.rows) {
      throw std::invalid_argument("SVM's decision function names support vector " +
                                  std::to_string(index) + " of " + std::to_string(vectors.rows));
    }
    if (!std::isfinite(alpha.at<double>(static_cast<int>(k)))) {
      throw std::invalid_argument("SVM has a coefficient that is not finite");
    }
  }
  if (!std::isfinite(rho) || !cv::checkRange(vectors)) {
    throw std::invalid_argument("SVM has a support vector or offset that is not finite");
  }
}

}  // namespace

SvmMatcher::SvmMatcher(cv::Ptr<cv::ml::SVM> svm, FeatureSet set, std::string source)
    : LearnedMatcher(svm, set, std::move(source)), svm_(std::move(svm)) {
  if (svm_->getType() != cv::ml::SVM::C_SVC && svm_->getType() != cv::ml::SVM::NU_SVC) {
    throw std::invalid_argument("SVM matcher needs a classifier (C_SVC or NU_SVC)");
  }
  checkConsistent(*svm_);
  cv::Mat alpha;
  cv::Mat indices;
  // A two-class SVM has one decision function; a third class would add two more.
  try {
    svm_->getDecisionFunction(1, alpha, indices);
    throw std::invalid_argument("SVM matcher needs a two-class model (match / no match)");
  } catch (const cv::Exception&) {
  }
  orientation_ = matchOrientation(*svm_);
  if (svm_->getKernelType() == cv::ml::SVM::INTER) {
    additive_.emplace(*svm_);
  }
}

void SvmMatcher::scoreBatch(const cv::Mat& features, std::vector<double>& scores) const {
  checkColumns(features);
  scores.resize(static_cast<std::size_t>(features.rows));
  if (additive_) {
    for (int r = 0; r < features.rows; ++r) {
      scores[static_cast<std::size_t>(r)] =
          orientation_ * additive_->decisionValue(features.ptr<float>(r));
    }
    return;
  }
  cv::Mat raw;
  svm_->predict(features, raw, cv::ml::StatModel::RAW_OUTPUT);
  for (int r = 0; r < features.rows; ++r) {
    scores[static_cast<std::size_t>(r)] = orientation_ * raw.at<float>(r);
  }
}

void SvmMatcher::scoreRowByRow(const cv::Mat& features, std::vector<double>& scores) const {
  checkColumns(features);
  scores.resize(static_cast<std::size_t>(features.rows));
  for (int r = 0; r < features.rows; ++r) {
    scores[static_cast<std::size_t>(r)] =
        orientation_ * svm_->predict(features.row(r), cv::noArray(), cv::ml::StatModel::RAW_OUTPUT);
  }
}

int SvmMatcher::supportVectorCount() const {
  return svm_->getSupportVectors().rows;
}

std::string SvmMatcher::modelSummary() const {
  const bool nu = svm_->getType() == cv::ml::SVM::NU_SVC;
  std::string summary = nu ? "nu-SVM (nu " + std::to_string(svm_->getNu()).substr(0, 4) : "C-SVM (";
  summary += std::string(nu ? ", " : "") + kernelName(svm_->getKernelType()) + " kernel, " +
             std::to_string(supportVectorCount()) + " support vectors)";
  return summary;
}

}  // namespace anchorlab::anchoring
