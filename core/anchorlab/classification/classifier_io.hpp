#pragma once

#include <memory>
#include <string>

#include <anchorlab/classification/classifier_metadata.hpp>
#include <anchorlab/classification/feature_classifier.hpp>

namespace anchorlab::classification {

/// A feature classifier loaded from disk with its sidecar.
struct LoadedClassifier {
  std::shared_ptr<FeatureClassifier> classifier;
  ClassifierMetadata metadata;
};

/// Path of the sidecar of a model file: `<model_path>.meta.json`.
std::string classifierSidecarPath(const std::string& model_path);

/// Loads a feature classifier: an OpenCV `FileStorage` file (YAML, XML or JSON) whose top node
/// is `opencv_ml_rtrees`, and its required sidecar. Throws InputError naming the file for a
/// missing or corrupt model or sidecar, another kind of model, a feature layout or count this
/// build does not compute, or labels that do not fit the model.
LoadedClassifier loadFeatureClassifier(const std::string& path);

/// The same from text in memory (the model compiled into the binary); `name` stands for the
/// file in messages and descriptions.
LoadedClassifier loadFeatureClassifierFromText(const std::string& model_text,
                                               const std::string& sidecar_text,
                                               const std::string& name);

/// Writes the model with OpenCV's own `save` and the sidecar beside it, each through a
/// temporary file renamed into place. The sidecar's labels, layout and feature count are the
/// classifier's. Throws InputError naming the path when it cannot be written.
void saveFeatureClassifier(const FeatureClassifier& classifier, const ClassifierMetadata& metadata,
                           const std::string& path);

}  // namespace anchorlab::classification
