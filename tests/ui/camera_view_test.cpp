#include <memory>

#include <QSignalSpy>
#include <QTest>
#include <gtest/gtest.h>

#include <anchorlab/ui/anchor_palette.hpp>
#include <anchorlab/ui/camera_view.hpp>

#include "pixel_test_support.hpp"
#include "shell_game_support.hpp"

namespace anchorlab::ui {
namespace {

using test::blockUnderCup;
using test::pixelsLike;
using test::rendered;

/// The anchor percept `percept_id` of `snapshot` became.
std::string anchorOf(const pipeline::Snapshot& snapshot, const std::string& percept_id) {
  for (const pipeline::PerceptOutcome& percept : snapshot.percepts) {
    if (percept.percept_id == percept_id) {
      return percept.anchor_id;
    }
  }
  return {};
}

/// Pixels painted in something other than the placeholder's background.
int paintedPixels(const QImage& image) {
  const QColor background = image.pixelColor(0, 0);
  int count = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      count += image.pixelColor(x, y) != background ? 1 : 0;
    }
  }
  return count;
}

TEST(CameraView, ExplainsWhyThereIsNoImage) {
  CameraView view;
  view.resize(420, 240);
  const QImage no_frame = rendered(view);
  EXPECT_GT(paintedPixels(no_frame), 100) << "no placeholder text";

  auto percept_file = std::make_shared<pipeline::Snapshot>();
  percept_file->percepts.push_back({"p0", std::nullopt, "cup-1", {}});
  view.showSnapshot(percept_file);
  const QImage no_images = rendered(view);
  EXPECT_GT(paintedPixels(no_images), 100) << "no placeholder text";
  EXPECT_NE(no_images, no_frame) << "the same text for no frame and for a percept file";
  EXPECT_TRUE(view.anchorAt(QPoint(210, 120)).isEmpty());
}

TEST(CameraView, OutlinesArePaintedInTheirAnchorsColour) {
  const pipeline::Snapshot& snapshot = *blockUnderCup().snapshot;
  CameraView view;
  view.resize(snapshot.view->bgr.cols, snapshot.view->bgr.rows);
  view.showSnapshot(blockUnderCup().snapshot);
  const QImage image = rendered(view);
  ASSERT_EQ(snapshot.view->outlines.size(), snapshot.percepts.size());
  for (const pipeline::PerceptOutline& outline : snapshot.view->outlines) {
    const std::string anchor_id = anchorOf(snapshot, outline.percept_id);
    ASSERT_FALSE(anchor_id.empty()) << outline.percept_id;
    const QColor colour = anchorColor(anchor_id);
    int points = 0;
    int coloured = 0;
    for (const auto& contour : outline.contours) {
      for (const cv::Point& p : contour) {
        ++points;
        coloured += pixelsLike(image, view.imageToWidget(QPointF(p.x, p.y)), 0, colour) > 0;
      }
    }
    ASSERT_GT(points, 3) << anchor_id;
    // Labels may cover a little of an outline, never most of it.
    EXPECT_GT(coloured, points * 6 / 10) << anchor_id << ": " << coloured << " of " << points;
  }
}

TEST(CameraView, TheHighlightedAnchorsOutlineIsThicker) {
  const pipeline::Snapshot& snapshot = *blockUnderCup().snapshot;
  const pipeline::PerceptOutline& outline = snapshot.view->outlines.front();
  const std::string anchor_id = anchorOf(snapshot, outline.percept_id);
  CameraView view;
  view.resize(snapshot.view->bgr.cols, snapshot.view->bgr.rows);
  view.showSnapshot(blockUnderCup().snapshot);
  const QPointF centre = view.imageToWidget(
      QPointF(outline.box.x + outline.box.width / 2.0, outline.box.y + outline.box.height / 2.0));
  const int radius = std::max(outline.box.width, outline.box.height) / 2 + 4;
  const int plain = pixelsLike(rendered(view), centre, radius, anchorColor(anchor_id));
  view.setHighlightedAnchor(QString::fromStdString(anchor_id));
  const int highlighted = pixelsLike(rendered(view), centre, radius, anchorColor(anchor_id));
  // Twice the line width; the label, the same size, dilutes the ratio.
  EXPECT_GT(highlighted, plain * 5 / 4) << plain << " → " << highlighted;
}

