#include <cmath>

#include <gtest/gtest.h>

#include <anchorlab/anchoring/anchoring_system.hpp>
#include <anchorlab/anchoring/motion_model.hpp>
#include <anchorlab/anchoring/rule_matcher.hpp>
#include <anchorlab/anchoring/similarity.hpp>

#include "support/percept_factory.hpp"

namespace anchorlab::anchoring {
namespace {

using test::makePercept;

constexpr double kFrame = 1.0 / 30.0;

// A percept track moving at `velocity` m/s from `start`, `count` frames at 30 Hz.
std::deque<Percept> track(const Eigen::Vector3d& start, const Eigen::Vector3d& velocity, int count,
                          double t0 = 0.0) {
  std::deque<Percept> history;
  for (int i = 0; i < count; ++i) {
    const double t = t0 + i * kFrame;
    history.push_back(makePercept("p", "ball", 220, start + velocity * (t - t0),
                                  Eigen::Vector3d(0.06, 0.06, 0.06), t));
  }
  return history;
}

TEST(MotionModel, FitsTheVelocityOfAStraightTrackOverItsWindow) {
  const MotionModel motion;
  // 30 frames (1 s) at 0.2 m/s in x; only the last 0.3 s count, and a line fits them exactly.
  const Eigen::Vector3d v = motion.velocity(track({0, 0.5, 0}, {0.2, 0, 0}, 30));
  EXPECT_NEAR(v.x(), 0.2, 1e-9);
  EXPECT_NEAR(v.y(), 0.0, 1e-9);
  EXPECT_NEAR(v.z(), 0.0, 1e-9);
  // A turn before the window does not count: only the newest 0.3 s are fitted.
  std::deque<Percept> turned = track({0, 0.5, 0}, {0, 0.3, 0}, 20);
  for (const Percept& p : track(turned.back().position_m, {0.1, 0, 0}, 15, 20 * kFrame)) {
    turned.push_back(p);
  }
  EXPECT_NEAR(motion.velocity(turned).x(), 0.1, 1e-9);
  EXPECT_NEAR(motion.velocity(turned).y(), 0.0, 1e-9);
}

TEST(MotionModel, NoVelocityFromTooLittleTooSlowOrWhenOff) {
  const MotionModel motion;
  EXPECT_EQ(motion.velocity({}), Eigen::Vector3d::Zero());
  // 3 observations (< 4), 0.067 s.
  EXPECT_EQ(motion.velocity(track({0, 0, 0}, {0.5, 0, 0}, 3)), Eigen::Vector3d::Zero());
  // 2 cm/s is centroid noise, not motion (min 3 cm/s).
  EXPECT_EQ(motion.velocity(track({0, 0, 0}, {0.02, 0, 0}, 30)), Eigen::Vector3d::Zero());
  MotionModel::Params off;
  off.enabled = false;
  EXPECT_EQ(MotionModel(off).velocity(track({0, 0, 0}, {0.5, 0, 0}, 30)), Eigen::Vector3d::Zero());
}

TEST(MotionModel, ClipsImplausibleSpeeds) {
  const MotionModel motion;  // at most 1 m/s
  const Eigen::Vector3d v = motion.velocity(track({0, 0, 0}, {3.0, 4.0, 0}, 30));
  EXPECT_NEAR(v.norm(), 1.0, 1e-9);
  EXPECT_NEAR(v.x() / v.y(), 0.75, 1e-9);
}

TEST(MotionModel, ExpectationCarriesOnAndFades) {
  const MotionModel motion;  // fade 0.5 s
  Anchor anchor;
  anchor.latest = makePercept("p", "ball", 220, {0.1, 0.5, 0});
  anchor.last_observed_s = 2.0;
  anchor.velocity_m_s = Eigen::Vector3d(0.2, 0, 0);
  // Δt = 0.6 s: travel 0.5 (1 − e^−1.2) = 0.3494 s at 0.2 m/s = 6.99 cm.
  const Eigen::Vector3d at = motion.expectedPosition(anchor, 2.6);
  EXPECT_NEAR(at.x(), 0.1 + 0.2 * 0.5 * (1.0 - std::exp(-1.2)), 1e-12);
  // However long it is unseen, it goes at most v · fade = 10 cm.
  EXPECT_NEAR(motion.expectedPosition(anchor, 1000.0).x(), 0.2, 1e-9);
  // At its own instant, where it was seen.
  EXPECT_NEAR(motion.expectedPosition(anchor, 2.0).x(), 0.1, 1e-12);
  MotionModel::Params off;
  off.enabled = false;
  EXPECT_EQ(MotionModel(off).expectedPosition(anchor, 2.6), anchor.latest.position_m);
}

TEST(MotionModel, AMergedExpectationStaysInsideTheMergedSegment) {
  const MotionModel motion;
  Anchor anchor;
  anchor.latest = makePercept("p", "cup", 0, {0.0, 0.5, 0.05});
  anchor.last_observed_s = 0.0;
  anchor.velocity_m_s = Eigen::Vector3d(0.5, 0, 0);
  // A segment spanning x in [−0.09, 0.09]; the motion alone would put it at 0.5·0.5·(1−e^−2).
  const Percept segment = makePercept("q", "cup", 0, {0.0, 0.5, 0.05}, {0.18, 0.09, 0.1});
  const Eigen::Vector3d at = motion.expectedPosition(anchor, 1.0, &segment);
  EXPECT_NEAR(at.x(), 0.09, 1e-12);
  EXPECT_NEAR(at.y(), 0.5, 1e-12);
}

TEST(MotionModel, AMergeNeedsASegmentThatGrewAndHoldsTheExpectation) {
  const MotionModel motion;  // growth 1.25, margin 2 cm
  const Percept before = makePercept("a", "cup", 0, {0.0, 0.5, 0.05}, {0.09, 0.09, 0.1});
  const Percept merged = makePercept("a", "cup", 0, {0.04, 0.5, 0.05}, {0.18, 0.09, 0.1});
  EXPECT_TRUE(motion.mergedInto({0.1, 0.5, 0.05}, merged, before));
  // Outside the box and its 2 cm margin (the box reaches x = 0.13).
  EXPECT_FALSE(motion.mergedInto({0.16, 0.5, 0.05}, merged, before));
  // A segment of the partner's own size holds one object: the other passed behind it.
  EXPECT_FALSE(motion.mergedInto({0.02, 0.5, 0.05}, before, before));
}

AnchoringSystem systemWith(bool motion_on) {
  AnchoringSystem::Params params;
  params.motion.enabled = motion_on;
  return AnchoringSystem(params, std::make_shared<RuleMatcher>());
}

// A ball rolls at 0.2 m/s for 1 s, is unseen for 19 frames (0.633 s, behind something), and
// reappears 12 cm on, where it was going.
constexpr double kUnseen = 19 * kFrame;
double reappearanceSimilarity(bool motion_on) {
  AnchoringSystem system = systemWith(motion_on);
  const Eigen::Vector3d size(0.06, 0.06, 0.06);
  double t = 0.0;
  for (int i = 0; i < 30; ++i, t += kFrame) {
    system.process({makePercept("p", "ball", 220, {0.2 * t, 0.5, 0.03}, size, t)}, t);
  }
  const double vanished_s = t - kFrame;
  for (int i = 0; i < 18; ++i, t += kFrame) {
    system.process({}, t);
  }
  const Percept back = makePercept("p", "ball", 220, {0.2 * vanished_s + 0.12, 0.5, 0.03}, size, t);
  const std::vector<Candidate> candidates = system.bestCandidates(back, t, 1);
  EXPECT_EQ(candidates.size(), 1u);
  return candidates.empty() ? 0.0 : candidates[0].similarities[2];
}

TEST(AnchoringSystemMotion, AReappearanceIsComparedWithWhereTheAnchorWasGoing) {
  const double without = reappearanceSimilarity(false);
  const double with = reappearanceSimilarity(true);
  EXPECT_NEAR(without, std::exp(-0.12), 1e-9);  // the paper's exp(−L2) to where it vanished
  // Expected 0.2 · 0.5 · (1 − e^(−0.633/0.5)) = 7.2 cm on, so 4.8 cm off: exp(−0.048) = 0.953.
  EXPECT_NEAR(with, std::exp(-(0.12 - 0.1 * (1.0 - std::exp(-kUnseen / 0.5)))), 1e-9);
  EXPECT_GT(with, without);
}

const Eigen::Vector3d kCup(0.09, 0.09, 0.1);

// Two identical cups 20 cm apart close in at 0.2 m/s each for 8 frames; returns the time of the
// next frame, when they touch at x = 0.
double twinsCloseIn(AnchoringSystem& system) {
  double t = 0.0;
  for (int i = 0; i < 8; ++i, t += kFrame) {
    system.process({makePercept("l", "cup", 0, {-0.1 + 0.2 * t, 0.5, 0.05}, kCup, t),
                    makePercept("r", "cup", 0, {0.1 - 0.2 * t, 0.5, 0.05}, kCup, t)},
                   t);
  }
  return t;
}

TEST(AnchoringSystemMotion, TwoTouchingObjectsSegmentedAsOneKeepBothAnchors) {
  AnchoringSystem system = systemWith(true);
  const Eigen::Vector3d& cup = kCup;
  double t = twinsCloseIn(system);
  ASSERT_EQ(system.world().anchors().size(), 2u);
  // Touching: one segment twice as wide, centred between them.
  const double mid = 0.0;
  system.process({makePercept("m", "cup", 0, {mid, 0.5, 0.05}, {0.2, 0.09, 0.1}, t)}, t);
  const Anchor& a = system.world().anchors()[0];
  const Anchor& b = system.world().anchors()[1];
  const Anchor& hidden = a.last_observed_s == t ? b : a;
  const Anchor& holder = a.last_observed_s == t ? a : b;
  ASSERT_TRUE(hidden.merged_with.has_value());
  EXPECT_EQ(*hidden.merged_with, holder.id);
  EXPECT_FALSE(holder.merged_with.has_value());
  t += kFrame;
  // Apart again: each percept goes back to an anchor; no third cup.
  const FrameDecision apart =
      system.process({makePercept("l", "cup", 0, {mid - 0.05, 0.5, 0.05}, cup, t),
                      makePercept("r", "cup", 0, {mid + 0.05, 0.5, 0.05}, cup, t)},
                     t);
  EXPECT_EQ(system.world().anchors().size(), 2u);
  for (const AnchoringEvent& event : apart.events) {
    EXPECT_EQ(event.action, AnchoringAction::kReacquire);
  }
  EXPECT_FALSE(system.world().anchors()[0].merged_with.has_value());
  EXPECT_FALSE(system.world().anchors()[1].merged_with.has_value());
}

TEST(AnchoringSystemMotion, ASegmentOfTwinsTheMatcherRejectsIsNoNewObject) {
  // A strict matcher: the twice-as-large merged segment scores below it for both cups.
  RuleMatcher::Params strict;
  strict.threshold = 0.97;
  AnchoringSystem system(AnchoringSystem::Params{}, std::make_shared<RuleMatcher>(strict));
  const Eigen::Vector3d& cup = kCup;
  double t = twinsCloseIn(system);
  const FrameDecision merged =
      system.process({makePercept("m", "cup", 0, {0.0, 0.5, 0.05}, {0.2, 0.09, 0.1}, t)}, t);
  ASSERT_EQ(merged.events.size(), 1u);
  EXPECT_EQ(merged.events[0].action, AnchoringAction::kReacquire);
  ASSERT_LT(merged.events[0].pair->score, 0.0);  // the matcher alone would have acquired it
  EXPECT_EQ(system.world().anchors().size(), 2u);
  const Anchor* holder = system.world().find(merged.events[0].anchor_id);
  ASSERT_NE(holder, nullptr);
  // The holder keeps its own size to compare with; only the position is the segment's.
  const std::size_t index = static_cast<std::size_t>(holder - system.world().anchors().data());
  EXPECT_NEAR(system.world().features(index).size_m.x(), 0.09, 1e-12);
  EXPECT_NEAR(system.world().features(index).position_m.x(), 0.0, 1e-12);
  const Anchor& other = system.world().anchors()[1 - index];
  ASSERT_TRUE(other.merged_with.has_value());
  EXPECT_EQ(*other.merged_with, holder->id);
  t += kFrame;
  const FrameDecision apart =
      system.process({makePercept("l", "cup", 0, {-0.05, 0.5, 0.05}, cup, t),
                      makePercept("r", "cup", 0, {0.05, 0.5, 0.05}, cup, t)},
                     t);
  for (const AnchoringEvent& event : apart.events) {
    EXPECT_EQ(event.action, AnchoringAction::kReacquire) << event.percept_id;
  }
  EXPECT_EQ(system.world().anchors().size(), 2u);
}

}  // namespace
}  // namespace anchorlab::anchoring
