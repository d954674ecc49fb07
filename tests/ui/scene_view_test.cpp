#include <QLabel>
#include <QOpenGLWidget>
#include <QTest>
#include <gtest/gtest.h>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <anchorlab/ui/anchor_palette.hpp>
#include <anchorlab/ui/scene_view.hpp>

#include "scene_test_support.hpp"

namespace anchorlab::ui {
namespace {

// ui_test_main.cpp runs these on Qt's offscreen platform, which has no OpenGL.
TEST(SceneView, ShowsAnExplainedStandInWithoutOpenGl) {
  EXPECT_FALSE(SceneView::openGlAvailable());
  SceneView view;
  view.resize(400, 300);
  view.show();
  EXPECT_FALSE(view.hasOpenGl());
  auto* standin = view.findChild<QLabel*>(QStringLiteral("scene_standin"));
  ASSERT_NE(standin, nullptr);
  EXPECT_TRUE(standin->isVisible());
  EXPECT_TRUE(standin->text().contains(QStringLiteral("needs OpenGL")));
  EXPECT_TRUE(standin->text().contains(QStringLiteral("'offscreen'")));
  EXPECT_EQ(view.findChild<QOpenGLWidget*>(), nullptr) << "no VTK render window without GL";
}

TEST(SceneView, KeepsTheSceneUpToDateWithoutOpenGl) {
  SceneView view;
  view.resize(400, 300);
  view.show();
  AnchorTrails trails;
  auto snapshot = std::make_shared<const pipeline::Snapshot>(test::handMadeSnapshot());
  trails.add(*snapshot);
  view.showSnapshot(snapshot, trails);
  EXPECT_EQ(view.builder().boxCount(), 3u);
  EXPECT_EQ(view.builder().cloudPointCount(), test::kHandCloudPoints);

  view.setHighlightedAnchor(QStringLiteral("cup-2"));
  EXPECT_NE(view.builder().anchorColorRgb("cup-2"), test::rgbOf(anchorColor("cup-2")));
  SceneBuilder::Options no_cloud;
  no_cloud.show_cloud = false;
  view.setOptions(no_cloud);
  EXPECT_EQ(view.builder().cloudPointCount(), 0u);

  const QImage image = view.grabImage();
  EXPECT_FALSE(image.isNull());
  EXPECT_GE(image.width(), 400);

  view.showSnapshot(nullptr, trails);
  EXPECT_EQ(view.builder().boxCount(), 0u);
  view.resetView();
}

TEST(SceneView, RPutsTheCameraBack) {
  SceneView view;
  view.show();
  AnchorTrails trails;
  view.showSnapshot(std::make_shared<const pipeline::Snapshot>(test::handMadeSnapshot()), trails);
  vtkCamera* camera = view.builder().renderer()->GetActiveCamera();
  const Eigen::Vector3d placed(camera->GetPosition());
  EXPECT_LT(placed.y(), -0.2) << "the first snapshot with a view places the camera in front of "
                                 "the table, towards the sensor (VTK's default is at y = 0)";

  camera->SetPosition(3.0, 3.0, 3.0);
  const pipeline::Snapshot newest = test::handMadeSnapshot(1);
  view.showSnapshot(std::make_shared<const pipeline::Snapshot>(newest), trails);
  EXPECT_EQ(Eigen::Vector3d(camera->GetPosition()), Eigen::Vector3d(3.0, 3.0, 3.0))
      << "later snapshots leave the camera where the user put it";

  QTest::keyClick(&view, Qt::Key_R);
  SceneBuilder reference;
  reference.resetCamera(&newest);
  const Eigen::Vector3d expected(reference.renderer()->GetActiveCamera()->GetPosition());
  EXPECT_LT((Eigen::Vector3d(camera->GetPosition()) - expected).norm(), 1e-9)
      << "R places the camera for the newest snapshot";
}

}  // namespace
}  // namespace anchorlab::ui
