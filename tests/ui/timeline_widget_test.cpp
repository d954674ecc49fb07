#include <set>
#include <vector>

#include <QApplication>
#include <QElapsedTimer>
#include <QHelpEvent>
#include <QTest>
#include <QToolTip>
#include <gtest/gtest.h>

#include <anchorlab/ui/timeline_widget.hpp>

#include "pixel_test_support.hpp"

namespace anchorlab::ui {
namespace {

using anchoring::AnchoringAction;

anchoring::AnchoringEvent event(std::size_t frame, AnchoringAction action,
                                const std::string& anchor_id, double score = -1.0) {
  anchoring::AnchoringEvent e;
  e.frame = frame;
  e.time_s = static_cast<double>(frame) / 10.0;
  e.action = action;
  e.anchor_id = anchor_id;
  if (score >= 0.0) {
    e.pair = anchoring::Candidate{anchor_id, {}, score};
  }
  return e;
}

/// A 100-frame run, processed to frame 99, with markers at 10, 40 and 70.
struct TimelineFixture {
  TimelineFixture() {
    timeline.resize(640, timeline.sizeHint().height());
    timeline.show();
    timeline.setFrameCount(100);
    timeline.setHeadFrame(99);
    timeline.addEvents({event(70, AnchoringAction::kTrack, "block-1"),
                        event(10, AnchoringAction::kAcquire, "cup-1", 0.12),
                        event(40, AnchoringAction::kReacquire, "block-1", 0.82),
                        event(10, AnchoringAction::kAcquire, "block-1")});
    QObject::connect(&timeline, &TimelineWidget::frameRequested,
                     [this](std::size_t frame) { requested.push_back(frame); });
  }

  void clickAt(int x) { QTest::mouseClick(&timeline, Qt::LeftButton, {}, QPoint(x, 20)); }

