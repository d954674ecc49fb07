#include <stdexcept>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>
#include <opencv2/core/persistence.hpp>

#include <anchorlab/anchoring/knn_matcher.hpp>
#include <anchorlab/anchoring/matcher_io.hpp>
#include <anchorlab/anchoring/mlp_matcher.hpp>
#include <anchorlab/anchoring/normal_bayes_matcher.hpp>
#include <anchorlab/anchoring/svm_matcher.hpp>
#include <anchorlab/common/error.hpp>
#include <anchorlab/common/file_storage_check.hpp>
#include <anchorlab/common/json_text.hpp>
#include <anchorlab/common/model_file.hpp>

namespace anchorlab::anchoring {
namespace {

using nlohmann::json;

struct KindNode {
  const char* node;
  MatcherKind kind;
};
constexpr KindNode kKindNodes[] = {{"opencv_ml_svm", MatcherKind::kSvm},
                                   {"opencv_ml_ann_mlp", MatcherKind::kMlp},
                                   {"opencv_ml_knn", MatcherKind::kKnn},
                                   {"opencv_ml_nbayes", MatcherKind::kNormalBayes}};

// Opens a FileStorage from a file, or from text in memory when `text` is set.
cv::FileStorage openStorage(const std::string& name, const std::string* text) {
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
    // OpenCV's parser asked for an impossible string (found by fuzzing).
    throw InputError(name + ": not an OpenCV FileStorage model (" + e.what() + ")");
  }
  return storage;
}

MatcherKind kindOfModel(const cv::FileNode& top, const std::string& name) {
  for (const KindNode& entry : kKindNodes) {
    if (top.name() == entry.node) {
      return entry.kind;
    }
  }
  throw InputError(name + ": top node '" + top.name() +
                   "' is not an anchorlab matcher (expected opencv_ml_svm, opencv_ml_ann_mlp, "
                   "opencv_ml_knn or opencv_ml_nbayes)");
}

// An empty model of `kind` filled from its node, as the classes' own load() would.
cv::Ptr<cv::ml::StatModel> readModel(MatcherKind kind, const cv::FileNode& node) {
  cv::Ptr<cv::ml::StatModel> model;
  switch (kind) {
    case MatcherKind::kSvm:
      model = cv::ml::SVM::create();
      break;
    case MatcherKind::kMlp:
      model = cv::ml::ANN_MLP::create();
      break;
    case MatcherKind::kKnn:
      model = cv::ml::KNearest::create();
      break;
    case MatcherKind::kNormalBayes:
      model = cv::ml::NormalBayesClassifier::create();
      break;
    case MatcherKind::kRule:
      return model;
  }
  if (kind == MatcherKind::kSvm) {
    // OpenCV divides by the class count when it predicts, and reads a missing one as 0 (found
    // by fuzzing: SIGFPE). A matcher's SVM has the two classes match and no match.
    const cv::FileNode classes = node["class_count"];
    if (!classes.isInt() || static_cast<int>(classes) != 2) {
      throw cv::Exception(cv::Error::StsParseError, "class_count is not 2", "readModel",
                          __FILE__, __LINE__);
    }
  }
  model->read(node);
  return model;
}

std::shared_ptr<LearnedMatcher> wrap(MatcherKind kind, const cv::Ptr<cv::ml::StatModel>& model,
                                     FeatureSet set, const std::string& path) {
  switch (kind) {
    case MatcherKind::kSvm:
      return std::make_shared<SvmMatcher>(model.dynamicCast<cv::ml::SVM>(), set, path);
    case MatcherKind::kMlp:
      return std::make_shared<MlpMatcher>(model.dynamicCast<cv::ml::ANN_MLP>(), set, path);
    case MatcherKind::kKnn:
      return std::make_shared<KnnMatcher>(model.dynamicCast<cv::ml::KNearest>(), set, path);
    case MatcherKind::kNormalBayes:
      return std::make_shared<NormalBayesMatcher>(
          model.dynamicCast<cv::ml::NormalBayesClassifier>(), set, path);
    case MatcherKind::kRule:
      break;
  }
  throw InputError(path + ": the rule matcher has no model file");
}

json metadataToJson(const MatcherMetadata& m) {
  json j = {{"kind", matcherKindName(m.kind)},
            {"feature_set", featureSetName(m.feature_set)},
            {"features", featureCount(m.feature_set)},
            {"training_data_hash", m.training_data_hash},
            {"training_samples", m.training_samples},
            {"training_source", m.training_source},
            {"created", m.created},
            {"anchorlab_version", m.anchorlab_version}};
  if (m.metrics) {
    j["metrics"] = {{"accuracy", m.metrics->accuracy},
                    {"precision", m.metrics->precision},
                    {"recall", m.metrics->recall},
                    {"f1", m.metrics->f1},
                    {"samples", m.metrics->samples}};
  } else {
    j["metrics"] = nullptr;
  }
  return j;
}

MatcherMetadata metadataFromJson(const json& j) {
  MatcherMetadata m;
  requireCounts(j.value("training_samples", json(0)), "training_samples");
  if (j.contains("metrics") && j.at("metrics").is_object()) {
    requireCounts(j.at("metrics").value("samples", json(0)), "metrics.samples");
  }
  m.kind = matcherKindFromName(j.at("kind").get<std::string>());
  m.feature_set = featureSetFromName(j.at("feature_set").get<std::string>());
  m.training_data_hash = j.value("training_data_hash", "");
  m.training_samples = j.value("training_samples", std::size_t{0});
  m.training_source = j.value("training_source", "");
  m.created = j.value("created", "");
  m.anchorlab_version = j.value("anchorlab_version", "");
  if (j.contains("metrics") && !j.at("metrics").is_null()) {
    const json& metrics = j.at("metrics");
    m.metrics =
        MatchMetrics{metrics.at("accuracy").get<double>(), metrics.at("precision").get<double>(),
                     metrics.at("recall").get<double>(), metrics.at("f1").get<double>(),
                     metrics.value("samples", std::size_t{0})};
  }
  return m;
}

std::optional<MatcherMetadata> parseSidecar(const std::string& text, const std::string& name) {
  try {
    return metadataFromJson(json::parse(text));
  } catch (const std::exception& e) {
    throw InputError(name + ": invalid matcher sidecar: " + e.what());
  }
}

std::optional<MatcherMetadata> readSidecar(const std::string& model_path) {
  const std::string path = sidecarPath(model_path);
  settleInterruptedSave(model_path, path);
  std::ifstream in(path);
  if (!in) {
    return std::nullopt;
  }
  std::stringstream text;
  text << in.rdbuf();
  return parseSidecar(text.str(), path);
}

LoadedMatcher loadFromStorageUnguarded(const std::string& name, const std::string* text,
                                       std::optional<MatcherMetadata> metadata,
                                       const std::string& sidecar_name) {
  cv::FileStorage storage = openStorage(name, text);
  const cv::FileNode top = storage.getFirstTopLevelNode();
  if (const std::string problem = fileStorageMatrixProblem(top); !problem.empty()) {
    throw InputError(name + ": corrupt model (" + problem + ")");
  }
  const MatcherKind kind = kindOfModel(top, name);
  cv::Ptr<cv::ml::StatModel> model;
  try {
    model = readModel(kind, top);
  } catch (const cv::Exception& e) {
    throw InputError(name + ": corrupt " + matcherKindName(kind) + " model (" + e.err + ")");
  }
  if (!model || !model->isTrained()) {
    throw InputError(name + ": " + matcherKindName(kind) + " model is empty or untrained");
  }
  LoadedMatcher loaded;
  loaded.metadata = std::move(metadata);
  const int variables = model->getVarCount();
  FeatureSet set = FeatureSet::kWithTime;
  if (loaded.metadata) {
    if (loaded.metadata->kind != kind) {
      throw InputError(sidecar_name + ": says kind " + matcherKindName(loaded.metadata->kind) +
                       " but the model is " + matcherKindName(kind));
    }
    set = loaded.metadata->feature_set;
  } else if (variables == 4) {
    set = FeatureSet::kWithoutTime;
  }
  if (variables != featureCount(set)) {
    throw InputError(name + ": model takes " + std::to_string(variables) +
                     " features; anchorlab matchers take 5 (class, colour, position, size, "
                     "time) or 4 (without time)" +
                     (loaded.metadata ? std::string(" and the sidecar says ") + featureSetName(set)
                                      : std::string()));
  }
  try {
    loaded.matcher = wrap(kind, model, set, name);
  } catch (const std::invalid_argument& e) {
    throw InputError(name + ": " + e.what());
  }
  return loaded;
}

// OpenCV's FileStorage asserts (cv::Exception) on some damage anywhere it is read, its names
// included (found by fuzzing): each becomes the one-line error naming the file.
LoadedMatcher loadFromStorage(const std::string& name, const std::string* text,
                              std::optional<MatcherMetadata> metadata,
                              const std::string& sidecar_name) {
  try {
    return loadFromStorageUnguarded(name, text, std::move(metadata), sidecar_name);
  } catch (const cv::Exception& e) {
    throw InputError(name + ": corrupt model (" + e.err + ")");
  }
}

}  // namespace

std::string sidecarPath(const std::string& model_path) {
  return model_path + ".meta.json";
}

LoadedMatcher loadMatcher(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw InputError(path + ": no such model file");
  }
  return loadFromStorage(path, nullptr, readSidecar(path), sidecarPath(path));
}

LoadedMatcher loadMatcherFromText(const std::string& model_text, const std::string& sidecar_text,
                                  const std::string& name) {
  std::optional<MatcherMetadata> metadata;
  if (!sidecar_text.empty()) {
    metadata = parseSidecar(sidecar_text, name + ".meta.json");
  }
  return loadFromStorage(name, &model_text, std::move(metadata), name + ".meta.json");
}

void saveMatcher(const LearnedMatcher& matcher, const MatcherMetadata& metadata,
                 const std::string& path) {
  MatcherMetadata sidecar = metadata;
  sidecar.kind = matcher.kind();
  sidecar.feature_set = matcher.featureSet();
  saveModelWithSidecar(matcher.model(), path, sidecarPath(path),
                       metadataToJson(sidecar).dump(2) + "\n");
}

}  // namespace anchorlab::anchoring
