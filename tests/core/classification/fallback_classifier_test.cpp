#include <gtest/gtest.h>

#include <anchorlab/classification/classifier_choice.hpp>
#include <anchorlab/classification/classifier_trainer.hpp>
#include <anchorlab/classification/fallback_classifier.hpp>

#include "classification_test_helpers.hpp"

namespace anchorlab::classification {
namespace {

// A classifier that answers what it is told to, or throws.
class ScriptedClassifier : public Classifier {
 public:
  ScriptedClassifier(std::vector<std::string> labels, ClassDistribution answer, bool fails)
      : labels_(std::move(labels)), answer_(std::move(answer)), fails_(fails) {}
  ClassDistribution classify(const ClassifierInput&) const override {
    ++calls;
    if (fails_) {
      throw std::runtime_error("forward pass failed");
    }
    return answer_;
  }
  const std::vector<std::string>& labels() const override { return labels_; }
  std::string describe() const override { return "scripted"; }
  mutable int calls = 0;

 private:
  std::vector<std::string> labels_;
  ClassDistribution answer_;
  bool fails_;
};

const auto kSegment = test::flatSegment({0, 0, 255}, 4, 4, {0.1, 0.1, 0.1}, "cup");

std::shared_ptr<ScriptedClassifier> secondary() {
  return std::make_shared<ScriptedClassifier>(std::vector<std::string>{"ball", "cup"},
                                              ClassDistribution{{"ball", 0.2}, {"cup", 0.8}},
                                              false);
}

TEST(FallbackClassifier, AGoodAnswerPassesWithUnknownLabelsDropped) {
  const auto primary = std::make_shared<ScriptedClassifier>(
      std::vector<std::string>{"cup", "mug"},
      ClassDistribution{{"cup", 0.6}, {"mug", 0.2}, {"ball", 0.2}}, false);
  const auto fallback = secondary();
  const FallbackClassifier classifier(primary, fallback);
  const ClassDistribution answer = classifier.classify(kSegment.input());
  EXPECT_EQ(answer.size(), 2u);
  EXPECT_NEAR(answer.at("cup"), 0.75, 1e-12);
  EXPECT_NEAR(answer.at("ball"), 0.25, 1e-12);
  EXPECT_EQ(fallback->calls, 0);
  EXPECT_TRUE(classifier.warnings().empty());
  EXPECT_EQ(classifier.labels(), (std::vector<std::string>{"cup", "ball"}));
}

TEST(FallbackClassifier, AFailingPrimaryFallsBackAndWarnsOnce) {
  std::vector<std::string> sunk;
  const FallbackClassifier classifier(
      std::make_shared<ScriptedClassifier>(std::vector<std::string>{"cup"}, ClassDistribution{},
                                           true),
      secondary(), {}, [&](const std::string& line) { sunk.push_back(line); });
  for (int frame = 0; frame < 50; ++frame) {
    EXPECT_EQ(topLabel(classifier.classify(kSegment.input())), "cup");
  }
  ASSERT_EQ(classifier.warnings().size(), 1u);
  EXPECT_NE(classifier.warnings()[0].find("forward pass failed; using scripted instead"),
            std::string::npos)
      << classifier.warnings()[0];
  EXPECT_EQ(sunk, classifier.warnings());
  EXPECT_EQ(classifier.fallbackCount(), 50u);
}

TEST(FallbackClassifier, AnUnknownTopLabelOrNoAnswerFallsBack) {
  const auto imagenet = std::make_shared<ScriptedClassifier>(
      std::vector<std::string>{"coffee mug", "cup"},
      ClassDistribution{{"coffee mug", 0.9}, {"cup", 0.1}}, false);
  const FallbackClassifier classifier(imagenet, secondary());
  EXPECT_EQ(classifier.classify(kSegment.input()),
            (ClassDistribution{{"ball", 0.2}, {"cup", 0.8}}));
  classifier.classify(kSegment.input());
  ASSERT_EQ(classifier.warnings().size(), 1u);
  EXPECT_NE(classifier.warnings()[0].find("'coffee mug', a label anchorlab does not know"),
            std::string::npos);

  const FallbackClassifier silent(std::make_shared<ScriptedClassifier>(
                                      std::vector<std::string>{"cup"}, ClassDistribution{}, false),
                                  secondary());
  EXPECT_EQ(topLabel(silent.classify(kSegment.input())), "cup");
  EXPECT_NE(silent.warnings().at(0).find("gave no answer"), std::string::npos);
}

class ClassifierChoiceTest : public test::TempDirTest {};

TEST_F(ClassifierChoiceTest, TheShippedModelKnowsTheSimulatorsClassesAndSaysWhenItDoesNot) {
  ASSERT_TRUE(hasDefaultClassifier());
  ClassifierChoice choice;
  const ClassifierSetup setup = setupClassifier(choice);
  ASSERT_TRUE(setup.classifier);
  EXPECT_TRUE(setup.warnings.empty());
  EXPECT_EQ(setup.classifier->labels(),
            (std::vector<std::string>{"apple", "ball", "block", "box", "cup", "hand", "object"}));
  EXPECT_NE(setup.classifier->describe().find("or unknown"), std::string::npos);
  EXPECT_NE(setup.classifier->describe().find(kDefaultClassifierName), std::string::npos);
  choice.model = "none";
  EXPECT_FALSE(setupClassifier(choice).classifier);
  EXPECT_FALSE(loadClassifier(choice));
}

TEST_F(ClassifierChoiceTest, AModelThatDoesNotLoadLeavesTheDefaultWithAWarning) {
  write("bad.onnx", "garbage");
  write("bad.labels", "cup\n");
  for (const std::string& model :
       {"dnn:" + path("missing.onnx"), "dnn:" + path("bad.onnx"), "feature:" + path("none.yml")}) {
    ClassifierChoice choice;
    choice.model = model;
    std::vector<std::string> sunk;
    const ClassifierSetup setup =
        setupClassifier(choice, [&](const std::string& line) { sunk.push_back(line); });
    ASSERT_TRUE(setup.classifier) << model;
    EXPECT_EQ(setup.classifier, defaultClassifier());
    ASSERT_EQ(setup.warnings.size(), 1u);
    EXPECT_NE(setup.warnings[0].find(path("")), std::string::npos) << setup.warnings[0];
    EXPECT_NE(setup.warnings[0].find("instead"), std::string::npos) << setup.warnings[0];
    EXPECT_EQ(sunk, setup.warnings);
    // Without the fallback the same choice is an error naming the file.
    choice.fallback = false;
    test::expectInputError([&] { setupClassifier(choice); }, {path("")});
  }
}

TEST_F(ClassifierChoiceTest, MalformedChoicesAreExplained) {
  for (const char* model : {"feature:", "dnn:", "dnn:,labels.txt", "googlenet", ""}) {
    ClassifierChoice choice;
    choice.model = model;
    test::expectInputError([&] { setupClassifier(choice); }, {"is not a classifier"});
  }
}

}  // namespace
}  // namespace anchorlab::classification
