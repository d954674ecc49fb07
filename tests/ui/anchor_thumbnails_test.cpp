#include <memory>

#include <gtest/gtest.h>

#include <anchorlab/ui/anchor_thumbnails.hpp>

namespace anchorlab::ui {
namespace {

// A frame with images in which `anchor_ids` are observed, each percept a 20 x 20 square of its
// own colour.
SnapshotPtr frameShowing(std::size_t frame, const std::vector<std::string>& anchor_ids) {
  auto view = std::make_shared<pipeline::FrameView>();
  view->bgr = cv::Mat(120, 160, CV_8UC3, cv::Scalar(40, 40, 40));
  auto snapshot = std::make_shared<pipeline::Snapshot>();
  snapshot->frame = frame;
  for (std::size_t i = 0; i < anchor_ids.size(); ++i) {
    const std::string percept_id = "p" + std::to_string(frame) + "-" + std::to_string(i);
    pipeline::PerceptOutline outline;
    outline.percept_id = percept_id;
    outline.box = cv::Rect(10 + 30 * static_cast<int>(i), 50, 20, 20);
    view->bgr(outline.box).setTo(cv::Scalar(0, 0, 200));
    view->outlines.push_back(outline);
    pipeline::PerceptOutcome outcome;
    outcome.percept_id = percept_id;
    outcome.anchor_id = anchor_ids[i];
    snapshot->percepts.push_back(outcome);
  }
  snapshot->view = view;
  return snapshot;
}

// Found by the soak: every anchor ever made kept the snapshot that last showed it, images and
// all. Once an anchor is out of sight its picture is cut and the frame let go, and its
// thumbnail is still there.
TEST(AnchorThumbnails, AFrameIsLetGoOnceNoAnchorItShowsIsStillObserved) {
  AnchorThumbnails thumbnails;
  SnapshotPtr first = frameShowing(1, {"cup-1", "ball-1"});
  const std::weak_ptr<const pipeline::Snapshot> first_alive = first;
  thumbnails.add(first);
  first.reset();
  EXPECT_EQ(thumbnails.heldSnapshots(), 1u);
  EXPECT_FALSE(first_alive.expired()) << "cup-1 and ball-1 are observed in it";

  // ball-1 goes on; cup-1 is not observed any more.
  thumbnails.add(frameShowing(2, {"ball-1"}));
  EXPECT_TRUE(first_alive.expired()) << "the first frame is held for nobody observed now";
  EXPECT_EQ(thumbnails.heldSnapshots(), 1u);
  const QImage cup = thumbnails.thumbnail("cup-1");
  ASSERT_FALSE(cup.isNull()) << "cup-1's picture was cut before its frame went";
  EXPECT_EQ(cup.width(), AnchorThumbnails::kSize);
  EXPECT_EQ(QColor(cup.pixel(cup.width() / 2, cup.height() / 2)), QColor(200, 0, 0));
  EXPECT_FALSE(thumbnails.thumbnail("ball-1").isNull());

  // A hundred anchors made one per frame, each seen once: still only the newest frame held.
  for (std::size_t frame = 3; frame < 103; ++frame) {
    thumbnails.add(frameShowing(frame, {"phantom-" + std::to_string(frame)}));
  }
  EXPECT_EQ(thumbnails.heldSnapshots(), 1u);
  EXPECT_FALSE(thumbnails.thumbnail("phantom-3").isNull());
  EXPECT_TRUE(thumbnails.thumbnail("never-seen").isNull());

  // A frame without images changes nothing; clear() forgets everything.
  thumbnails.add(std::make_shared<pipeline::Snapshot>());
  EXPECT_EQ(thumbnails.heldSnapshots(), 1u);
  thumbnails.clear();
  EXPECT_EQ(thumbnails.heldSnapshots(), 0u);
  EXPECT_TRUE(thumbnails.thumbnail("cup-1").isNull());
}

}  // namespace
}  // namespace anchorlab::ui
