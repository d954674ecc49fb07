#include <stdexcept>
#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>
#include <opencv2/core/persistence.hpp>

#include <anchorlab/classification/classifier_io.hpp>
#include <anchorlab/classification/segment_features.hpp>
#include <anchorlab/common/error.hpp>
#include <anchorlab/common/file_storage_check.hpp>
#include <anchorlab/common/json_text.hpp>
#include <anchorlab/common/model_file.hpp>

namespace anchorlab::classification {
namespace {

using nlohmann::json;

constexpr const char* kForestNode = "opencv_ml_rtrees";

json metadataToJson(const ClassifierMetadata& m) {
  json j = {{"kind", m.kind},
            {"labels", m.labels},
            {"feature_layout_version", m.feature_layout_version},
            {"feature_count", m.feature_count},
            {"training_source", m.training_source},
            {"training_samples", m.training_samples},
            {"training_counts", m.training_counts},
            {"split_seed", m.split_seed},
            {"created", m.created},
            {"anchorlab_version", m.anchorlab_version}};
  if (m.metrics) {
    j["metrics"] = {{"accuracy", m.metrics->accuracy},
                    {"samples", m.metrics->samples},
                    {"confusion", m.metrics->confusion}};
  } else {
    j["metrics"] = nullptr;
  }
  j["novelty"] = m.novelty ? noveltyJson(*m.novelty) : json(nullptr);
  return j;
}

ClassifierMetadata metadataFromJson(const json& j) {
  ClassifierMetadata m;
  for (const char* key : {"feature_layout_version", "feature_count", "training_samples",
                          "training_counts", "split_seed"}) {
    requireCounts(j.value(key, json(0)), key);
  }
  if (j.contains("metrics") && j.at("metrics").is_object()) {
    for (const char* key : {"samples", "confusion"}) {
      requireCounts(j.at("metrics").value(key, json(0)), std::string("metrics.") + key);
    }
  }
  m.kind = j.at("kind").get<std::string>();
  m.labels = j.at("labels").get<std::vector<std::string>>();
  m.feature_layout_version = j.at("feature_layout_version").get<int>();
  m.feature_count = j.at("feature_count").get<int>();
  m.training_source = j.value("training_source", "");
  m.training_samples = j.value("training_samples", std::size_t{0});
  m.training_counts = j.value("training_counts", std::map<std::string, std::size_t>{});
  m.split_seed = j.value("split_seed", std::uint64_t{0});
  m.created = j.value("created", "");
  m.anchorlab_version = j.value("anchorlab_version", "");
  if (j.contains("metrics") && !j.at("metrics").is_null()) {
    const json& metrics = j.at("metrics");
    m.metrics = ClassifierMetrics{
        metrics.at("accuracy").get<double>(), metrics.value("samples", std::size_t{0}),
        metrics.value("confusion", std::vector<std::vector<std::size_t>>{})};
  }
  if (j.contains("novelty") && !j.at("novelty").is_null()) {
    m.novelty = noveltyFromJson(j.at("novelty"), m.feature_count);
  }
  return m;
}

ClassifierMetadata parseSidecar(const std::string& text, const std::string& name) {
  ClassifierMetadata metadata;
  try {
    metadata = metadataFromJson(json::parse(text));
  } catch (const std::exception& e) {
    throw InputError(name + ": invalid classifier sidecar: " + e.what());
  }
  if (metadata.kind != "random_forest") {
    throw InputError(name + ": kind '" + metadata.kind +
                     "' is not a feature classifier (expected random_forest)");
  }
  if (metadata.feature_layout_version != kFeatureLayoutVersion ||
      metadata.feature_count != kFeatureCount) {
    throw InputError(name + ": feature layout " + std::to_string(metadata.feature_layout_version) +
                     " with " + std::to_string(metadata.feature_count) +
                     " features; this anchorlab computes layout " +
                     std::to_string(kFeatureLayoutVersion) + " with " +
                     std::to_string(kFeatureCount) + " (retrain with anchorlab train-classifier)");
  }
  if (metadata.labels.empty()) {
    throw InputError(name + ": no labels");
  }
  return metadata;
}

// OpenCV reads a forest's variable tables without checking them against each other, and
// indexes past them when they disagree (found by fuzzing a classifier model). Checked before
// reading: the layout train-classifier writes, every feature an ordered variable in use and the
// class the one categorical one. Returns the problem, or empty.
std::string variableLayoutProblem(const cv::FileNode& top) {
  const auto integer = [&top](const char* key) {
    const cv::FileNode node = top[key];
    return node.isInt() ? static_cast<int>(node) : -1;
  };
  const auto ints = [&top](const char* key, std::vector<int>& values) {
    const cv::FileNode node = top[key];
    values.clear();
    if (!node.isSeq()) {
      return false;
    }
    for (const cv::FileNode& item : node) {
      if (!item.isInt()) {
        return false;
      }
      values.push_back(static_cast<int>(item));
    }
    return true;
  };
  if (integer("format") != 3 || integer("is_classifier") != 1) {
    // Older formats rebuild the category tables from a cat_count OpenCV does not check
    // (found by fuzzing: a SEGV inside RTrees::read).
    return "a format other than OpenCV's 3 for a classifier";
  }
  for (const cv::FileNode& child : top) {
    static const std::set<std::string> kKnown = {
        "format",   "is_classifier", "var_all",   "var_count",     "ord_var_count",
        "cat_var_count", "training_params", "global_var_idx", "var_idx", "var_type",
        "cat_ofs",  "class_labels",  "missing_subst", "oob_error", "var_importance",
        "ntrees",   "trees"};
    if (kKnown.count(child.name()) == 0) {
      return "an entry '" + child.name() + "' a random forest does not have";
    }
  }
  if (integer("var_all") != kFeatureCount + 1 || integer("var_count") != kFeatureCount ||
      integer("ord_var_count") != kFeatureCount || integer("cat_var_count") != 1) {
    return "variable counts other than " + std::to_string(kFeatureCount) +
           " ordered features and one class";
  }
  std::vector<int> values;
  if (!top["var_idx"].empty()) {
    if (!ints("var_idx", values) || static_cast<int>(values.size()) != kFeatureCount) {
      return "a var_idx that does not list every feature";
    }
    for (int i = 0; i < kFeatureCount; ++i) {
      if (values[static_cast<std::size_t>(i)] != i) {
        return "a var_idx that does not list every feature";
      }
    }
  }
  if (!ints("var_type", values) || static_cast<int>(values.size()) != kFeatureCount + 1 ||
      std::count(values.begin(), values.end() - 1, 0) != kFeatureCount || values.back() != 1) {
    return "a var_type other than ordered features and a categorical class";
  }
  if (!ints("class_labels", values) || values.empty()) {
    return "no class_labels";
  }
  if (!top["cat_ofs"].empty() &&
      (!ints("cat_ofs", values) || static_cast<int>(values.size()) != 2 * kFeatureCount)) {
    return "a cat_ofs of the wrong length";  // a pair per feature
  }
  const cv::FileNode missing = top["missing_subst"];
  if (!missing.empty() && (!missing.isSeq() || static_cast<int>(missing.size()) != kFeatureCount + 1)) {
    return "a missing_subst of the wrong length";
  }
  return {};
}

LoadedClassifier loadFromStorageUnguarded(const std::string& name, const std::string* text,
                                          ClassifierMetadata metadata) {
  cv::FileStorage storage;
  try {
    const bool opened = text ? storage.open(*text, cv::FileStorage::READ | cv::FileStorage::MEMORY)
                             : storage.open(name, cv::FileStorage::READ);
    if (!opened) {
      throw InputError(name + ": cannot open as an OpenCV FileStorage model");
    }
  } catch (const cv::Exception& e) {
    throw InputError(name + ": not an OpenCV FileStorage model (" + e.err + ")");
  } catch (const std::length_error& e) {
    // OpenCV's parser asked for an impossible string (found by fuzzing a matcher model).
    throw InputError(name + ": not an OpenCV FileStorage model (" + e.what() + ")");
  }
  const cv::FileNode top = storage.getFirstTopLevelNode();
  if (top.name() != kForestNode) {
    throw InputError(name + ": top node '" + top.name() +
                     "' is not a feature classifier (expected " + kForestNode + ")");
  }
  if (const std::string problem = fileStorageMatrixProblem(top); !problem.empty()) {
    throw InputError(name + ": corrupt random forest (" + problem + ")");
  }
  if (const std::string problem = variableLayoutProblem(top); !problem.empty()) {
    throw InputError(name + ": corrupt random forest (" + problem + ")");
  }
  cv::Ptr<cv::ml::RTrees> forest = cv::ml::RTrees::create();
  try {
    forest->read(top);
  } catch (const cv::Exception& e) {
    throw InputError(name + ": corrupt random forest (" + e.err + ")");
  }
  if (!forest->isTrained()) {
    throw InputError(name + ": random forest is empty or untrained");
  }
  LoadedClassifier loaded;
  try {
    loaded.classifier = std::make_shared<FeatureClassifier>(forest, metadata.labels, name);
    if (metadata.novelty) {
      loaded.classifier->setNovelty(*metadata.novelty);
    }
  } catch (const std::exception& e) {
    throw InputError(name + ": " + e.what());
  }
  loaded.metadata = std::move(metadata);
  return loaded;
}

// OpenCV's FileStorage asserts (cv::Exception) on some damage anywhere it is read (found by
// fuzzing): each becomes the one-line error naming the file.
LoadedClassifier loadFromStorage(const std::string& name, const std::string* text,
                                 ClassifierMetadata metadata) {
  try {
    return loadFromStorageUnguarded(name, text, std::move(metadata));
  } catch (const cv::Exception& e) {
    throw InputError(name + ": corrupt random forest (" + e.err + ")");
  }
}

}  // namespace

std::string classifierSidecarPath(const std::string& model_path) {
  return model_path + ".meta.json";
}

LoadedClassifier loadFeatureClassifier(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError(path + ": no such classifier model file");
  }
  const std::string sidecar = classifierSidecarPath(path);
  settleInterruptedSave(path, sidecar);
  std::ifstream in(sidecar);
  if (!in) {
    throw InputError(sidecar + ": missing; a feature classifier needs its sidecar (the labels)");
  }
  std::stringstream text;
  text << in.rdbuf();
  return loadFromStorage(path, nullptr, parseSidecar(text.str(), sidecar));
}

LoadedClassifier loadFeatureClassifierFromText(const std::string& model_text,
                                               const std::string& sidecar_text,
                                               const std::string& name) {
  return loadFromStorage(name, &model_text, parseSidecar(sidecar_text, name + ".meta.json"));
}

void saveFeatureClassifier(const FeatureClassifier& classifier, const ClassifierMetadata& metadata,
                           const std::string& path) {
  ClassifierMetadata sidecar = metadata;
  sidecar.labels = classifier.trainedLabels();
  if (!classifier.novelty().empty()) {
    sidecar.novelty = classifier.novelty();
  }
  sidecar.feature_layout_version = kFeatureLayoutVersion;
  sidecar.feature_count = kFeatureCount;
  saveModelWithSidecar(classifier.model(), path, classifierSidecarPath(path),
                       metadataToJson(sidecar).dump(2) + "\n");
}

}  // namespace anchorlab::classification
