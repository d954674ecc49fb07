#include "train_command.hpp"

#include <cstdio>
#include <exception>
#include <filesystem>
#include <optional>
#include <utility>

#include <QCommandLineParser>
#include <nlohmann/json.hpp>

#include <anchorlab/anchoring/matcher_io.hpp>
#include <anchorlab/common/atomic_file.hpp>
#include <anchorlab/common/error.hpp>
#include <anchorlab/config/stage_params.hpp>
#include <anchorlab/learning/decision_boundary.hpp>
#include <anchorlab/learning/label_store.hpp>
#include <anchorlab/learning/mean_similarity_baseline.hpp>
#include <anchorlab/learning/training_run.hpp>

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

// Every pair of the stores at `paths`; `sources` gets their names, comma-separated.
std::vector<learning::LabelledPair> pairsOf(const QStringList& paths, std::string& sources) {
  std::vector<learning::LabelledPair> pairs;
  for (const QString& path : paths) {
    const learning::LabelStore store = learning::LabelStore::open(path.toStdString());
    const std::vector<learning::LabelledPair> more = store.pairs();
    pairs.insert(pairs.end(), more.begin(), more.end());
    sources += (sources.empty() ? "" : ", ") + path.toStdString();
  }
  if (pairs.empty()) {
    throw InputError(sources + ": no labelled pairs");
  }
  return pairs;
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
  parser.addOption({"seed", "Seed of the 70/30 split or of the folds (default 1).", "S", "1"});
  parser.addOption({"folds",
                    "K-fold cross-validation instead of the 70/30 split; the models saved are "
                    "then trained on all pairs.",
                    "K"});
  parser.addOption({"out",
                    "Save the model of --kind (one kind) trained on the 70 % (on all pairs with "
                    "--folds), with its sidecar.",
                    "MODEL"});
  parser.addOption({"test-labels",
                    "Label store(s) of held-out inputs: train on all of --labels and test on "
                    "these instead of the 70/30 split. Repeatable.",
                    "FILE"});
  parser.addOption({"boundary",
                    "Draw the saved model's decision boundary (see anchorlab boundary) as PNG "
                    "to FILE.",
                    "FILE.png"});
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
    std::string sources;
    const std::vector<learning::LabelledPair> pairs = pairsOf(parser.values("labels"), sources);
    std::string test_sources;
    const std::vector<learning::LabelledPair> held_out =
        parser.isSet("test-labels") ? pairsOf(parser.values("test-labels"), test_sources)
                                    : std::vector<learning::LabelledPair>();
    if (parser.isSet("test-labels") && parser.isSet("folds")) {
      throw InputError("--test-labels and --folds: choose one way of testing");
    }
    if (parser.isSet("boundary") && !parser.isSet("out")) {
      throw InputError("--boundary draws the saved model: give --out too");
    }
    if (parser.isSet("boundary") && kinds.size() != 1) {
      throw InputError("--boundary draws one model: give one --kind");
    }
    learning::TrainingPlan plan;
    plan.evaluation.seed = seed;
    plan.params = params.training;
    if (parser.isSet("folds")) {
      plan.evaluation.method = learning::Evaluation::Method::kKFold;
      plan.evaluation.folds = parser.value("folds").toInt(&ok);
      if (!ok || plan.evaluation.folds < 2) {
        throw InputError("--folds: expected a whole number ≥ 2");
      }
    }
    if (!held_out.empty()) {
      plan.evaluation.method = learning::Evaluation::Method::kHeldOut;
      plan.evaluation.held_out = held_out;
    }
    const bool k_fold = plan.evaluation.method == learning::Evaluation::Method::kKFold;
    std::size_t positives = 0;
    for (const auto& pair : pairs) {
      positives += static_cast<std::size_t>(pair.label);
    }
    nlohmann::json document = {{"labels", sources},
                               {"pairs", pairs.size()},
                               {"positives", positives},
                               {"split_seed", seed}};
    std::printf("%zu pairs (%zu match, %zu no match) from %s; ", pairs.size(), positives,
                pairs.size() - positives, sources.c_str());
    if (!held_out.empty()) {
      std::printf("trained on all of them, tested on %zu held-out pairs from %s\n\n",
                  held_out.size(), test_sources.c_str());
      document["train"] = pairs.size();
      document["test"] = held_out.size();
      document["test_labels"] = test_sources;
    } else if (k_fold) {
      std::printf("%d-fold cross-validation, seed %llu (models kept are trained on all pairs)\n\n",
                  plan.evaluation.folds, static_cast<unsigned long long>(seed));
      document["folds"] = plan.evaluation.folds;
    } else {
      // The header's counts only; runTraining makes the same split.
      const learning::Split split = learning::splitPairs(pairs, 0.7, seed);
      std::printf("70/30 split, seed %llu: %zu train, %zu test\n\n",
                  static_cast<unsigned long long>(seed), split.train.size(), split.test.size());
      document["train"] = split.train.size();
      document["test"] = split.test.size();
    }
    std::printf("%-13s | %-23s | %-23s\n", "", "A: with time", "B: without time");
    std::printf("%-13s | %10s %12s | %10s %12s\n", "kind", "accuracy", "F1 (match)", "accuracy",
                "F1 (match)");
    nlohmann::json results = nlohmann::json::array();
    const FeatureSet saved_set =
        parser.isSet("without-time") ? FeatureSet::kWithoutTime : FeatureSet::kWithTime;
    std::vector<learning::TrainingResult> to_save;
    // One kind at a time, so each row is printed as soon as it is measured.
    for (MatcherKind kind : kinds) {
      plan.kinds = {kind};
      nlohmann::json row = {{"kind", anchoring::matcherKindName(kind)}};
      std::printf("%-13s |", anchoring::matcherKindName(kind));
      for (learning::TrainingResult& result : learning::runTraining(pairs, plan, nullptr)) {
        const anchoring::MatchMetrics& m = result.metrics;
        std::printf(" %10.4f %12.4f |", m.accuracy, m.f1);
        row[anchoring::featureSetName(result.feature_set)] = {
            {"accuracy", m.accuracy},    {"precision", m.precision},
            {"recall", m.recall},        {"f1", m.f1},
            {"test_samples", m.samples}, {"training_seconds", result.training_seconds}};
        if (result.feature_set == saved_set) {
          to_save.push_back(std::move(result));
        }
      }
      std::printf("\n");
      std::fflush(stdout);
      results.push_back(row);
    }
    // The untrained baseline on the same test pairs: if it is near 100 %, the labels are easy.
    const std::vector<learning::LabelledPair> test = learning::testPairsOf(pairs, plan.evaluation);
    nlohmann::json baseline = {{"rule", "mean of the similarities > 0.6"}, {"threshold", 0.6}};
    std::printf("%-13s |", "mean > 0.6");
    for (const FeatureSet set : {FeatureSet::kWithTime, FeatureSet::kWithoutTime}) {
      const learning::MeanSimilarityBaseline rule{0.6, set};
      const anchoring::MatchMetrics m = learning::metricsOf(rule.confusion(test));
      std::printf(" %10.4f %12.4f |", m.accuracy, m.f1);
      baseline[anchoring::featureSetName(set)] = {{"accuracy", m.accuracy},
                                                  {"precision", m.precision},
                                                  {"recall", m.recall},
                                                  {"f1", m.f1},
                                                  {"test_samples", m.samples}};
    }
    std::printf("  (baseline, untrained)\n");
    if (parser.isSet("json")) {
      document["results"] = results;
      document["baseline"] = baseline;
      writeFileAtomically(parser.value("json").toStdString(), document.dump(2) + "\n");
    }
    if (parser.isSet("out")) {
      const std::filesystem::path out = parser.value("out").toStdString();
      std::printf("\n");
      for (const learning::TrainingResult& result : to_save) {
        // One kind: MODEL itself. Several: MODEL-<kind> with MODEL's extension, side by side.
        std::filesystem::path path = out;
        if (to_save.size() > 1) {
          path = out.parent_path() /
                 (out.stem().string() + "-" + anchoring::matcherKindName(result.kind) +
                  out.extension().string());
        }
        anchoring::saveMatcher(*result.matcher, learning::metadataOf(result, sources),
                               path.string());
        std::printf("saved %s: %s\n", path.c_str(), result.matcher->description().c_str());
        if (parser.isSet("boundary") && to_save.size() == 1) {
          const std::string picture = parser.value("boundary").toStdString();
          const std::string description = result.matcher->description();
          const std::size_t cut = description.find("), ");
          const std::string title =
              path.filename().string() + ": " +
              (cut == std::string::npos ? description : description.substr(0, cut + 1));
          learning::DecisionBoundary({}).writePng(*result.matcher, title, picture);
          std::printf("drew its decision boundary to %s\n", picture.c_str());
        }
      }
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "anchorlab train: %s\n", e.what());
    return 1;
  }
}

}  // namespace anchorlab::app
