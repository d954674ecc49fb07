#include <cstdlib>

#include <QColor>
#include <QImage>
#include <QTest>
#include <gtest/gtest.h>

#include <anchorlab/pipeline/ddc_reasoner.hpp>
#include <anchorlab/ui/anchor_palette.hpp>
#include <anchorlab/ui/scene_view.hpp>

#include "scene_test_support.hpp"

namespace anchorlab::ui {
namespace {

/// Pixels of `image` within `tolerance` of `color` in every channel.
int pixelsNear(const QImage& image, const QColor& color, int tolerance) {
  int count = 0;
  for (int y = 0; y < image.height(); ++y) {
    const auto* row = reinterpret_cast<const QRgb*>(image.constScanLine(y));
    for (int x = 0; x < image.width(); ++x) {
      if (std::abs(qRed(row[x]) - color.red()) <= tolerance &&
          std::abs(qGreen(row[x]) - color.green()) <= tolerance &&
          std::abs(qBlue(row[x]) - color.blue()) <= tolerance) {
        ++count;
      }
    }
  }
  return count;
}

// Needs a display with OpenGL 3.2 (CTest label "gl"); set ANCHORLAB_SCENE_IMAGE=FILE.png to keep
// the rendered frame.
TEST(SceneViewGl, RendersTheShellGameCloudBoxesAndParticles) {
  if (!SceneView::openGlAvailable()) {
    GTEST_SKIP() << "no OpenGL on this display";
  }
  AnchorTrails trails;
  pipeline::DdcReasoner::Params reasoning;
  reasoning.filter.particles = 200;
  // 3.5 s in: the block has been under cup-b for a second, so it is tracked with particles.
  const std::vector<SnapshotPtr> snapshots =
      test::playShellGame(105, trails, std::make_shared<pipeline::DdcReasoner>(reasoning));
  const SnapshotPtr& last = snapshots.back();

  SceneView view;
  view.resize(960, 600);
  view.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
  ASSERT_TRUE(view.hasOpenGl());
  view.showSnapshot(last, trails);
  const QImage image = view.grabImage().convertToFormat(QImage::Format_RGB32);
  if (const char* path = std::getenv("ANCHORLAB_SCENE_IMAGE")) {
    image.save(QString::fromLocal8Bit(path));
  }
  ASSERT_FALSE(image.isNull());
  EXPECT_GE(image.width(), 900);

  const int background = pixelsNear(image, image.pixelColor(0, 0), 2);
  EXPECT_LT(background, image.width() * image.height() * 9 / 10) << "mostly blank";

  int tracked_with_particles = 0;
  for (const pipeline::AnchorSummary& anchor : last->anchors) {
    const int pixels = pixelsNear(image, anchorColor(anchor.id), 10);
    if (anchor.state == anchoring::AnchorState::kObserved) {
      EXPECT_GT(pixels, 30) << anchor.id << "'s box is not on screen";
    } else if (anchor.state == anchoring::AnchorState::kTracked) {
      ++tracked_with_particles;
      EXPECT_GT(pixels, 20) << anchor.id << "'s particles are not on screen";
    }
  }
  EXPECT_GE(tracked_with_particles, 1) << "the hidden block should be tracked";
}

}  // namespace
}  // namespace anchorlab::ui
