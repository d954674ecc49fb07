#include <set>

#include <gtest/gtest.h>

#include <anchorlab/classification/classifier_choice.hpp>
#include <anchorlab/cloud/organized_segmenter.hpp>
#include <anchorlab/config/stage_params.hpp>
#include <anchorlab/perception/perception_pipeline.hpp>
#include <anchorlab/pipeline/perceiving_source.hpp>
#include <anchorlab/sim/builtin_scenarios.hpp>
#include <anchorlab/sim/scenario_frame_source.hpp>

namespace anchorlab::perception {
namespace {

const config::StageParams& defaults() {
  static const config::StageParams params = config::readStageParams(config::Config::defaults());
  return params;
}

std::shared_ptr<const PerceptionPipeline> pipelineWith(
    std::shared_ptr<const classification::Classifier> classifier) {
  return std::make_shared<const PerceptionPipeline>(
      std::make_shared<const cloud::OrganizedSegmenter>(defaults().segmentation),
      defaults().oracle.attributes, std::move(classifier));
}

TEST(PerceptionPipelineTest, PerceptsCarryAttributesTheTrueClassAndTheirTruth) {
  const sim::ScenarioFrameSource source(sim::builtinScenario("simple-occlusion"), std::nullopt);
  sensing::RgbdFrame frame;
  source.renderFrame(0, frame);
  const PerceptionResult result =
      pipelineWith(classification::setupClassifier(defaults().classifier).classifier)
          ->perceive(frame);
  ASSERT_EQ(result.percepts.size(), 3u);
  ASSERT_EQ(result.segments.size(), 3u);
  std::set<std::string> ids;
  for (std::size_t i = 0; i < result.percepts.size(); ++i) {
    const anchoring::Percept& percept = result.percepts[i];
    ids.insert(percept.id);
    EXPECT_EQ(percept.time_s, frame.time_s);
    ASSERT_TRUE(percept.truth_id.has_value());
    // The shipped classifier names each object's class (cup, ball, block are its ids too).
    EXPECT_EQ(percept.class_label, *percept.truth_id);
    EXPECT_GT(percept.class_confidence, 0.5);
    EXPECT_FALSE(percept.class_distribution.empty());
    // Positions in the world: on the table, inside its top.
    EXPECT_GT(percept.position_m.z(), 0.0);
    EXPECT_LT(percept.position_m.z(), 0.12);
    EXPECT_GT(percept.size_m.minCoeff(), 0.02);
    EXPECT_FALSE(percept.color_word.empty());
  }
  EXPECT_EQ(ids, (std::set<std::string>{"p0", "p1", "p2"}));
  std::vector<std::string> stages;
  for (const auto& [stage, ms] : result.stage_ms) {
    stages.push_back(stage);
    EXPECT_GE(ms, 0.0);
  }
  EXPECT_EQ(stages, (std::vector<std::string>{"cloud", "normals", "planes", "clusters",
                                              "attributes", "classification"}));
}

TEST(PerceptionPipelineTest, WithoutAClassifierPerceptsAreUnclassifiedObjects) {
  const sim::ScenarioFrameSource source(sim::builtinScenario("simple-occlusion"), std::nullopt);
  sensing::RgbdFrame frame;
  source.renderFrame(0, frame);
  const PerceptionResult result = pipelineWith(nullptr)->perceive(frame);
  ASSERT_EQ(result.percepts.size(), 3u);
  for (const anchoring::Percept& percept : result.percepts) {
    EXPECT_EQ(percept.class_label, kUnclassifiedLabel);
    EXPECT_EQ(percept.class_confidence, 0.0);
  }
}

TEST(PerceptionPipelineTest, ASourceGoesOnPastAFrameItCannotPerceive) {
  // A frame source whose second frame has a colour image of the wrong size.
  class Frames : public sensing::FrameSource {
   public:
    std::string kind() const override { return "test"; }
    std::string name() const override { return "frames"; }
    std::size_t frameCount() const override { return 3; }
    bool next(sensing::RgbdFrame& frame) override {
      if (next_ == 3) {
        return false;
      }
      source_.renderFrame(next_, frame);
      if (next_ == 1) {
        frame.bgr = frame.bgr(cv::Rect(0, 0, 100, 100)).clone();
      }
      ++next_;
      return true;
    }
    void rewind() override { next_ = 0; }

   private:
    sim::ScenarioFrameSource source_{sim::builtinScenario("simple-occlusion"), std::nullopt};
    std::size_t next_ = 0;
  };
  std::vector<std::string> warnings;
  pipeline::PerceivingSource source(std::make_unique<Frames>(), pipelineWith(nullptr),
                                    [&](const std::string& w) { warnings.push_back(w); });
  EXPECT_EQ(source.perception(), "organized");
  pipeline::PerceptFrame frame;
  std::vector<std::size_t> counts;
  while (source.next(frame)) {
    counts.push_back(frame.percepts.size());
  }
  EXPECT_EQ(counts, (std::vector<std::size_t>{3, 0, 3}));
  // The last frame and what perception made of it stay for the views.
  ASSERT_NE(source.lastFrame(), nullptr);
  ASSERT_NE(source.lastResult(), nullptr);
  EXPECT_EQ(source.lastResult()->percepts.size(), 3u);
  EXPECT_EQ(source.lastFrame()->bgr.size(), source.lastResult()->segments.front().mask.size());
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("differ in size"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("frames: frame at"), std::string::npos) << warnings[0];
}

TEST(PerceptionPipelineTest, AClassifierSwappedInNamesTheFramesFromTheNextOn) {
  // A classifier a person just trained, reduced to its answer: everything is a mug.
  class Mugs : public classification::Classifier {
   public:
    classification::ClassDistribution classify(
        const classification::ClassifierInput&) const override {
      return {{"mug", 1.0}};
    }
    const std::vector<std::string>& labels() const override { return labels_; }
    std::string describe() const override { return "mugs"; }

   private:
    std::vector<std::string> labels_{"mug"};
  };
  class Frames : public sensing::FrameSource {
   public:
    std::string kind() const override { return "test"; }
    std::string name() const override { return "frames"; }
    std::size_t frameCount() const override { return 3; }
    bool next(sensing::RgbdFrame& frame) override {
      if (next_ == 3) {
        return false;
      }
      source_.renderFrame(next_++, frame);
      return true;
    }
    void rewind() override { next_ = 0; }

   private:
    sim::ScenarioFrameSource source_{sim::builtinScenario("simple-occlusion"), std::nullopt};
    std::size_t next_ = 0;
  };
  const auto shared = pipelineWith(nullptr);
  pipeline::PerceivingSource source(std::make_unique<Frames>(), shared, nullptr);
  pipeline::PerceptFrame frame;
  ASSERT_TRUE(source.next(frame));
  EXPECT_EQ(frame.percepts.at(0).class_label, kUnclassifiedLabel);
  ASSERT_TRUE(source.setClassifier(std::make_shared<const Mugs>()));
  ASSERT_TRUE(source.next(frame));
  ASSERT_EQ(frame.percepts.size(), 3u);
  for (const anchoring::Percept& percept : frame.percepts) {
    EXPECT_EQ(percept.class_label, "mug");
  }
  // The pipeline it started with is someone else's too, and stays as it was.
  EXPECT_EQ(shared->classifier(), nullptr);
  source.rewind();
  ASSERT_TRUE(source.next(frame));
  EXPECT_EQ(frame.percepts.at(0).class_label, "mug");  // a restart keeps the new classifier
}

}  // namespace
}  // namespace anchorlab::perception
