#include "train_command.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <exception>
#include <filesystem>
#include <optional>
#include <utility>

#include <QCommandLineParser>
#include <nlohmann/json.hpp>

#include <anchorlab/anchoring/matcher_io.hpp>
#include <anchorlab/common/atomic_file.hpp>
#include <anchorlab/common/error.hpp>
#include <anchorlab/common/version.hpp>
#include <anchorlab/config/stage_params.hpp>
#include <anchorlab/learning/label_store.hpp>
#include <anchorlab/learning/matcher_trainer.hpp>

#include "app_options.hpp"

namespace anchorlab::app {
namespace {

using anchoring::FeatureSet;
using anchoring::MatcherKind;

std::vector<MatcherKind> kindsOf(const std::string& name) {
  if (name == "all") {
    return {MatcherKind::kSvm, MatcherKind::kMlp, MatcherKind::kKnn, MatcherKind::kNormalBayes};
  }
  if (name == "bayes") {
    return {MatcherKind::kNormalBayes};
  }
  const MatcherKind kind = anchoring::matcherKindFromName(name);
  if (kind == MatcherKind::kRule) {
    throw InputError("--kind: the rule matcher is not trained");
  }
  return {kind};
}

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return text;
}

}  // namespace

int trainCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Trains matchers on labelled pairs with the paper's 70/30 split and prints accuracy and "
      "F1 of the match class per kind, with time (column A) and without (column B).");
  parser.addHelpOption();
  parser.addPositionalArgument("train", "The train verb.");
  parser.addOption({"labels", "Label store(s) to train on; may be given more than once.", "FILE"});
  parser.addOption({"kind", "svm, mlp, knn, bayes or all (default all).", "KIND", "all"});
  parser.addOption({"without-time", "The saved model takes 4 features (no time similarity)."});
  parser.addOption({"seed", "Seed of the 70/30 split (default 1).", "S", "1"});
  parser.addOption({"out",
                    "Save the model of --kind (one kind) trained on the 70 %, with its "
                    "sidecar.",
                    "MODEL"});
  parser.addOption({"json", "Also write the results as JSON to FILE.", "FILE"});
  parser.addOption({"config", "YAML file laid over the defaults (training.*).", "FILE"});
  if (const std::optional<int> exit = parseVerbArguments(parser, arguments, "train")) {
    return *exit;
  }
  try {
    if (!parser.isSet("labels")) {
      throw InputError("--labels is required (see anchorlab train --help)");
    }
    const std::vector<MatcherKind> kinds = kindsOf(parser.value("kind").toStdString());
    bool ok = false;
    const std::uint64_t seed = parser.value("seed").toULongLong(&ok);
    if (!ok) {
      throw InputError("--seed: expected a whole number ≥ 0");
    }
    const config::StageParams params = config::readStageParams(configFrom(parser));
    std::vector<learning::LabelledPair> pairs;
    std::string sources;
    for (const QString& path : parser.values("labels")) {
      const learning::LabelStore store = learning::LabelStore::open(path.toStdString());
      const std::vector<learning::LabelledPair> more = store.pairs();
      pairs.insert(pairs.end(), more.begin(), more.end());
      sources += (sources.empty() ? "" : ", ") + path.toStdString();
    }
    if (pairs.empty()) {
      throw InputError(sources + ": no labelled pairs");
    }
    const learning::Split split = learning::splitPairs(pairs, 0.7, seed);
    std::size_t positives = 0;
    for (const auto& pair : pairs) {
      positives += static_cast<std::size_t>(pair.label);
    }
    std::printf(
        "%zu pairs (%zu match, %zu no match) from %s; 70/30 split, seed %llu: %zu train, "
        "%zu test\n\n",
        pairs.size(), positives, pairs.size() - positives, sources.c_str(),
        static_cast<unsigned long long>(seed), split.train.size(), split.test.size());
    std::printf("%-13s | %-23s | %-23s\n", "", "A: with time", "B: without time");
    std::printf("%-13s | %10s %12s | %10s %12s\n", "kind", "accuracy", "F1 (match)", "accuracy",
                "F1 (match)");
    nlohmann::json results = nlohmann::json::array();
    const FeatureSet saved_set =
        parser.isSet("without-time") ? FeatureSet::kWithoutTime : FeatureSet::kWithTime;
    // The models trained with the saved feature set, and their held-out metrics, per kind.
    std::vector<std::pair<std::shared_ptr<anchoring::LearnedMatcher>, anchoring::MatchMetrics>>
        to_save;
    for (MatcherKind kind : kinds) {
      nlohmann::json row = {{"kind", anchoring::matcherKindName(kind)}};
      std::printf("%-13s |", anchoring::matcherKindName(kind));
      for (FeatureSet set : {FeatureSet::kWithTime, FeatureSet::kWithoutTime}) {
        const auto start = std::chrono::steady_clock::now();
        const auto matcher = learning::trainMatcher(kind, set, split.train, params.training);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const anchoring::MatchMetrics m = learning::evaluateMatcher(*matcher, split.test);
        std::printf(" %10.4f %12.4f |", m.accuracy, m.f1);
        std::fflush(stdout);
        row[anchoring::featureSetName(set)] = {
            {"accuracy", m.accuracy},    {"precision", m.precision},
            {"recall", m.recall},        {"f1", m.f1},
            {"test_samples", m.samples}, {"training_seconds", seconds}};
        if (set == saved_set) {
          to_save.emplace_back(matcher, m);
        }
      }
      std::printf("\n");
      results.push_back(row);
    }
    if (parser.isSet("json")) {
      const nlohmann::json document = {{"labels", sources},           {"pairs", pairs.size()},
                                       {"positives", positives},      {"split_seed", seed},
                                       {"train", split.train.size()}, {"test", split.test.size()},
                                       {"results", results}};
      writeFileAtomically(parser.value("json").toStdString(), document.dump(2) + "\n");
    }
    if (parser.isSet("out")) {
      const std::filesystem::path out = parser.value("out").toStdString();
      std::printf("\n");
      for (const auto& [matcher, metrics] : to_save) {
        anchoring::MatcherMetadata metadata;
        metadata.training_data_hash = learning::hashLabelledPairs(split.train);
        metadata.training_samples = split.train.size();
        metadata.training_source = sources + " (70 % of " + std::to_string(pairs.size()) +
                                   " pairs, split seed " + std::to_string(seed) + ")";
        metadata.metrics = metrics;
        metadata.created = utcNow();
        metadata.anchorlab_version = versionString();
        // One kind: MODEL itself. Several: MODEL-<kind> with MODEL's extension, side by side.
        std::filesystem::path path = out;
        if (to_save.size() > 1) {
          path = out.parent_path() /
                 (out.stem().string() + "-" + anchoring::matcherKindName(matcher->kind()) +
                  out.extension().string());
        }
        anchoring::saveMatcher(*matcher, metadata, path.string());
        std::printf("saved %s: %s\n", path.c_str(), matcher->description().c_str());
      }
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "anchorlab train: %s\n", e.what());
    return 1;
  }
}

}  // namespace anchorlab::app
