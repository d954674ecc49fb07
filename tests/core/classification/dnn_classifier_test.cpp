#include <cmath>
#include <cstdint>
#include <fstream>

#include <gtest/gtest.h>

#include <anchorlab/classification/classifier_choice.hpp>
#include <anchorlab/classification/classifier_trainer.hpp>
#include <anchorlab/classification/dnn_classifier.hpp>

#include "classification_test_helpers.hpp"

namespace anchorlab::classification {
namespace {

// A real Darknet network the test writes: an 8 × 8 × 3 input, a 1 × 1 convolution with two
// filters, global average pooling and a softmax. With inputs scaled to [0, 1] in B, G, R order,
// filter 0 is 4R − 2G − 2B ("red-thing") and filter 1 is 4B − 2R − 2G ("blue-thing"), so the
// mean colour of the masked patch decides the class.
constexpr const char* kCfg =
    "[net]\nwidth=8\nheight=8\nchannels=3\n\n"
    "[convolutional]\nfilters=2\nsize=1\nstride=1\npad=0\nactivation=linear\n\n"
    "[avgpool]\n\n[softmax]\n";

void writeWeights(const std::string& path, bool truncated = false) {
  std::ofstream out(path, std::ios::binary);
  const std::int32_t header[3] = {0, 2, 0};  // major, minor, revision
  const std::uint64_t seen = 0;
  out.write(reinterpret_cast<const char*>(header), sizeof header);
  out.write(reinterpret_cast<const char*>(&seen), sizeof seen);
  const float biases[2] = {0.0f, 0.0f};
  // Per filter, one weight per input channel (B, G, R).
  const float weights[6] = {-2.0f, -2.0f, 4.0f, 4.0f, -2.0f, -2.0f};
  out.write(reinterpret_cast<const char*>(biases), sizeof biases);
  out.write(reinterpret_cast<const char*>(weights), truncated ? 2 * sizeof(float) : sizeof weights);
}

class DnnClassifierTest : public test::TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    write("tiny.cfg", kCfg);
    writeWeights(path("tiny.weights"));
    write("tiny.labels", "red-thing\n\nblue-thing\n");
  }
  DnnClassifier::Params params() const {
    DnnClassifier::Params p;
    p.model_path = path("tiny.weights");
    p.input_width = 8;
    p.input_height = 8;
    p.scale = 1.0 / 255.0;
    return p;
  }
};

TEST_F(DnnClassifierTest, DarknetModelMapsMeanColourToClasses) {
  const DnnClassifier classifier(params());  // .cfg and .labels found beside the model
  EXPECT_EQ(classifier.labels(), (std::vector<std::string>{"red-thing", "blue-thing"}));
  // A square patch, all red: every pooled pixel has logits 4 and −2, so softmax gives
  // 1 / (1 + e^−6) to red-thing.
  const auto red = test::flatSegment({0, 0, 255}, 16, 16, {0.1, 0.1, 0.1}, "red-thing");
  const ClassDistribution answer = classifier.classify(red.input());
  ASSERT_EQ(answer.size(), 2u);
  EXPECT_NEAR(answer.at("red-thing"), 1.0 / (1.0 + std::exp(-6.0)), 1e-5);
  EXPECT_NEAR(answer.at("red-thing") + answer.at("blue-thing"), 1.0, 1e-6);
  // A wide patch is padded to a square with the mean (0 in the blob): still red, less sure.
  const auto wide = test::flatSegment({0, 0, 255}, 12, 30, {0.1, 0.1, 0.1}, "red-thing");
  const ClassDistribution padded = classifier.classify(wide.input());
  EXPECT_GT(padded.at("red-thing"), 0.5);
  EXPECT_LT(padded.at("red-thing"), answer.at("red-thing"));
  const auto blue = test::flatSegment({255, 0, 0}, 20, 20, {0.1, 0.1, 0.1}, "blue-thing");
  EXPECT_EQ(topLabel(classifier.classify(blue.input())), "blue-thing");
  EXPECT_NE(classifier.describe().find("2 labels, 8×8 input"), std::string::npos);
}

TEST_F(DnnClassifierTest, OnlyTheMaskedPixelsCount) {
  const DnnClassifier classifier(params());
  // Left third red and in the mask, the rest blue and outside it.
  auto segment = test::flatSegment({255, 0, 0}, 16, 16, {0.1, 0.1, 0.1}, "red-thing");
  segment.bgr_patch.colRange(0, 5).setTo(cv::Scalar(0, 0, 255));
  segment.mask_patch.setTo(0);
  segment.mask_patch.colRange(0, 5).setTo(255);
  EXPECT_EQ(topLabel(classifier.classify(segment.input())), "red-thing");
  // The background becomes the mean: 0 in the blob.
  const cv::Mat blob = classifier.blobOf(segment.input());
  ASSERT_EQ(blob.dims, 4);
  EXPECT_EQ(blob.size[1], 3);
  EXPECT_FLOAT_EQ(blob.ptr<float>(0, 0)[7], 0.0f);  // B of a pixel on the right: masked out
}

TEST_F(DnnClassifierTest, TheChoiceLoadsItWithAnExplicitLabelsFile) {
  write("other.txt", "red-thing\nblue-thing\n");
  ClassifierChoice choice;
  choice.model = "dnn:" + path("tiny.weights") + "," + path("other.txt");
  choice.dnn = params();
  const auto classifier = loadClassifier(choice);
  const auto red = test::flatSegment({0, 0, 200}, 8, 8, {0.1, 0.1, 0.1}, "red-thing");
  EXPECT_EQ(topLabel(classifier->classify(red.input())), "red-thing");
}

TEST_F(DnnClassifierTest, BadFilesAreExplained) {
  DnnClassifier::Params p = params();
  p.model_path = path("none.onnx");
  test::expectInputError([&] { DnnClassifier{p}; }, {path("none.onnx"), "no such DNN model"});

  write("three.labels", "a\nb\nc\n");
  p = params();
  p.labels_path = path("three.labels");
  test::expectInputError([&] { DnnClassifier{p}; },
                         {path("tiny.weights"), "answers 2 classes", "has 3 labels"});

  write("empty.labels", "\n  \n");
  p.labels_path = path("empty.labels");
  test::expectInputError([&] { DnnClassifier{p}; }, {path("empty.labels"), "no label"});

  writeWeights(path("cut.weights"), true);  // four of the six convolution weights missing
  write("cut.cfg", kCfg);
  p = params();
  p.model_path = path("cut.weights");
  p.labels_path = path("tiny.labels");
  test::expectInputError([&] { DnnClassifier{p}; },
                         {path("cut.weights"), "truncated Darknet weights: 36 bytes", "need 52"});

  write("lonely.weights", "junk");
  p.model_path = path("lonely.weights");
  test::expectInputError([&] { DnnClassifier{p}; }, {path("lonely.weights"), ".cfg"});

  write("junk.onnx", "this is not a protobuf");
  p.model_path = path("junk.onnx");
  test::expectInputError([&] { DnnClassifier{p}; }, {path("junk.onnx"), "cannot load"});
}

}  // namespace
}  // namespace anchorlab::classification