  TimelineWidget timeline;
  std::vector<std::size_t> requested;
};

TEST(TimelineWidget, ListsOneMarkerPerFrameWithEvents) {
  TimelineFixture f;
  EXPECT_EQ(f.timeline.markerFrames(), (std::vector<std::size_t>{10, 40, 70}));
  f.timeline.addEvents({event(5, AnchoringAction::kAcquire, "ball-1")});
  EXPECT_EQ(f.timeline.markerFrames(), (std::vector<std::size_t>{5, 10, 40, 70}));
  f.timeline.clear();
  EXPECT_TRUE(f.timeline.markerFrames().empty());
}

TEST(TimelineWidget, FramesAndColumnsMapBothWays) {
  TimelineFixture f;
  EXPECT_LT(f.timeline.xForFrame(0), f.timeline.xForFrame(99));
  EXPECT_LE(f.timeline.xForFrame(99), f.timeline.width());
  for (std::size_t frame = 0; frame < 100; ++frame) {
    EXPECT_EQ(f.timeline.frameAt(f.timeline.xForFrame(frame)), frame);
  }
  EXPECT_EQ(f.timeline.frameAt(-50), 0u);
  EXPECT_EQ(f.timeline.frameAt(5000), 99u);
}

TEST(TimelineWidget, AClickNearAMarkerAsksForItsFrame) {
  TimelineFixture f;
  f.clickAt(f.timeline.xForFrame(40) + 4);
  f.clickAt(f.timeline.xForFrame(10) - 3);
  // Far from any marker: the frame under the mouse.
  const int x = (f.timeline.xForFrame(50) + f.timeline.xForFrame(60)) / 2;
  f.clickAt(x);
  EXPECT_EQ(f.requested, (std::vector<std::size_t>{40, 10, f.timeline.frameAt(x)}));
  EXPECT_NE(f.requested.back(), 40u);
}

TEST(TimelineWidget, OnlyAvailableFramesCanBeChosen) {
  TimelineFixture f;
  f.timeline.setAvailableFrames(20, 60);
  f.clickAt(f.timeline.xForFrame(5));
  f.clickAt(f.timeline.xForFrame(95));
  f.clickAt(f.timeline.xForFrame(10));  // on a marker no longer kept: not snapped to
  f.clickAt(f.timeline.xForFrame(30));
  EXPECT_EQ(f.requested, (std::vector<std::size_t>{20, 60, 20, 30}));
}

TEST(TimelineWidget, AClickBeyondTheHeadAsksToSeekAhead) {
  TimelineFixture f;
  f.timeline.setHeadFrame(50);
  std::vector<std::size_t> ahead;
  QObject::connect(&f.timeline, &TimelineWidget::aheadRequested,
                   [&](std::size_t frame) { ahead.push_back(frame); });
  f.clickAt(f.timeline.xForFrame(80));
  EXPECT_TRUE(f.requested.empty());
  EXPECT_EQ(ahead, (std::vector<std::size_t>{80}));
  // Without a frame count (a live source) there is nothing ahead to seek to.
  f.timeline.setFrameCount(0);
  f.clickAt(f.timeline.xForFrame(50) + 40);
  EXPECT_EQ(ahead.size(), 1u);
}

TEST(TimelineWidget, WithoutAFrameCountTheAxisGrowsWithTheHead) {
  TimelineFixture f;
  f.timeline.setFrameCount(0);
  f.timeline.setHeadFrame(100);
  const int right = f.timeline.xForFrame(100);
  const int middle = f.timeline.xForFrame(50);
  f.timeline.setHeadFrame(200);
  EXPECT_EQ(f.timeline.xForFrame(200), right);
  EXPECT_NEAR(f.timeline.xForFrame(100), middle, 1);
  EXPECT_LT(f.timeline.xForFrame(50), middle);
}

TEST(TimelineWidget, DraggingAsksForEachNewFrameOnce) {
  TimelineFixture f;
  QTest::mousePress(&f.timeline, Qt::LeftButton, {}, QPoint(f.timeline.xForFrame(20), 20));
  for (const std::size_t frame : {21, 21, 22}) {
    const QPoint pos(f.timeline.xForFrame(frame), 20);
    QMouseEvent move(QEvent::MouseMove, pos, f.timeline.mapToGlobal(pos), Qt::NoButton,
                     Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(&f.timeline, &move);
  }
  EXPECT_EQ(f.requested, (std::vector<std::size_t>{20, 21, 22}));
}

TEST(TimelineWidget, EachActionHasItsOwnColour) {
  TimelineFixture f;
  const QImage image = test::rendered(f.timeline);
  // The colours of a marker's column that the strip shows nowhere without markers.
  const auto markerColours = [&](std::size_t frame) {
    std::set<QRgb> colours;
    const int empty_x = f.timeline.xForFrame(85);
    for (int y = 0; y < image.height(); ++y) {
      const QRgb pixel = image.pixel(f.timeline.xForFrame(frame), y);
      if (pixel != image.pixel(empty_x, y)) {
        colours.insert(pixel);
      }
    }
    return colours;
  };
  const std::set<QRgb> acquire = markerColours(10);
  const std::set<QRgb> reacquire = markerColours(40);
  const std::set<QRgb> track = markerColours(70);
  ASSERT_FALSE(acquire.empty());
  ASSERT_FALSE(reacquire.empty());
  ASSERT_FALSE(track.empty());
  EXPECT_NE(acquire, reacquire);
  EXPECT_NE(reacquire, track);
  EXPECT_NE(acquire, track);
}

TEST(TimelineWidget, AMarkersTooltipListsItsEvents) {
  TimelineFixture f;
  const QPoint pos(f.timeline.xForFrame(40) + 2, 20);
  QHelpEvent help(QEvent::ToolTip, pos, f.timeline.mapToGlobal(pos));
  QApplication::sendEvent(&f.timeline, &help);
  EXPECT_TRUE(QToolTip::text().contains("4.0 s re-acquire block-1 (score 0.82)"))
      << QToolTip::text().toStdString();
  QToolTip::hideText();
}

TEST(TimelineWidget, ThousandsOfEventsPaintQuickly) {
  TimelineWidget timeline;
  timeline.resize(800, timeline.sizeHint().height());
  timeline.setFrameCount(30000);
  timeline.setHeadFrame(29999);
  std::vector<anchoring::AnchoringEvent> events;
  for (std::size_t i = 0; i < 20000; ++i) {
    events.push_back(event(i * 3 / 2, static_cast<AnchoringAction>(i % 3), "cup-1", 0.5));
  }
  timeline.addEvents(events);
  EXPECT_EQ(timeline.markerFrames().size(), 20000u);
  QElapsedTimer timer;
  timer.start();
  for (int i = 0; i < 10; ++i) {
    timeline.setCurrentFrame(static_cast<std::size_t>(i) * 1000);
    (void)timeline.grab();
  }
  // Generous: a per-event drawing would take seconds; bucketing takes milliseconds.
  EXPECT_LT(timer.elapsed(), 500);
}

}  // namespace
}  // namespace anchorlab::ui
