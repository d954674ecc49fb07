#pragma once

#include <memory>
#include <string>
#include <vector>

#include <anchorlab/classification/dnn_classifier.hpp>
#include <anchorlab/classification/fallback_classifier.hpp>
#include <anchorlab/classification/feature_classifier.hpp>

namespace anchorlab::classification {

/// Name under which the shipped feature classifier appears in descriptions and reports.
inline constexpr const char* kDefaultClassifierName = "builtin:models/classifier/default.yml";

/// Which classifier perception uses (configuration `perception.classifier`, resources/config/
/// anchorlab.yaml).
struct ClassifierChoice {
  /// "default" (the shipped feature classifier), "feature:PATH" (a feature classifier saved by
  /// train-classifier), "dnn:MODEL[,LABELS]" (a network through OpenCV dnn, with its labels
  /// file; without one, the labels file beside the model) or "none" (no classifier).
  std::string model = "default";
  /// Put the shipped feature classifier behind the chosen one: it answers where the chosen
  /// one fails, answers nothing or answers a label outside `known_labels`, and stands in for
  /// a chosen model that does not load.
  bool fallback = true;
  /// Labels the rest of the system knows; empty: the shipped classifier's, plus a chosen
  /// feature classifier's own.
  std::vector<std::string> known_labels;
  /// Input settings of a DNN model (its model and labels paths come from `model`).
  DnnClassifier::Params dnn;
};

/// Throws InputError (prefixed with `where`, e.g. the configuration key) when `model` is not
/// of the forms ClassifierChoice::model lists.
void checkClassifierModel(const std::string& model, const std::string& where);

/// True when this build ships a trained default classifier (models/classifier/default.yml,
/// compiled in when the file exists at build time).
bool hasDefaultClassifier();

/// The shipped feature classifier, parsed once per process. Throws InputError when the build
/// ships none.
std::shared_ptr<const FeatureClassifier> defaultClassifier();

/// The classifier of `choice` alone, with no fallback; null for "none". Throws InputError
/// naming the file for a model that does not load, or for a malformed choice.
std::unique_ptr<Classifier> loadClassifier(const ClassifierChoice& choice);

/// What perception runs: the chosen classifier, behind a FallbackClassifier when
/// `choice.fallback` is set; when the chosen model does not load and fallback is set, the
/// shipped one with a warning saying why. Never throws for a model file; throws InputError
/// for a malformed choice, or for a model that does not load without a fallback.
struct ClassifierSetup {
  /// Null for "none".
  std::shared_ptr<const Classifier> classifier;
  /// One line each, for the log and the status bar (e.g. a model that did not load).
  std::vector<std::string> warnings;
};
ClassifierSetup setupClassifier(const ClassifierChoice& choice,
                                FallbackClassifier::WarningSink sink = {});

}  // namespace anchorlab::classification
