#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include <anchorlab/classification/classifier.hpp>

namespace anchorlab::classification {

/// Runs a primary classifier and, where it cannot answer usefully, a secondary one (the
/// feature classifier): when the primary throws, answers an empty distribution, or answers as
/// most likely a label outside `known_labels` (a label the rest of the system does not know,
/// such as an ImageNet class). Labels outside `known_labels` are dropped from the primary's
/// answers and the rest renormalised. Each kind of trouble is reported once, as one warning line,
/// not once per segment.
class FallbackClassifier : public Classifier {
 public:
  /// Receives each warning line (once per kind of trouble).
  using WarningSink = std::function<void(const std::string&)>;

  /// `known_labels` empty: the secondary's labels. Throws std::invalid_argument for a null
  /// classifier.
  FallbackClassifier(std::shared_ptr<const Classifier> primary,
                     std::shared_ptr<const Classifier> secondary,
                     std::vector<std::string> known_labels = {}, WarningSink sink = {});

  ClassDistribution classify(const ClassifierInput& input) const override;
  /// The primary's labels that are known, then the secondary's.
  const std::vector<std::string>& labels() const override { return labels_; }
  /// E.g. "DNN net.onnx (…), falling back to feature random forest (…)".
  std::string describe() const override;

  /// The warnings so far, oldest first.
  std::vector<std::string> warnings() const;
  /// Segments the secondary answered.
  std::size_t fallbackCount() const;

 private:
  ClassDistribution fallBack(const ClassifierInput& input, const std::string& kind,
                             const std::string& warning) const;

  std::shared_ptr<const Classifier> primary_;
  std::shared_ptr<const Classifier> secondary_;
  std::set<std::string> known_;
  std::vector<std::string> labels_;
  WarningSink sink_;
  mutable std::mutex mutex_;
  mutable std::set<std::string> warned_kinds_;
  mutable std::vector<std::string> warnings_;
  mutable std::size_t fallbacks_ = 0;
};

}  // namespace anchorlab::classification