// Letterboxed (the widget taller than the image's aspect ratio): the click is mapped back
// through the scaling and the offset.
TEST(CameraView, AClickInsideAnOutlineNamesItsAnchor) {
  const pipeline::Snapshot& snapshot = *blockUnderCup().snapshot;
  CameraView view;
  view.resize(640, 480);
  view.show();
  view.showSnapshot(blockUnderCup().snapshot);
  QSignalSpy clicked(&view, &CameraView::anchorClicked);
  for (const pipeline::PerceptOutline& outline : snapshot.view->outlines) {
    const QPointF centre = view.imageToWidget(
        QPointF(outline.box.x + outline.box.width / 2.0, outline.box.y + outline.box.height / 2.0));
    QTest::mouseClick(&view, Qt::LeftButton, {}, centre.toPoint());
    ASSERT_EQ(clicked.count(), 1) << outline.percept_id;
    EXPECT_EQ(clicked.takeFirst().at(0).toString().toStdString(),
              anchorOf(snapshot, outline.percept_id));
  }
  // The wall in the top-left corner and the black band above the image: nothing.
  QTest::mouseClick(&view, Qt::LeftButton, {}, view.imageToWidget({5, 5}).toPoint());
  QTest::mouseClick(&view, Qt::LeftButton, {}, QPoint(320, 5));
  EXPECT_EQ(clicked.count(), 0);
  EXPECT_TRUE(view.anchorAt(QPoint(320, 5)).isEmpty());
}

TEST(CameraView, TheTrackedBlockIsDrawnWhereItIsBelieved) {
  const test::BlockUnderCup& moment = blockUnderCup();
  const pipeline::AnchorSummary& block = moment.anchor(moment.block_id);
  ASSERT_TRUE(block.belief.has_value());
  cv::Point2d pixel;
  ASSERT_TRUE(pipeline::projectToImage(*moment.snapshot->view, block.belief->mean_m, pixel));

  CameraView view;
  view.resize(moment.snapshot->view->bgr.cols, moment.snapshot->view->bgr.rows);
  view.showSnapshot(moment.snapshot);
  const QPointF believed = view.imageToWidget(QPointF(pixel.x, pixel.y));
  const int with_block = pixelsLike(rendered(view), believed, 15, anchorColor(block.id));
  // The same frame without the block's anchor: its colour near that place is the cup's alone.
  auto without = std::make_shared<pipeline::Snapshot>(*moment.snapshot);
  without->anchors.erase(std::remove_if(without->anchors.begin(), without->anchors.end(),
                                        [&](const auto& a) { return a.id == block.id; }),
                         without->anchors.end());
  view.showSnapshot(without);
  const int without_block = pixelsLike(rendered(view), believed, 15, anchorColor(block.id));
  EXPECT_GT(with_block, without_block + 40) << without_block << " → " << with_block;
}

TEST(CameraView, DepthIsShownAsAColourMapWithNoReturnBlack) {
  const pipeline::FrameView& frame = *blockUnderCup().snapshot->view;
  ASSERT_FALSE(frame.depth_mm.empty());
  CameraView view;
  view.resize(frame.depth_mm.cols, frame.depth_mm.rows);  // one widget pixel per image pixel
  view.showSnapshot(blockUnderCup().snapshot);
  EXPECT_FALSE(view.showDepth());
  const QImage colour = rendered(view);
  view.setShowDepth(true);
  EXPECT_TRUE(view.showDepth());
  const QImage depth = rendered(view);
  EXPECT_NE(colour, depth);

  int holes = 0;
  int black = 0;
  for (int v = 0; v < frame.depth_mm.rows; v += 3) {
    for (int u = 0; u < frame.depth_mm.cols; u += 3) {
      if (frame.depth_mm.at<std::uint16_t>(v, u) == 0) {
        ++holes;
        black += test::colourAt(depth, view.imageToWidget(QPointF(u, v))) == QColor(Qt::black);
      }
    }
  }
  ASSERT_GT(holes, 10) << "the simulated sensor left no hole to check";
  EXPECT_GT(black, holes * 9 / 10) << black << " of " << holes;
  view.setShowDepth(false);
  EXPECT_EQ(rendered(view), colour);
}

}  // namespace
}  // namespace anchorlab::ui
