#include <chrono>
#include <numeric>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <anchorlab/classification/classifier_choice.hpp>
#include <anchorlab/classification/classifier_io.hpp>
#include <anchorlab/classification/classifier_trainer.hpp>
#include <anchorlab/classification/segment_features.hpp>
#include <anchorlab/classification/simulated_segments.hpp>
#include <anchorlab/sim/builtin_scenarios.hpp>
#include <anchorlab/sim/scenario_variants.hpp>

#include "classification_test_helpers.hpp"

namespace anchorlab::classification {
namespace {

// Segments of two scenarios (ball, block, cup, apple, hand), every 10th frame: quick to render.
const std::vector<LabelledSegment>& smallSet() {
  static const std::vector<LabelledSegment> segments = [] {
    SimulatedSegmentParams params;
    params.frame_stride = 10;
    std::vector<LabelledSegment> all;
    for (const char* name : {"simple-occlusion", "moving-occluded"}) {
      auto more = simulatedSegments(sim::builtinScenario(name), params);
      all.insert(all.end(), more.begin(), more.end());
    }
    return all;
  }();
  return segments;
}

class FeatureClassifierTest : public test::TempDirTest {
 protected:
  std::shared_ptr<FeatureClassifier> train() const {
    ForestParams forest;
    forest.tree_count = 20;
    return trainFeatureClassifier(smallSet(), {}, {}, forest);
  }
};

TEST(SimulatedSegments, EveryObjectVisibleEnoughWithItsClassAndAttributes) {
  const auto& segments = smallSet();
  ASSERT_GT(segments.size(), 100u);
  EXPECT_EQ(labelsOf(segments),
            (std::vector<std::string>{"apple", "ball", "block", "cup", "hand"}));
  for (const LabelledSegment& segment : segments) {
    ASSERT_EQ(segment.bgr_patch.size(), segment.mask_patch.size());
    EXPECT_GE(cv::countNonZero(segment.mask_patch), 100) << segment.source;
    EXPECT_EQ(segment.attributes.color_histogram.size(), 192u);
    EXPECT_GT(segment.attributes.size_m.maxCoeff(), 0.02) << segment.source;
  }
}

TEST(StratifiedSplit, SeventyThirtyPerLabelDisjointAndDeterministic) {
  const auto& segments = smallSet();
  const StratifiedSplit split = stratifiedSplit(segments, 0.7, 4);
  EXPECT_EQ(split.train.size() + split.test.size(), segments.size());
  std::vector<std::size_t> all = split.train;
  all.insert(all.end(), split.test.begin(), split.test.end());
  std::sort(all.begin(), all.end());
  EXPECT_TRUE(std::adjacent_find(all.begin(), all.end()) == all.end());
  for (const std::string& label : labelsOf(segments)) {
    const auto count = [&](const std::vector<std::size_t>& indices) {
      return std::count_if(indices.begin(), indices.end(),
                           [&](std::size_t i) { return segments[i].label == label; });
    };
    const double total = count(split.train) + count(split.test);
    EXPECT_NEAR(count(split.train) / total, 0.7, 0.5 / total + 1e-9) << label;
  }
  EXPECT_EQ(stratifiedSplit(segments, 0.7, 4).test, split.test);
  EXPECT_NE(stratifiedSplit(segments, 0.7, 5).test, split.test);
}

TEST_F(FeatureClassifierTest, AnswersADistributionOverItsLabels) {
  const auto classifier = train();
  const ClassDistribution answer = classifier->classify(smallSet().front().input());
  EXPECT_EQ(answer.size(), classifier->labels().size());
  const double sum = std::accumulate(answer.begin(), answer.end(), 0.0,
                                     [](double s, const auto& entry) { return s + entry.second; });
  EXPECT_NEAR(sum, 1.0, 1e-9);
  EXPECT_EQ(topLabel(answer), smallSet().front().label);
  EXPECT_NE(classifier->describe().find("20 trees, 5 labels"), std::string::npos);
}

TEST_F(FeatureClassifierTest, SaveLoadRoundTripGivesTheSameAnswers) {
  const auto classifier = train();
  ClassifierMetadata metadata;
  metadata.training_source = "two scenarios";
  metadata.metrics = evaluateClassifier(*classifier, smallSet(), {0, 1, 2}, classifier->labels());
  saveFeatureClassifier(*classifier, metadata, path("model.yml"));
  const LoadedClassifier loaded = loadFeatureClassifier(path("model.yml"));
  EXPECT_EQ(loaded.classifier->labels(), classifier->labels());
  EXPECT_EQ(loaded.metadata.training_source, "two scenarios");
  EXPECT_EQ(loaded.metadata.feature_count, kFeatureCount);
  ASSERT_TRUE(loaded.metadata.metrics);
  EXPECT_EQ(loaded.metadata.metrics->samples, 3u);
  for (std::size_t i = 0; i < smallSet().size(); i += 17) {
    EXPECT_EQ(loaded.classifier->classify(smallSet()[i].input()),
              classifier->classify(smallSet()[i].input()));
  }
  // And through the choice the pipeline uses.
  ClassifierChoice choice;
  choice.model = "feature:" + path("model.yml");
  EXPECT_EQ(loadClassifier(choice)->labels(), classifier->labels());
}

TEST_F(FeatureClassifierTest, HeldOutAccuracyOnSimulatedSegments) {
  const auto& segments = smallSet();
  const StratifiedSplit split = stratifiedSplit(segments, 0.7, 1);
  const std::vector<std::string> labels = labelsOf(segments);
  const auto classifier = trainFeatureClassifier(segments, split.train, labels, ForestParams{});
  const ClassifierMetrics metrics = evaluateClassifier(*classifier, segments, split.test, labels);
  EXPECT_GE(metrics.accuracy, 0.95);
  std::size_t counted = 0;
  for (const auto& row : metrics.confusion) {
    counted += std::accumulate(row.begin(), row.end(), std::size_t{0});
  }
  EXPECT_EQ(counted, split.test.size());
}

TEST_F(FeatureClassifierTest, SaysUnknownForASegmentUnlikeItsTrainingAndKeepsThatThroughSaving) {
  const auto& segments = smallSet();
  const StratifiedSplit split = stratifiedSplit(segments, 0.7, 1);
  const std::vector<std::string> labels = labelsOf(segments);
  const auto classifier = trainFeatureClassifier(segments, split.train, labels, ForestParams{});
  const NoveltyModel novelty = fitNoveltyModel(*classifier, segments, split.train, split.test);
  EXPECT_EQ(novelty.calibration_samples, split.test.size());
  EXPECT_GT(novelty.max_distance, 0.0);
  EXPECT_LE(novelty.min_confidence, 0.5);
  classifier->setNovelty(novelty);
  EXPECT_EQ(classifier->labels().back(), kUnknownLabel);
  EXPECT_EQ(classifier->trainedLabels(), labels);
  // Held-out segments of the classes it knows are still named: unknown answers count wrong.
  const ClassifierMetrics metrics = evaluateClassifier(*classifier, segments, split.test, labels);
  EXPECT_GE(metrics.accuracy, 0.95);
  // A 40 cm magenta slab is nothing it was trained on.
  const LabelledSegment slab =
      test::flatSegment(cv::Scalar(255, 0, 255), 80, 120, {0.4, 0.05, 0.3}, "slab");
  EXPECT_EQ(classifier->classify(slab.input()), (ClassDistribution{{kUnknownLabel, 1.0}}));
  EXPECT_GT(novelty.distance(segmentFeatures(slab.input())), novelty.max_distance);
  // Saved and loaded, it answers the same, unknown included.
  ClassifierMetadata metadata;
  saveFeatureClassifier(*classifier, metadata, path("model.yml"));
  const LoadedClassifier loaded = loadFeatureClassifier(path("model.yml"));
  ASSERT_TRUE(loaded.metadata.novelty);
  EXPECT_EQ(loaded.classifier->labels(), classifier->labels());
  EXPECT_EQ(loaded.classifier->classify(slab.input()), classifier->classify(slab.input()));
  for (std::size_t i = 0; i < segments.size(); i += 23) {
    EXPECT_EQ(loaded.classifier->classify(segments[i].input()),
              classifier->classify(segments[i].input()));
  }
}

TEST(NoveltyModel, FitsCentresCalibratesAndRejectsMalformedSidecars) {
  // Two labels, two features: "a" near (0, 0), "b" near (10, 10).
  std::vector<std::vector<float>> features;
  std::vector<std::string> labels;
  for (int i = 0; i < 50; ++i) {
    const float jitter = static_cast<float>(i % 5) * 0.1f;
    features.push_back({jitter, -jitter});
    labels.push_back("a");
    features.push_back({10.0f + jitter, 10.0f - jitter});
    labels.push_back("b");
  }
  NoveltyModel model = fitNovelty(features, labels);
  ASSERT_EQ(model.centres.size(), 2u);
  EXPECT_NEAR(model.mean[0], 5.2, 1e-5);
  // Spread: the standard deviation (about 5) rather than the floor.
  EXPECT_NEAR(model.scale[0], 5.0, 0.05);
  EXPECT_LT(model.distance({0.2f, -0.2f}), 0.05);
  EXPECT_LT(model.distance({10.1f, 9.9f}), 0.05);
  EXPECT_GT(model.distance({5.0f, 5.0f}), 0.9);  // between the two: like neither
  calibrateNovelty(model, {0.01, 0.02, 0.03, 0.04}, {0.9, 0.95, 1.0, 1.0});
  EXPECT_DOUBLE_EQ(model.max_distance, 1.25 * 0.04);
  EXPECT_DOUBLE_EQ(model.min_confidence, 0.5);
  EXPECT_TRUE(model.isUnknown({5.0f, 5.0f}, 1.0));
  EXPECT_TRUE(model.isUnknown({0.0f, 0.0f}, 0.4));
  EXPECT_FALSE(model.isUnknown({0.0f, 0.0f}, 0.9));
  EXPECT_THROW(calibrateNovelty(model, {}, {}), std::invalid_argument);
  EXPECT_THROW(fitNovelty({}, {}), std::invalid_argument);
  EXPECT_THROW(model.distance({1.0f}), std::invalid_argument);

  const NoveltyModel back = noveltyFromJson(noveltyJson(model), 2);
  EXPECT_EQ(back.mean, model.mean);
  EXPECT_EQ(back.centres, model.centres);
  EXPECT_EQ(back.max_distance, model.max_distance);
  nlohmann::json broken = noveltyJson(model);
  broken["scale"] = {1.0, 0.0};
  EXPECT_THROW(noveltyFromJson(broken, 2), std::invalid_argument);
  broken = noveltyJson(model);
  broken.erase("centres");
  try {
    noveltyFromJson(broken, 2);
    FAIL() << "a novelty model without centres loaded";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "novelty.centres: missing");
  }
  EXPECT_THROW(noveltyFromJson(noveltyJson(model), 1), std::invalid_argument);
}

// The honest figure: the shipped model on variants of every scenario it was not trained on
// (it saw variants 0–2: other colours, poses, light and noise here).
TEST(DefaultClassifier, AccurateOnScenarioVariantsItNeverSaw) {
  ASSERT_TRUE(hasDefaultClassifier());
  const auto classifier = defaultClassifier();
  SimulatedSegmentParams params;
  params.frame_stride = 20;
  std::vector<LabelledSegment> unseen;
  for (const std::string& name : sim::builtinScenarioNames()) {
    auto more = simulatedSegments(sim::scenarioVariant(sim::builtinScenario(name), 5), params);
    unseen.insert(unseen.end(), more.begin(), more.end());
  }
  std::vector<std::size_t> all(unseen.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  const auto start = std::chrono::steady_clock::now();
  const ClassifierMetrics metrics =
      evaluateClassifier(*classifier, unseen, all, classifier->labels());
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() /
      static_cast<double>(unseen.size());
  // The same forest without the unknown class, to show what the unknown class costs here.
  FeatureClassifier forest_only = *classifier;
  forest_only.setNovelty({});
  const ClassifierMetrics named = evaluateClassifier(forest_only, unseen, all, forest_only.labels());
  std::size_t unknown = 0;
  std::size_t unknown_by_distance = 0;
  for (const LabelledSegment& segment : unseen) {
    const std::vector<float> features = segmentFeatures(segment.input());
    if (topLabel(classifier->classifyFeatures(features)) == kUnknownLabel) {
      ++unknown;
      unknown_by_distance +=
          classifier->novelty().distance(features) > classifier->novelty().max_distance ? 1 : 0;
    }
  }
  std::printf("without the unknown class: accuracy %.4f; %zu answered unknown (%zu by distance)\n",
              named.accuracy, unknown, unknown_by_distance);
  // Named right by the forest alone on ≥ 95 %; the unknown class takes the segments the forest
  // is unsure of (most likely label below 0.5) or that are unlike its training, which costs
  // some right answers too: ≥ 93 % are still named right, at most 5 % unknown.
  EXPECT_GE(named.accuracy, 0.95) << unseen.size() << " segments";
  EXPECT_GE(metrics.accuracy, 0.93) << unseen.size() << " segments";
  EXPECT_LE(static_cast<double>(unknown), 0.05 * static_cast<double>(unseen.size()));
  RecordProperty("accuracy_unseen_variant", std::to_string(metrics.accuracy));
  RecordProperty("classify_ms", std::to_string(ms));
  std::printf(
      "default classifier on variant 5 of every scenario: accuracy %.4f over %zu "
      "segments, %.3f ms per classify call\n",
      metrics.accuracy, unseen.size(), ms);
}

TEST_F(FeatureClassifierTest, MissingCorruptAndForeignFilesAreExplained) {
  test::expectInputError([&] { loadFeatureClassifier(path("none.yml")); },
                         {path("none.yml"), "no such classifier model file"});
  const auto classifier = train();
  saveFeatureClassifier(*classifier, {}, path("model.yml"));
  std::ifstream in(path("model.yml"));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::ifstream sidecar_in(path("model.yml.meta.json"));
  const std::string sidecar((std::istreambuf_iterator<char>(sidecar_in)),
                            std::istreambuf_iterator<char>());

  // No sidecar: the labels are missing.
  write("bare.yml", text);
  test::expectInputError([&] { loadFeatureClassifier(path("bare.yml")); },
                         {path("bare.yml.meta.json"), "missing", "labels"});
  // Truncated model.
  write("cut.yml", text.substr(0, text.size() / 3));
  write("cut.yml.meta.json", sidecar);
  test::expectInputError([&] { loadFeatureClassifier(path("cut.yml")); }, {path("cut.yml")});
  // A variable table that disagrees with the others (found by fuzzing: OpenCV then reads past
  // its arrays).
  {
    std::string short_index = text;
    const std::size_t at = short_index.find(" 15, 16,");
    ASSERT_NE(at, std::string::npos);
    short_index.erase(at, 8);
    write("short-index.yml", short_index);
    write("short-index.yml.meta.json", sidecar);
    test::expectInputError([&] { loadFeatureClassifier(path("short-index.yml")); },
                           {path("short-index.yml"), "corrupt random forest", "var_idx"});
  }
  // Not YAML at all.
  write("junk.yml", "\x01\x02 this is no model {{{");
  write("junk.yml.meta.json", sidecar);
  test::expectInputError([&] { loadFeatureClassifier(path("junk.yml")); }, {path("junk.yml")});
  // A foreign OpenCV model (an SVM) where a forest is expected.
  cv::Ptr<cv::ml::SVM> svm = cv::ml::SVM::create();
  cv::Mat samples = (cv::Mat_<float>(4, 1) << 0, 1, 2, 3);
  cv::Mat responses = (cv::Mat_<int>(4, 1) << 0, 0, 1, 1);
  svm->train(samples, cv::ml::ROW_SAMPLE, responses);
  svm->save(path("svm.yml"));
  write("svm.yml.meta.json", sidecar);
  test::expectInputError([&] { loadFeatureClassifier(path("svm.yml")); },
                         {path("svm.yml"), "opencv_ml_svm", "opencv_ml_rtrees"});
  // A sidecar of another feature layout, one that is not JSON, one with too few labels.
  nlohmann::json json = nlohmann::json::parse(sidecar);
  json["feature_layout_version"] = 7;
  write("model.yml.meta.json", json.dump());
  test::expectInputError([&] { loadFeatureClassifier(path("model.yml")); },
                         {path("model.yml.meta.json"), "feature layout 7", "retrain"});
  write("model.yml.meta.json", "{ not json");
  test::expectInputError([&] { loadFeatureClassifier(path("model.yml")); },
                         {path("model.yml.meta.json"), "invalid classifier sidecar"});
  json = nlohmann::json::parse(sidecar);
  json["labels"] = {"cup"};
  write("model.yml.meta.json", json.dump());
  test::expectInputError([&] { loadFeatureClassifier(path("model.yml")); },
                         {path("model.yml"), "labels"});
}

}  // namespace
}  // namespace anchorlab::classification
