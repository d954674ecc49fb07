#include <gtest/gtest.h>

#include <anchorlab/config/stage_params.hpp>

#include "classification_test_helpers.hpp"

namespace anchorlab::classification {
namespace {

TEST(ClassifierConfig, DefaultsAreTheShippedModelWithFallback) {
  const config::StageParams params = config::readStageParams(config::Config::defaults());
  EXPECT_EQ(params.classifier.model, "default");
  EXPECT_TRUE(params.classifier.fallback);
  EXPECT_TRUE(params.classifier.known_labels.empty());
  EXPECT_EQ(params.classifier.dnn.input_width, 224);
  EXPECT_EQ(params.classifier.dnn.softmax, "auto");
}

TEST(ClassifierConfig, EveryKeyIsRead) {
  const config::StageParams params = config::readStageParams(config::Config::withOverrideText(
      "perception:\n  classifier:\n    model: 'dnn:net.onnx,net.txt'\n    fallback: false\n"
      "    known_labels: 'cup, coffee mug,'\n    dnn:\n      input_width: 32\n"
      "      mean: {b: 104, g: 117, r: 123}\n      scale: 0.5\n      swap_rb: true\n"
      "      softmax: never\n      config: net.pbtxt\n",
      "mine.yaml"));
  const ClassifierChoice& choice = params.classifier;
  EXPECT_EQ(choice.model, "dnn:net.onnx,net.txt");
  EXPECT_FALSE(choice.fallback);
  EXPECT_EQ(choice.known_labels, (std::vector<std::string>{"cup", "coffee mug"}));
  EXPECT_EQ(choice.dnn.input_width, 32);
  EXPECT_EQ(choice.dnn.input_height, 224);
  EXPECT_EQ(choice.dnn.mean_bgr, cv::Scalar(104, 117, 123));
  EXPECT_DOUBLE_EQ(choice.dnn.scale, 0.5);
  EXPECT_TRUE(choice.dnn.swap_rb);
  EXPECT_EQ(choice.dnn.softmax, "never");
  EXPECT_EQ(choice.dnn.config_path, "net.pbtxt");
}

TEST(ClassifierConfig, BadValuesNameTheKey) {
  const auto read = [](const std::string& yaml) {
    config::readStageParams(config::Config::withOverrideText(yaml, "mine.yaml"));
  };
  test::expectInputError([&] { read("perception:\n  classifier:\n    model: googlenet\n"); },
                         {"mine.yaml", "perception.classifier.model", "googlenet"});
  test::expectInputError(
      [&] { read("perception:\n  classifier:\n    dnn:\n      softmax: maybe\n"); },
      {"mine.yaml", "perception.classifier.dnn"});
  test::expectInputError([&] { read("perception:\n  classifier:\n    modle: default\n"); },
                         {"perception.classifier.modle"});
}

}  // namespace
}  // namespace anchorlab::classification
