#include <filesystem>
#include <fstream>
#include <functional>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <anchorlab/anchoring/matcher_io.hpp>
#include <anchorlab/anchoring/svm_matcher.hpp>
#include <anchorlab/common/error.hpp>
#include <anchorlab/learning/matcher_trainer.hpp>

#include "support/synthetic_pairs.hpp"

namespace anchorlab::anchoring {
namespace {

namespace fs = std::filesystem;

class MatcherIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("anchorlab_matcher_io_" +
            std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  static cv::Mat rows(FeatureSet set) {
    return featureRows(test::similaritiesOf(test::syntheticPairs(200, 21)), set);
  }

  fs::path dir_;
};

void expectThrowsMentioning(const std::function<void()>& action, const std::string& text) {
  try {
    action();
    ADD_FAILURE() << "no InputError; expected one mentioning: " << text;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line: " << e.what();
  }
}

TEST_F(MatcherIo, EveryKindRoundTripsWithItsSidecar) {
  const auto pairs = test::syntheticPairs(400, 3);
  for (MatcherKind kind :
       {MatcherKind::kSvm, MatcherKind::kMlp, MatcherKind::kKnn, MatcherKind::kNormalBayes}) {
    for (FeatureSet set : {FeatureSet::kWithTime, FeatureSet::kWithoutTime}) {
      const auto trained = learning::trainMatcher(kind, set, pairs, learning::TrainingParams{});
      MatcherMetadata metadata;
      metadata.training_data_hash = learning::hashLabelledPairs(pairs);
      metadata.training_samples = pairs.size();
      metadata.metrics = learning::evaluateMatcher(*trained, pairs);
      const std::string file =
          path(std::string(matcherKindName(kind)) + "_" + featureSetName(set) + ".yml");
      saveMatcher(*trained, metadata, file);
      const LoadedMatcher loaded = loadMatcher(file);
      ASSERT_TRUE(loaded.metadata.has_value());
      EXPECT_EQ(loaded.metadata->kind, kind);
      EXPECT_EQ(loaded.metadata->feature_set, set);
      EXPECT_EQ(loaded.metadata->training_data_hash, metadata.training_data_hash);
      ASSERT_TRUE(loaded.metadata->metrics.has_value());
      EXPECT_DOUBLE_EQ(loaded.metadata->metrics->accuracy, metadata.metrics->accuracy);
      EXPECT_EQ(loaded.matcher->kind(), kind);
      EXPECT_EQ(loaded.matcher->featureSet(), set);
      std::vector<double> before;
      std::vector<double> after;
      trained->scoreBatch(rows(set), before);
      loaded.matcher->scoreBatch(rows(set), after);
      for (std::size_t i = 0; i < before.size(); ++i) {
        ASSERT_NEAR(before[i], after[i], 1e-5) << matcherKindName(kind) << " row " << i;
      }
    }
  }
}

TEST_F(MatcherIo, PlainOpenCvSvmLoadsAndScoresIdentically) {
  // A model made with nothing but OpenCV, as a user might bring one.
  const cv::Mat samples = rows(FeatureSet::kWithTime);
  const cv::Ptr<cv::ml::SVM> svm = test::plainOpenCvSvm(test::syntheticPairs(200, 21));
  const std::string file = path("plain_svm.xml");
  svm->save(file);

  const LoadedMatcher loaded = loadMatcher(file);
  EXPECT_FALSE(loaded.metadata.has_value());
  EXPECT_EQ(loaded.matcher->kind(), MatcherKind::kSvm);
  EXPECT_EQ(loaded.matcher->featureSet(), FeatureSet::kWithTime);
  std::vector<double> scores;
  loaded.matcher->scoreBatch(samples, scores);
  cv::Mat raw;
  cv::Mat predicted;
  svm->predict(samples, raw, cv::ml::StatModel::RAW_OUTPUT);
  svm->predict(samples, predicted);
  for (int r = 0; r < samples.rows; ++r) {
    // OpenCV's decision value with the sign turned so that > 0 is label 1 (match); equal up to
    // OpenCV's float rounding of kernel values (see learned_matchers_test), and the same
    // decision as OpenCV's predicted label.
    const double score = scores[static_cast<std::size_t>(r)];
    ASSERT_NEAR(score, -raw.at<float>(r), 1e-2 * std::max(1.0, std::abs(score)));
    if (std::abs(raw.at<float>(r)) > 1e-2) {
      ASSERT_EQ(score > 0, predicted.at<float>(r) == 1.0f);
    }
  }
}

TEST_F(MatcherIo, WrongFeatureCountFailsAtLoad) {
  cv::Mat samples(40, 7, CV_32F);
  cv::randu(samples, 0.0f, 1.0f);
  cv::Mat labels(40, 1, CV_32S);
  for (int r = 0; r < 40; ++r)
    labels.at<int>(r) = r % 2;
  auto svm = cv::ml::SVM::create();
  svm->setKernel(cv::ml::SVM::INTER);
  svm->train(samples, cv::ml::ROW_SAMPLE, labels);
  const std::string file = path("seven.yml");
  svm->save(file);
  expectThrowsMentioning([&] { loadMatcher(file); }, "takes 7 features");
  expectThrowsMentioning([&] { loadMatcher(file); }, file);
}

TEST_F(MatcherIo, CorruptMissingAndMismatchedFilesAreClearErrors) {
  expectThrowsMentioning([&] { loadMatcher(path("absent.yml")); }, "no such model file");

  const std::string garbage = path("garbage.yml");
  std::ofstream(garbage) << "this is not { a model";
  expectThrowsMentioning([&] { loadMatcher(garbage); }, garbage);

  const auto trained = learning::trainMatcher(MatcherKind::kSvm, FeatureSet::kWithTime,
                                              test::syntheticPairs(300, 4), {});
  const std::string good = path("good.yml");
  saveMatcher(*trained, MatcherMetadata{}, good);
  // Cut the model in half: the kind is still readable, the model is not.
  std::ifstream in(good);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string truncated = path("truncated.yml");
  std::ofstream(truncated) << text.substr(0, text.size() / 2);
  expectThrowsMentioning([&] { loadMatcher(truncated); }, truncated);

  const std::string other = path("other.yml");
  std::ofstream(other) << "%YAML:1.0\n---\nopencv_ml_rtrees:\n  format: 3\n";
  expectThrowsMentioning([&] { loadMatcher(other); }, "opencv_ml_rtrees");

  // A sidecar that contradicts the model.
  nlohmann::json sidecar = nlohmann::json::parse(std::ifstream(sidecarPath(good)));
  sidecar["feature_set"] = "without_time";
  std::ofstream(sidecarPath(good)) << sidecar.dump();
  expectThrowsMentioning([&] { loadMatcher(good); }, "takes 5 features");
  sidecar["feature_set"] = "with_time";
  sidecar["kind"] = "mlp";
  std::ofstream(sidecarPath(good)) << sidecar.dump();
  expectThrowsMentioning([&] { loadMatcher(good); }, "says kind mlp");
  std::ofstream(sidecarPath(good)) << "{ broken";
  expectThrowsMentioning([&] { loadMatcher(good); }, ".meta.json");
}

TEST_F(MatcherIo, AnSvmWhoseDecisionFunctionNamesAMissingSupportVectorIsRefused) {
  // Found by fuzzing: OpenCV loads such a model and then reads past its support vectors.
  std::ifstream in(std::string(ANCHORLAB_SOURCE_DIR) + "/models/matcher/default.yml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = text.find("index: [ ");
  ASSERT_NE(at, std::string::npos);
  ASSERT_EQ(text.substr(at + 9, 4), "165,");
  text.replace(at + 9, 3, "99999");  // the first index, past the 264 support vectors
  const std::string message = [&] {
    try {
      loadMatcherFromText(text, "", "broken.yml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("loaded");
  }();
  EXPECT_EQ(message, "broken.yml: SVM's decision function names support vector 99999 of 264");
  // A count that is no whole number (found by fuzzing: nlohmann's conversion of 1e300 to a
  // size_t is undefined behaviour).
  std::ifstream model_in(std::string(ANCHORLAB_SOURCE_DIR) + "/models/matcher/default.yml");
  const std::string model((std::istreambuf_iterator<char>(model_in)),
                          std::istreambuf_iterator<char>());
  try {
    loadMatcherFromText(model,
                        R"({"kind": "svm", "feature_set": "with_time", "training_samples": 1e300})",
                        "floaty.yml");
    ADD_FAILURE() << "loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("training_samples: expected a whole number ≥ 0, got"),
              std::string::npos)
        << e.what();
  }
  // A matrix that claims more than it holds, or a size that is no number (found by fuzzing:
  // OpenCV allocates what it claims, 17 GB here).
  for (const auto& [from, to, expected] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"      rows: 2\n", "      rows: 2000000000\n", "claims 2000000000×1 elements"},
           {"      cols: 1\n", "      cols:%1\n", "lacks a whole-number rows, cols, a dt or its data"},
           {"      data: ", "      da ta: ", "lacks a whole-number rows, cols, a dt or its data"}}) {
    std::string damaged = model;
    damaged.replace(damaged.find(from), from.size(), to);
    try {
      loadMatcherFromText(damaged, "", "damaged.yml");
      ADD_FAILURE() << "loaded " << to;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  }
  // No class count (found by fuzzing: OpenCV then divides by zero when it predicts).
  std::ifstream again(std::string(ANCHORLAB_SOURCE_DIR) + "/models/matcher/default.yml");
  std::string countless((std::istreambuf_iterator<char>(again)), std::istreambuf_iterator<char>());
  countless.erase(countless.find("   class_count: 2\n"), 18);
  try {
    loadMatcherFromText(countless, "", "countless.yml");
    ADD_FAILURE() << "loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("countless.yml: corrupt svm model (class_count is not 2"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(MatcherIo, SaveToAnUnwritablePlaceFailsCleanly) {
  const auto trained = learning::trainMatcher(MatcherKind::kKnn, FeatureSet::kWithTime,
                                              test::syntheticPairs(100, 4), {});
  expectThrowsMentioning(
      [&] { saveMatcher(*trained, MatcherMetadata{}, path("no/such/dir/model.yml")); },
      "model.yml");
}

}  // namespace
}  // namespace anchorlab::anchoring
