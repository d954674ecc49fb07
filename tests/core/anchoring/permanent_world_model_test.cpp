#include <gtest/gtest.h>

#include <anchorlab/anchoring/permanent_world_model.hpp>

#include "support/percept_factory.hpp"

namespace anchorlab::anchoring {
namespace {

TEST(PermanentWorldModel, IdsCountPerClass) {
  PermanentWorldModel world;
  EXPECT_EQ(world.acquire(test::makePercept("p0", "cup", 0, {0, 0, 0}), 0.0).id, "cup-1");
  EXPECT_EQ(world.acquire(test::makePercept("p1", "ball", 0, {1, 0, 0}), 0.0).id, "ball-1");
  EXPECT_EQ(world.acquire(test::makePercept("p2", "cup", 0, {2, 0, 0}), 0.5).id, "cup-2");
  ASSERT_EQ(world.anchors().size(), 3u);
  EXPECT_EQ(world.find("cup-2")->created_s, 0.5);
  EXPECT_EQ(world.find("cup-3"), nullptr);
}

TEST(PermanentWorldModel, ReacquireKeepsNewestPerceptAndBoundedHistory) {
  PermanentWorldModel world(PermanentWorldModel::Params{3});
  world.acquire(test::makePercept("p0", "cup", 0, {0, 0, 0}), 0.0);
  for (int i = 1; i <= 5; ++i) {
    world.reacquire("cup-1", test::makePercept("p0", "cup", 0, {0.1 * i, 0, 0}), i);
  }
  const Anchor& cup = *world.find("cup-1");
  EXPECT_EQ(cup.history.size(), 3u);
  EXPECT_DOUBLE_EQ(cup.latest.position_m.x(), 0.5);
  EXPECT_DOUBLE_EQ(cup.history.front().position_m.x(), 0.3);
  EXPECT_EQ(cup.observation_count, 6u);
  EXPECT_DOUBLE_EQ(cup.last_observed_s, 5.0);
  EXPECT_DOUBLE_EQ(world.features(0).position_m.x(), 0.5);
  EXPECT_THROW(world.reacquire("ball-9", test::makePercept("p", "ball", 0, {0, 0, 0}), 6),
               std::out_of_range);
}

TEST(PermanentWorldModel, QueriesByTime) {
  PermanentWorldModel world;
  world.acquire(test::makePercept("a", "cup", 0, {0, 0, 0}), 0.0);
  world.acquire(test::makePercept("b", "cup", 0, {1, 0, 0}), 1.0);
  world.acquire(test::makePercept("c", "cup", 0, {2, 0, 0}), 2.0);
  ASSERT_EQ(world.observedAt(2.0).size(), 1u);
  EXPECT_EQ(world.observedAt(2.0)[0]->id, "cup-3");
  EXPECT_EQ(world.seenWithin(2.0, 1.0).size(), 2u);  // last seen at 1 and 2
  EXPECT_EQ(world.seenWithin(2.0, 5.0).size(), 3u);
  EXPECT_EQ(world.seenWithin(0.5, 1.0).size(), 1u);  // the future is not "within"
}

TEST(PermanentWorldModel, StatesSettlePerFrame) {
  PermanentWorldModel world;
  world.acquire(test::makePercept("a", "cup", 0, {0, 0, 0}), 0.0);
  world.acquire(test::makePercept("b", "ball", 200, {1, 0, 0}), 0.0);
  world.reacquire("cup-1", test::makePercept("a", "cup", 0, {0, 0, 0}), 1.0);
  world.settleStates(1.0);
  EXPECT_EQ(world.find("cup-1")->state, AnchorState::kObserved);
  EXPECT_EQ(world.find("ball-1")->state, AnchorState::kLost);
  TrackBelief belief;
  belief.time_s = 1.0;
  belief.mean_m = {0.5, 0.5, 0.0};
  belief.particle_count = 100;
  world.track("ball-1", belief);
  EXPECT_EQ(world.find("ball-1")->state, AnchorState::kTracked);
  EXPECT_DOUBLE_EQ(world.find("ball-1")->position().x(), 0.5);
  world.track("cup-1", belief);  // an observation of the same instant wins
  EXPECT_EQ(world.find("cup-1")->state, AnchorState::kObserved);
  world.settleStates(2.0);  // no new belief at 2 s
  EXPECT_EQ(world.find("ball-1")->state, AnchorState::kLost);
  EXPECT_STREQ(anchorStateName(AnchorState::kTracked), "tracked");
}

TEST(PermanentWorldModel, MergingAnAnchorIntoAnotherKeepsEveryPerceptAndTheNewest) {
  PermanentWorldModel world;
  world.acquire(test::makePercept("a", "cup", 0, {0, 0, 0}), 0.0);         // cup-1
  world.acquire(test::makePercept("b", "ball", 200, {1, 0, 0}), 0.0);      // ball-1
  world.acquire(test::makePercept("c", "cup", 0, {0.5, 0, 0}), 1.0);       // cup-2, a phantom
  world.reacquire("cup-2", test::makePercept("c", "cup", 0, {0.6, 0, 0}), 2.0);
  world.mergeInto("cup-2", "cup-1");
  ASSERT_EQ(world.anchors().size(), 2u);
  EXPECT_EQ(world.find("cup-2"), nullptr);
  const Anchor* cup = world.find("cup-1");
  ASSERT_NE(cup, nullptr);
  EXPECT_EQ(cup->observation_count, 3u);
  EXPECT_DOUBLE_EQ(cup->created_s, 0.0);
  EXPECT_DOUBLE_EQ(cup->last_observed_s, 2.0);
  EXPECT_DOUBLE_EQ(cup->latest.position_m.x(), 0.6);
  ASSERT_EQ(cup->history.size(), 3u);
  EXPECT_DOUBLE_EQ(cup->history[1].time_s, 1.0);
  // The comparison features are the newest percept's, and indices stay right.
  EXPECT_DOUBLE_EQ(world.features(0).position_m.x(), 0.6);
  EXPECT_EQ(world.anchors()[0].id, "cup-1");
  EXPECT_EQ(world.anchors()[1].id, "ball-1");
  world.reacquire("ball-1", test::makePercept("b", "ball", 200, {1, 0, 0}), 3.0);
  EXPECT_EQ(world.observedAt(3.0).at(0)->id, "ball-1");
  // Ids are not reused.
  EXPECT_EQ(world.acquire(test::makePercept("d", "cup", 0, {2, 0, 0}), 3.0).id, "cup-3");
  EXPECT_THROW(world.mergeInto("cup-1", "cup-1"), std::invalid_argument);
  EXPECT_THROW(world.mergeInto("cup-9", "cup-1"), std::out_of_range);
}

}  // namespace
}  // namespace anchorlab::anchoring
