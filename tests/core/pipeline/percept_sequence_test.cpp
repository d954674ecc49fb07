#include <sstream>

#include <gtest/gtest.h>

#include <anchorlab/anchoring/color_histogram.hpp>
#include <anchorlab/common/error.hpp>
#include <anchorlab/pipeline/builtin_sequence.hpp>
#include <anchorlab/pipeline/percept_sequence.hpp>

namespace anchorlab::pipeline {
namespace {

const std::string kGoodPercept =
    R"({"id":"p0","position":[0,0.6,0.05],"size":[0.08,0.08,0.1],"color_hsv":[2,0.85,0.75],)"
    R"("class":"cup","class_confidence":0.9,"truth_id":"cup-a"})";

std::string errorOf(const std::string& text) {
  std::istringstream in(text);
  try {
    readPerceptSequence(in, "seq.jsonl");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PerceptSequence, ParsesFramesAndPercepts) {
  std::istringstream in("# comment\n{\"time\":0.0,\"percepts\":[" + kGoodPercept +
                        "]}\n\n{\"time\":0.1,\"percepts\":[]}\n");
  const PerceptSequence sequence = readPerceptSequence(in, "seq.jsonl");
  ASSERT_EQ(sequence.frames.size(), 2u);
  const anchoring::Percept& cup = sequence.frames[0].percepts.at(0);
  EXPECT_EQ(cup.id, "p0");
  EXPECT_EQ(cup.class_label, "cup");
  EXPECT_DOUBLE_EQ(cup.class_confidence, 0.9);
  EXPECT_DOUBLE_EQ(cup.position_m.y(), 0.6);
  EXPECT_EQ(cup.color_histogram.size(), static_cast<std::size_t>(anchoring::HsvBins::kCount));
  EXPECT_EQ(cup.color_word, "red");
  EXPECT_EQ(cup.truth_id.value(), "cup-a");
  EXPECT_EQ(sequence.truth_ids, std::vector<std::string>{"cup-a"});
  EXPECT_TRUE(sequence.frames[1].percepts.empty());
}

TEST(PerceptSequence, ExplicitHistogramIsNormalised) {
  std::string bins = "[2";
  for (int i = 1; i < anchoring::HsvBins::kCount; ++i)
    bins += ",0";
  bins += "]";
  std::istringstream in(R"({"time":0,"percepts":[{"id":"a","position":[0,0,0],)"
                        R"("size":[0.1,0.1,0.1],"class":"ball","color_histogram":)" +
                        bins + "}]}\n");
  const auto sequence = readPerceptSequence(in, "seq.jsonl");
  EXPECT_FLOAT_EQ(sequence.frames[0].percepts[0].color_histogram[0], 1.0f);
}

TEST(PerceptSequence, MalformedLinesNameLineAndField) {
  const std::string frame0 = "{\"time\":0,\"percepts\":[" + kGoodPercept + "]}\n";
  EXPECT_EQ(errorOf(frame0 + "{\"time\":0.1,\"percepts\":[{\"id\":\"p0\"}]}\n"),
            "seq.jsonl:2: percepts[0].position: missing");
  EXPECT_EQ(
      errorOf(
          frame0 + "{\"time\":0.1,\"percepts\":[" +
          std::string(
              R"({"id":"p0","position":[0,0],"size":[1,1,1],"class":"x","color_hsv":[0,1,1]})") +
          "]}\n"),
      "seq.jsonl:2: percepts[0].position: expected a list of 3 numbers");
  EXPECT_EQ(errorOf(frame0 + "{\"time\":0.0,\"percepts\":[]}\n"),
            "seq.jsonl:2: time: must be greater than the previous frame's 0.000000");
  EXPECT_EQ(errorOf("{\"time\":0,\"percepts\":[" + kGoodPercept + "," + kGoodPercept + "]}\n"),
            "seq.jsonl:1: percepts[1].id: 'p0' occurs twice in this frame");
  EXPECT_EQ(errorOf("{\"time\":0,\"percepts\":[], \"extra\":1}\n"),
            "seq.jsonl:1: extra: unknown field");
  EXPECT_EQ(errorOf("{\"time\":\"soon\",\"percepts\":[]}\n"),
            "seq.jsonl:1: time: expected a number");
  EXPECT_EQ(
      errorOf(
          R"({"time":0,"percepts":[{"id":"a","position":[0,0,0],"size":[1,1,1],"class":"x"}]})"),
      "seq.jsonl:1: percepts[0]: give exactly one of color_histogram and color_hsv");
  EXPECT_EQ(
      errorOf(
          R"({"time":0,"percepts":[{"id":"a","position":[0,0,0],"size":[1,-1,1],"class":"x","color_hsv":[0,1,1]}]})"),
      "seq.jsonl:1: percepts[0].size: extents must be ≥ 0");
  EXPECT_EQ(
      errorOf(
          R"({"time":0,"percepts":[{"id":"a","position":[0,0,0],"size":[1,1,1],"class":"x","color_hsv":[0,1,1],"class_confidence":7}]})"),
      "seq.jsonl:1: percepts[0].class_confidence: must be in [0, 1]");
  EXPECT_NE(errorOf("{\"time\":1E888887,\"percepts\":[]}\n")
                .find("seq.jsonl:1: invalid JSON: number overflow"),
            std::string::npos);  // found by the fuzz target
  EXPECT_NE(errorOf("{\"time\":0,\"percepts\":[\n").find("seq.jsonl:1: invalid JSON:"),
            std::string::npos);
  EXPECT_EQ(errorOf("# nothing\n"), "seq.jsonl: no frames");
  EXPECT_THROW(readPerceptSequenceFile("/nonexistent/seq.jsonl"), InputError);
}

TEST(PerceptSequence, BuiltinSequenceLoads) {
  const PerceptSequence sequence = builtinSequence();
  EXPECT_EQ(sequence.source, kBuiltinSequenceName);
  EXPECT_EQ(sequence.frames.size(), 80u);
  EXPECT_EQ(sequence.truth_ids,
            (std::vector<std::string>{"apple-a", "ball-a", "block-a", "cup-a"}));
}

}  // namespace
}  // namespace anchorlab::pipeline
