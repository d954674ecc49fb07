#include <memory>

#include <gtest/gtest.h>

#include <anchorlab/ui/snapshot_history.hpp>

namespace anchorlab::ui {
namespace {

/// A snapshot of `frame` with a 100 × 100 colour image (30 000 bytes of view), and an event
/// when `with_event`.
SnapshotPtr snapshotOf(std::size_t frame, bool with_event = false) {
  auto snapshot = std::make_shared<pipeline::Snapshot>();
  snapshot->frame = frame;
  snapshot->time_s = 0.1 * static_cast<double>(frame);
  auto view = std::make_shared<pipeline::FrameView>();
  view->bgr = cv::Mat(100, 100, CV_8UC3, cv::Scalar(1, 2, 3));
  snapshot->view = view;
  if (with_event) {
    snapshot->events.emplace_back();
  }
  return snapshot;
}

TEST(SnapshotHistory, FindsKeptFramesAndTheNearestEarlierOne) {
  SnapshotHistory history;
  for (std::size_t frame : {0, 1, 2, 5}) {
    history.add(snapshotOf(frame));
  }
  EXPECT_EQ(history.size(), 4u);
  EXPECT_EQ(history.firstFrame(), 0u);
  EXPECT_EQ(history.lastFrame(), 5u);
  ASSERT_NE(history.find(2), nullptr);
  EXPECT_EQ(history.find(2)->frame, 2u);
  EXPECT_EQ(history.find(3), nullptr);
  ASSERT_NE(history.atOrBefore(4), nullptr);
  EXPECT_EQ(history.atOrBefore(4)->frame, 2u);
  EXPECT_EQ(history.atOrBefore(99)->frame, 5u);
}

TEST(SnapshotHistory, KeepsAtMostMaxFramesDroppingTheOldest) {
  SnapshotHistory history(3);
  for (std::size_t frame = 0; frame < 10; ++frame) {
    history.add(snapshotOf(frame));
  }
  EXPECT_EQ(history.size(), 3u);
  EXPECT_EQ(history.firstFrame(), 7u);
  EXPECT_EQ(history.find(6), nullptr);
  EXPECT_EQ(history.atOrBefore(6), nullptr);
  EXPECT_EQ(history.viewBytes(), 3u * 30000u);
}

TEST(SnapshotHistory, OverTheViewBudgetOldFramesLoseTheirImagesEventFramesLast) {
  // Room for three views and what the rest of 14 small snapshots takes: of ten frames, the two
  // with events and the newest keep theirs.
  constexpr std::size_t kBudget = 3 * 30000 + 10000;
  SnapshotHistory history(100, kBudget);
  for (std::size_t frame = 0; frame < 10; ++frame) {
    history.add(snapshotOf(frame, frame == 2 || frame == 6));
  }
  EXPECT_EQ(history.size(), 10u);
  EXPECT_LE(history.bytes(), kBudget);
  EXPECT_NE(history.find(2)->view, nullptr);
  EXPECT_NE(history.find(6)->view, nullptr);
  EXPECT_NE(history.find(9)->view, nullptr);
  EXPECT_EQ(history.find(5)->view, nullptr);
  // Frames without views keep everything else.
  EXPECT_EQ(history.find(5)->frame, 5u);
  EXPECT_DOUBLE_EQ(history.find(5)->time_s, 0.5);

  // Once event frames exceed the budget too, the oldest of them go.
  for (std::size_t frame = 10; frame < 14; ++frame) {
    history.add(snapshotOf(frame, true));
  }
  EXPECT_LE(history.bytes(), kBudget);
  EXPECT_EQ(history.find(2)->view, nullptr);
  EXPECT_NE(history.find(13)->view, nullptr);
}

TEST(SnapshotHistory, OldBeliefsLoseTheirParticlesWithinTheBudgetAndKeepTheirMeans) {
  // Found by the soak: without images, snapshots of dozens of hidden anchors with 300 particles
  // each still grew the history by 600 KB a frame.
  SnapshotHistory history(1000, 200000);
  for (std::size_t frame = 0; frame < 50; ++frame) {
    auto snapshot = std::make_shared<pipeline::Snapshot>();
    snapshot->frame = frame;
    pipeline::AnchorSummary block;
    block.id = "block-1";
    anchoring::TrackBelief belief;
    belief.mean_m = Eigen::Vector3d(0.1, 0.2, 0.0);
    belief.particles.resize(1000);  // 32 KB or more
    block.belief = belief;
    snapshot->anchors.push_back(block);
    history.add(snapshot);
  }
  EXPECT_EQ(history.size(), 50u);
  EXPECT_LE(history.bytes(), 200000u);
  EXPECT_EQ(history.find(49)->anchors[0].belief->particles.size(), 1000u);  // the newest keeps them
  const auto& old = history.find(0)->anchors[0].belief;
  ASSERT_TRUE(old.has_value());
  EXPECT_TRUE(old->particles.empty());
  EXPECT_DOUBLE_EQ(old->mean_m.y(), 0.2);
}

TEST(SnapshotHistory, PastTheBudgetWithoutViewsTheOldestFramesGo) {
  // Found by the soak: 74 anchors of the world model in every snapshot are 30 KB a frame, so a
  // history bounded only by its frame count grew for 20 000 frames after its views were gone.
  auto heavy = [](std::size_t frame) {
    auto snapshot = std::make_shared<pipeline::Snapshot>();
    snapshot->frame = frame;
    snapshot->anchors.resize(100);
    return snapshot;
  };
  const std::size_t each = SnapshotHistory::restBytesOf(*heavy(0));
  EXPECT_GT(each, 100 * sizeof(pipeline::AnchorSummary) - 1);
  SnapshotHistory history(1000, 10 * each);
  for (std::size_t frame = 0; frame < 50; ++frame) {
    history.add(heavy(frame));
    EXPECT_LE(history.bytes(), 10 * each);
  }
  EXPECT_EQ(history.size(), 10u);
  EXPECT_EQ(history.firstFrame(), 40u);
  EXPECT_EQ(history.lastFrame(), 49u);
  // One snapshot larger than the whole budget is still kept: the window shows the newest.
  SnapshotHistory tiny(1000, each / 2);
  tiny.add(heavy(0));
  tiny.add(heavy(1));
  EXPECT_EQ(tiny.size(), 1u);
  EXPECT_EQ(tiny.lastFrame(), 1u);
}

TEST(SnapshotHistory, AnEarlierFrameStartsOver) {
  SnapshotHistory history;
  for (std::size_t frame = 0; frame < 5; ++frame) {
    history.add(snapshotOf(frame));
  }
  const SnapshotPtr again = snapshotOf(4);  // the newest frame re-decided
  history.add(again);
  EXPECT_EQ(history.size(), 5u);
  EXPECT_EQ(history.find(4), again);
  EXPECT_EQ(history.viewBytes(), 5u * 30000u);
  history.add(snapshotOf(0));  // a restart
  EXPECT_EQ(history.size(), 1u);
  EXPECT_EQ(history.viewBytes(), 30000u);
  history.add(nullptr);
  EXPECT_EQ(history.size(), 1u);
}

}  // namespace
}  // namespace anchorlab::ui
