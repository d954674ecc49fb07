#include <gtest/gtest.h>

#include <anchorlab/learning/decision_kind.hpp>

namespace anchorlab::learning {
namespace {

TEST(DecisionKindTest, NamesRoundTrip) {
  for (const DecisionKind kind : kDecisionKinds) {
    const std::optional<DecisionKind> back = decisionKindFromName(decisionKindName(kind));
    ASSERT_TRUE(back.has_value()) << decisionKindName(kind);
    EXPECT_EQ(*back, kind);
  }
  EXPECT_FALSE(decisionKindFromName("unknown").has_value());
  EXPECT_STREQ(decisionKindName(DecisionKind::kMovedWhileHidden), "moved-while-hidden");
}

TEST(DecisionKindTest, EachConditionAloneGivesItsKind) {
  EXPECT_EQ(classifyDecision({}), DecisionKind::kRoutine);
  DecisionFacts facts;
  facts.merge_or_split = true;
  EXPECT_EQ(classifyDecision(facts), DecisionKind::kMergeSplit);
  facts = {};
  facts.unseen_before = true;
  facts.moved_since_seen_m = 0.049;
  EXPECT_EQ(classifyDecision(facts), DecisionKind::kReappearance);
  facts.moved_since_seen_m = 0.05;
  EXPECT_EQ(classifyDecision(facts), DecisionKind::kMovedWhileHidden);
  facts = {};
  facts.nearest_twin_m = 0.20;
  EXPECT_EQ(classifyDecision(facts), DecisionKind::kTwins);
  facts.nearest_twin_m = 0.21;
  EXPECT_EQ(classifyDecision(facts), DecisionKind::kRoutine);
  facts = {};
  facts.visible_fraction = 0.69;
  EXPECT_EQ(classifyDecision(facts), DecisionKind::kPartialOcclusion);
  facts.visible_fraction = 0.7;
  EXPECT_EQ(classifyDecision(facts), DecisionKind::kRoutine);
  facts = {};
  facts.light_changing = true;
  EXPECT_EQ(classifyDecision(facts), DecisionKind::kLightChange);
}

TEST(DecisionKindTest, PrecedenceFollowsTheListOrder) {
  DecisionFacts all;
  all.merge_or_split = true;
  all.unseen_before = true;
  all.moved_since_seen_m = 0.3;
  all.nearest_twin_m = 0.1;
  all.visible_fraction = 0.2;
  all.light_changing = true;
  EXPECT_EQ(classifyDecision(all), DecisionKind::kMergeSplit);
  all.merge_or_split = false;
  EXPECT_EQ(classifyDecision(all), DecisionKind::kMovedWhileHidden);
  all.unseen_before = false;
  EXPECT_EQ(classifyDecision(all), DecisionKind::kTwins);
  all.nearest_twin_m.reset();
  EXPECT_EQ(classifyDecision(all), DecisionKind::kPartialOcclusion);
  all.visible_fraction = 1.0;
  EXPECT_EQ(classifyDecision(all), DecisionKind::kLightChange);
  // Thresholds come from the parameters.
  DecisionKindParams params;
  params.twin_distance_m = 0.05;
  DecisionFacts twins;
  twins.nearest_twin_m = 0.1;
  EXPECT_EQ(classifyDecision(twins, params), DecisionKind::kRoutine);
}

}  // namespace
}  // namespace anchorlab::learning
