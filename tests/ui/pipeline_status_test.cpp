#include <gtest/gtest.h>

#include <anchorlab/ui/pipeline_status.hpp>

namespace anchorlab::ui {
namespace {

TEST(PipelineStatus, CountsFramesPerSecondOverTheLastTwoSeconds) {
  PipelineStatus status;
  EXPECT_EQ(status.framesPerSecond(), 0.0);
  // 10 Hz for 5 s: only the last 2 s count.
  for (int i = 0; i <= 50; ++i) {
    status.frameArrived(100LL * i);
  }
  EXPECT_NEAR(status.framesPerSecond(), 10.0, 1e-9);
  // Then 25 Hz for 2 s.
  for (int i = 1; i <= 50; ++i) {
    status.frameArrived(5000 + 40LL * i);
  }
  EXPECT_NEAR(status.framesPerSecond(), 25.0, 1e-9);
  status.clear();
  EXPECT_EQ(status.framesPerSecond(), 0.0);
}

TEST(PipelineStatus, ListsEveryStageTimeInOrder) {
  pipeline::Snapshot snapshot;
  EXPECT_TRUE(PipelineStatus::stageTimesText(snapshot).isEmpty());
  snapshot.stage_ms = {{"render", 4.12}, {"organized", 21.0}, {"anchoring", 0.34}};
  EXPECT_EQ(PipelineStatus::stageTimesText(snapshot),
            QStringLiteral("render 4.1 · organized 21.0 · anchoring 0.3 ms"));
  // A live source that fell behind says how many frames it skipped.
  snapshot.skipped_frames = 12;
  EXPECT_EQ(PipelineStatus::stageTimesText(snapshot),
            QStringLiteral("render 4.1 · organized 21.0 · anchoring 0.3 ms · 12 skipped"));
}

}  // namespace
}  // namespace anchorlab::ui
