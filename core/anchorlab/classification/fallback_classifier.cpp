#include <stdexcept>

#include <anchorlab/classification/classifier_trainer.hpp>
#include <anchorlab/classification/fallback_classifier.hpp>

namespace anchorlab::classification {

FallbackClassifier::FallbackClassifier(std::shared_ptr<const Classifier> primary,
                                       std::shared_ptr<const Classifier> secondary,
                                       std::vector<std::string> known_labels, WarningSink sink)
    : primary_(std::move(primary)), secondary_(std::move(secondary)), sink_(std::move(sink)) {
  if (!primary_ || !secondary_) {
    throw std::invalid_argument("fallback classifier needs a primary and a secondary classifier");
  }
  if (known_labels.empty()) {
    known_labels = secondary_->labels();
  }
  known_.insert(known_labels.begin(), known_labels.end());
  std::set<std::string> listed;
  for (const auto* list : {&primary_->labels(), &secondary_->labels()}) {
    for (const std::string& label : *list) {
      if (known_.count(label) && listed.insert(label).second) {
        labels_.push_back(label);
      }
    }
  }
}

ClassDistribution FallbackClassifier::fallBack(const ClassifierInput& input,
                                               const std::string& kind,
                                               const std::string& warning) const {
  bool first = false;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    ++fallbacks_;
    if (warned_kinds_.insert(kind).second) {
      warnings_.push_back(warning);
      first = true;
    }
  }
  if (first && sink_) {
    sink_(warning);
  }
  return secondary_->classify(input);
}

ClassDistribution FallbackClassifier::classify(const ClassifierInput& input) const {
  const std::string using_secondary = "; using " + secondary_->describe() + " instead";
  ClassDistribution answer;
  try {
    answer = primary_->classify(input);
  } catch (const std::exception& e) {
    return fallBack(input, "error",
                    "classifier failed: " + std::string(e.what()) + using_secondary);
  }
  if (answer.empty()) {
    return fallBack(input, "empty", primary_->describe() + " gave no answer" + using_secondary);
  }
  const std::string top = topLabel(answer);
  if (!known_.count(top)) {
    // One warning per unknown label: each is a different gap between the model and the system.
    return fallBack(input, "label:" + top,
                    primary_->describe() + " answered '" + top +
                        "', a label anchorlab does not know" + using_secondary);
  }
  // The rest of the system sees only known labels: drop the others and renormalise.
  double known_mass = 0.0;
  for (auto it = answer.begin(); it != answer.end();) {
    if (known_.count(it->first)) {
      known_mass += it->second;
      ++it;
    } else {
      it = answer.erase(it);
    }
  }
  if (known_mass > 0.0) {
    for (auto& [label, p] : answer) {
      p /= known_mass;
    }
  }
  return answer;
}

std::string FallbackClassifier::describe() const {
  return primary_->describe() + ", falling back to " + secondary_->describe();
}

std::vector<std::string> FallbackClassifier::warnings() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return warnings_;
}

std::size_t FallbackClassifier::fallbackCount() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return fallbacks_;
}

}  // namespace anchorlab::classification
