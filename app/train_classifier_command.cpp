#include "train_classifier_command.hpp"

#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>
#include <numeric>
#include <optional>

#include <QCommandLineParser>
#include <nlohmann/json.hpp>

#include <anchorlab/classification/classifier_choice.hpp>
#include <anchorlab/classification/classifier_io.hpp>
#include <anchorlab/classification/classifier_trainer.hpp>
#include <anchorlab/classification/segment_directory.hpp>
#include <anchorlab/classification/simulated_segments.hpp>
#include <anchorlab/cloud/organized_segmenter.hpp>
#include <anchorlab/common/atomic_file.hpp>
#include <anchorlab/common/error.hpp>
#include <anchorlab/common/version.hpp>
#include <anchorlab/config/stage_params.hpp>
#include <anchorlab/learning/label_store.hpp>
#include <anchorlab/pipeline/class_labels.hpp>
#include <anchorlab/sim/scenario_variants.hpp>

#include "app_options.hpp"

namespace anchorlab::app {
namespace {

using classification::LabelledSegment;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

int wholeNumber(const QCommandLineParser& parser, const char* option, int minimum) {
  bool ok = false;
  const int value = parser.value(option).toInt(&ok);
  if (!ok || value < minimum) {
    throw InputError(std::string("--") + option + ": expected a whole number ≥ " +
                     std::to_string(minimum));
  }
  return value;
}

void printConfusion(const std::vector<std::string>& labels,
                    const classification::ClassifierMetrics& metrics) {
  std::printf("confusion (rows: true label, columns: answered):\n%-10s", "");
  for (const std::string& label : labels) {
    std::printf(" %7.7s", label.c_str());
  }
  std::printf("\n");
  for (std::size_t t = 0; t < labels.size(); ++t) {
    std::printf("%-10.10s", labels[t].c_str());
    for (std::size_t p = 0; p < labels.size(); ++p) {
      std::printf(" %7zu", metrics.confusion[t][p]);
    }
    std::printf("\n");
  }
}

// --evaluate: a saved model's figures on every segment.
int evaluateCommand(const classification::FeatureClassifier& classifier,
                    const std::vector<LabelledSegment>& segments, const std::string& sources,
                    const std::string& json_path) {
  std::vector<std::size_t> all(segments.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  const auto start = Clock::now();
  const classification::ClassifierMetrics metrics =
      classification::evaluateClassifier(classifier, segments, all, classifier.labels());
  const double classify_ms = secondsSince(start) * 1e3 / static_cast<double>(segments.size());
  std::printf("\n%s\non %zu segments: accuracy %.4f, %.3f ms per classify call\n",
              classifier.describe().c_str(), segments.size(), metrics.accuracy, classify_ms);
  printConfusion(classifier.labels(), metrics);
  if (!json_path.empty()) {
    const nlohmann::json document = {
        {"model", classifier.describe()}, {"sources", sources},
        {"segments", segments.size()},    {"labels", classifier.labels()},
        {"accuracy", metrics.accuracy},   {"confusion", metrics.confusion},
        {"classify_ms", classify_ms}};
    writeFileAtomically(json_path, document.dump(2) + "\n");
  }
  return 0;
}

}  // namespace

int trainClassifierCommand(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Trains the feature classifier (a random forest over colour histogram and shape "
      "features) on labelled segments: simulated ones (every object at least 30 % visible in "
      "every 5th frame of a scenario), a segment directory (models/README.md) and / or the "
      "class labels of a label store. "
      "Evaluates it on a stratified 70/30 split and prints the held-out accuracy and the "
      "confusion matrix; --out saves the model trained on the 70 %.");
  parser.addHelpOption();
  parser.addPositionalArgument("train-classifier", "The train-classifier verb.");
  parser.addOption({"scenario",
                    "Simulated segments from a shipped scenario by name, a scenario file, or "
                    "'all' (every shipped scenario). May be given more than once.",
                    "NAME|FILE|all"});
  parser.addOption({"variants",
                    "Randomised variants of each scenario (colours, poses, light, seeds); "
                    "variant 0 is the scenario itself. Default 1.",
                    "N", "1"});
  parser.addOption({"first-variant",
                    "Index of the first variant (default 0): --first-variant 3 --variants 3 "
                    "takes variants 3, 4, 5, which a model trained with --variants 3 never "
                    "saw.",
                    "K", "0"});
  parser.addOption({"segments",
                    "A directory of labelled segments (segments.csv + RGBA PNGs). May be "
                    "given more than once.",
                    "DIR"});
  parser.addOption({"labels",
                    "A label store whose class labels (segments a person named in the "
                    "window) are training segments. May be given more than once.",
                    "STORE"});
  parser.addOption({"seed", "Seed of the stratified 70/30 split (default 1).", "S", "1"});
  parser.addOption({"trees", "Trees in the random forest (default 60).", "N", "60"});
  parser.addOption({"masks",
                    "Masks of simulated segments: 'pcl' (the default: the segments PCL's "
                    "organized segmentation finds, as at run time) or 'truth' (the objects' true "
                    "visible pixels).",
                    "pcl|truth", "pcl"});
  parser.addOption({"out", "Save the model (OpenCV FileStorage) and its sidecar.", "MODEL.yml"});
  parser.addOption({"evaluate",
                    "Train nothing: the accuracy and confusion of a saved feature classifier "
                    "('default' for the shipped one) on every segment.",
                    "MODEL|default"});
  parser.addOption({"json", "Also write the figures as JSON to FILE.", "FILE"});
  parser.addOption(
      {"export-segments", "Also write every segment used as a segment directory.", "DIR"});
  parser.addOption({"config", "YAML file laid over the defaults (perception.attributes).", "FILE"});
  if (const std::optional<int> exit = parseVerbArguments(parser, arguments, "train-classifier")) {
    return *exit;
  }
  try {
    if (!parser.isSet("scenario") && !parser.isSet("segments") && !parser.isSet("labels")) {
      throw InputError(
          "give --scenario, --segments and / or --labels (see anchorlab train-classifier "
          "--help)");
    }
    // Loaded first, so a bad model is reported before segments are rendered.
    std::shared_ptr<const classification::FeatureClassifier> evaluated;
    if (parser.isSet("evaluate")) {
      const std::string model = parser.value("evaluate").toStdString();
      evaluated = model == "default" ? classification::defaultClassifier()
                                     : classification::loadFeatureClassifier(model).classifier;
    }
    if (parser.isSet("evaluate") && parser.isSet("out")) {
      throw InputError("give --evaluate or --out, not both");
    }
    const int variants = wholeNumber(parser, "variants", 1);
    const int first_variant = wholeNumber(parser, "first-variant", 0);
    classification::ForestParams forest;
    forest.tree_count = wholeNumber(parser, "trees", 1);
    bool ok = false;
    const std::uint64_t seed = parser.value("seed").toULongLong(&ok);
    if (!ok) {
      throw InputError("--seed: expected a whole number ≥ 0");
    }
    const config::StageParams params = config::readStageParams(configFrom(parser));
    classification::SimulatedSegmentParams simulated;
    simulated.attributes = params.oracle.attributes;
    const std::string masks = parser.value("masks").toStdString();
    if (masks != "pcl" && masks != "truth") {
      throw InputError("--masks: expected pcl or truth, got '" + masks + "'");
    }
    const cloud::OrganizedSegmenter segmenter(params.segmentation);
    if (masks == "pcl") {
      simulated.segmenter = &segmenter;
    }

    // Every input is read before anything is trained or written.
    std::vector<sim::Scenario> scenarios = scenariosFrom(parser.values("scenario"));
    std::vector<LabelledSegment> segments;
    std::string sources;
    for (const QString& directory : parser.values("segments")) {
      auto more = classification::readSegmentDirectory(directory.toStdString());
      std::printf("%-32s %6zu segments\n", qPrintable(directory), more.size());
      std::move(more.begin(), more.end(), std::back_inserter(segments));
      sources += (sources.empty() ? "" : ", ") + directory.toStdString();
    }
    for (const QString& store_path : parser.values("labels")) {
      const std::string path = store_path.toStdString();
      if (!std::filesystem::is_regular_file(path)) {
        throw InputError(path + ": no such label store");
      }
      auto more = pipeline::segmentsOfStore(learning::LabelStore::open(path));
      std::printf("%-32s %6zu segments (class labels)\n", path.c_str(), more.size());
      if (more.empty()) {
        throw InputError(path + ": holds no class labels (set a segment's class in the "
                                "window's annotation panel)");
      }
      std::move(more.begin(), more.end(), std::back_inserter(segments));
      sources += (sources.empty() ? "" : ", ") + path + " (class labels)";
    }
    const auto render_start = Clock::now();
    for (const sim::Scenario& scenario : scenarios) {
      for (int v = first_variant; v < first_variant + variants; ++v) {
        const sim::Scenario variant = sim::scenarioVariant(scenario, static_cast<std::uint64_t>(v));
        auto more = classification::simulatedSegments(variant, simulated);
        std::printf("%-32s %6zu segments\n", variant.source.c_str(), more.size());
        std::fflush(stdout);
        std::move(more.begin(), more.end(), std::back_inserter(segments));
      }
      sources += (sources.empty() ? "" : ", ") + scenario.source;
    }
    if (!scenarios.empty()) {
      std::printf("simulated segments rendered in %.1f s\n", secondsSince(render_start));
      sources += " (" + std::to_string(variants) + " variant" + (variants > 1 ? "s" : "") +
                 " each" +
                 (first_variant > 0 ? " from variant " + std::to_string(first_variant) : "") +
                 ", every " + std::to_string(simulated.frame_stride) + "th frame, " +
                 (masks == "pcl" ? "PCL segments" : "true masks") + ")";
    }
    if (evaluated) {
      return evaluateCommand(*evaluated, segments, sources,
                             parser.isSet("json") ? parser.value("json").toStdString() : "");
    }
    if (parser.isSet("export-segments")) {
      classification::writeSegmentDirectory(parser.value("export-segments").toStdString(),
                                            segments);
      std::printf("exported %zu segments to %s\n", segments.size(),
                  qPrintable(parser.value("export-segments")));
    }
    classification::HeldOutTraining trained;
    try {
      trained = classification::trainWithHeldOut(segments, 0.7, seed, forest);
    } catch (const std::invalid_argument& invalid) {
      throw InputError(sources + ": " + invalid.what());
    }
    const std::vector<std::string>& labels = trained.labels;
    const classification::StratifiedSplit& split = trained.split;
    std::map<std::string, std::size_t>& counts = trained.counts;
    std::printf("\n%zu segments, %zu labels (", segments.size(), labels.size());
    for (std::size_t i = 0; i < labels.size(); ++i) {
      std::printf("%s%s %zu", i ? ", " : "", labels[i].c_str(), counts[labels[i]]);
    }
    std::printf("); stratified 70/30 split, seed %llu: %zu train, %zu test\n",
                static_cast<unsigned long long>(seed), split.train.size(), split.test.size());
    const auto& classifier = trained.classifier;
    const double training_seconds = trained.training_seconds;
    const double classify_ms = trained.classify_ms;
    const classification::ClassifierMetrics& metrics = trained.metrics;
    std::printf("random forest of %d trees trained in %.1f s\n", classifier->treeCount(),
                training_seconds);
    std::printf("held-out accuracy %.4f (%zu test segments), %.3f ms per classify call\n",
                metrics.accuracy, metrics.samples, classify_ms);
    printConfusion(labels, metrics);
    // The unknown class, calibrated on the same held-out segments.
    const classification::NoveltyModel& novelty = classifier->novelty();
    const classification::ClassifierMetrics& with_unknown = trained.with_unknown;
    std::printf("unknown (%s) when the distance to every label's segments exceeds %.3f or the "
                "most likely label has less than %.3f, calibrated on %zu held-out segments: "
                "held-out accuracy %.4f with it\n",
                classification::kUnknownLabel, novelty.max_distance, novelty.min_confidence,
                novelty.calibration_samples, with_unknown.accuracy);

    if (parser.isSet("json")) {
      nlohmann::json document = {{"sources", sources},
                                 {"segments", segments.size()},
                                 {"labels", labels},
                                 {"counts", counts},
                                 {"split_seed", seed},
                                 {"train", split.train.size()},
                                 {"test", split.test.size()},
                                 {"trees", classifier->treeCount()},
                                 {"accuracy", metrics.accuracy},
                                 {"accuracy_with_unknown", with_unknown.accuracy},
                                 {"unknown_max_distance", novelty.max_distance},
                                 {"unknown_min_confidence", novelty.min_confidence},
                                 {"confusion", metrics.confusion},
                                 {"training_seconds", training_seconds},
                                 {"classify_ms", classify_ms}};
      writeFileAtomically(parser.value("json").toStdString(), document.dump(2) + "\n");
    }
    if (parser.isSet("out")) {
      const classification::ClassifierMetadata metadata =
          classification::metadataOf(trained, sources, seed);
      const std::string out = parser.value("out").toStdString();
      classification::saveFeatureClassifier(*classifier, metadata, out);
      std::printf("saved %s\n", out.c_str());
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "anchorlab train-classifier: %s\n", e.what());
    return 1;
  }
}

}  // namespace anchorlab::app
