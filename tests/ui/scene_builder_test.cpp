#include <algorithm>
#include <map>

#include <QColor>
#include <gtest/gtest.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCamera.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>

#include <anchorlab/ui/anchor_palette.hpp>
#include <anchorlab/ui/scene_builder.hpp>

#include "scene_test_support.hpp"

namespace anchorlab::ui {
namespace {

using test::handMadeSnapshot;
using test::rgbOf;

/// A builder showing frame 4 of the hand-made snapshot, with trails over frames 0..4.
struct BuiltScene {
  BuiltScene() {
    for (std::size_t frame = 0; frame <= 4; ++frame) {
      snapshot = handMadeSnapshot(frame);
      trails.add(snapshot);
    }
    builder.update(snapshot, trails);
  }

  pipeline::Snapshot snapshot;
  AnchorTrails trails;
  SceneBuilder builder;
};

int propCount(const SceneBuilder& builder) {
  return builder.renderer()->GetViewProps()->GetNumberOfItems();
}

/// Where the label `text` is anchored, target frame, metres.
Eigen::Vector3d labelPosition(const SceneBuilder& builder, const std::string& text) {
  vtkPropCollection* props = builder.renderer()->GetViewProps();
  props->InitTraversal();
  while (vtkProp* prop = props->GetNextProp()) {
    auto* label = vtkBillboardTextActor3D::SafeDownCast(prop);
    if (label && text == label->GetInput()) {
      return Eigen::Vector3d(label->GetPosition());
    }
  }
  return Eigen::Vector3d::Constant(-1.0);
}

/// The screen offset (pixels up) of each label in the renderer, by text.
std::map<std::string, int> labelOffsets(const SceneBuilder& builder) {
  std::map<std::string, int> offsets;
  vtkPropCollection* props = builder.renderer()->GetViewProps();
  props->InitTraversal();
  while (vtkProp* prop = props->GetNextProp()) {
    if (auto* label = vtkBillboardTextActor3D::SafeDownCast(prop)) {
      offsets[label->GetInput()] = label->GetDisplayOffset()[1];
    }
  }
  return offsets;
}

TEST(SceneBuilder, ShowsTheCloudParticlesAndABoxAndLabelPerAnchorNotLost) {
  BuiltScene scene;
  EXPECT_EQ(scene.builder.cloudPointCount(), test::kHandCloudPoints);
  EXPECT_EQ(scene.builder.particlePointCount("block-1"), test::kHandParticles);
  EXPECT_EQ(scene.builder.particlePointCount("cup-1"), 0u) << "observed: no particles";
  EXPECT_EQ(scene.builder.particlePointCount("ball-1"), 0u) << "lost: not drawn";
  EXPECT_EQ(scene.builder.boxCount(), 3u);
  EXPECT_EQ(scene.builder.labelTexts(), (std::vector<std::string>{"block-1", "cup-1", "cup-2"}));
}

TEST(SceneBuilder, ColoursEachAnchorWithItsPaletteColour) {
  BuiltScene scene;
  for (const std::string id : {"cup-1", "cup-2", "block-1"}) {
    const auto expected = rgbOf(anchorColor(id));
    const auto actual = scene.builder.anchorColorRgb(id);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(actual[c], expected[c], 1e-6) << id << " channel " << c;
    }
  }
  EXPECT_EQ(scene.builder.anchorColorRgb("ball-1"), (std::array<double, 3>{-1.0, -1.0, -1.0}));
}

TEST(SceneBuilder, DrawsEachAnchorsTrail) {
  BuiltScene scene;
  EXPECT_EQ(scene.builder.trailPointCount("cup-1"), 5u);
  EXPECT_EQ(scene.builder.trailPointCount("block-1"), 5u);
  EXPECT_EQ(scene.builder.trailPointCount("ball-1"), 0u);
  EXPECT_EQ(scene.builder.trailPointCount("nobody"), 0u);
}

TEST(SceneBuilder, OptionsHideAndShowLayersAtOnce) {
  BuiltScene scene;
  SceneBuilder::Options options;
  options.show_cloud = false;
  options.show_particles = false;
  options.show_trails = false;
  scene.builder.setOptions(options);
  EXPECT_FALSE(scene.builder.options().show_cloud);
  EXPECT_EQ(scene.builder.cloudPointCount(), 0u);
  EXPECT_EQ(scene.builder.particlePointCount("block-1"), 0u);
  EXPECT_EQ(scene.builder.trailPointCount("cup-1"), 0u);
  EXPECT_EQ(scene.builder.boxCount(), 3u) << "boxes are always drawn";

  scene.builder.update(scene.snapshot, scene.trails);
  EXPECT_EQ(scene.builder.cloudPointCount(), 0u) << "options hold across updates";

  scene.builder.setOptions({});
  EXPECT_EQ(scene.builder.cloudPointCount(), test::kHandCloudPoints);
  EXPECT_EQ(scene.builder.particlePointCount("block-1"), test::kHandParticles);
  EXPECT_EQ(scene.builder.trailPointCount("cup-1"), 5u);
}

TEST(SceneBuilder, HighlightBrightensOneBoxUntilCleared) {
  BuiltScene scene;
  scene.builder.setHighlightedAnchor("cup-1");
  const auto lit = scene.builder.anchorColorRgb("cup-1");
  const QColor lit_color = QColor::fromRgbF(lit[0], lit[1], lit[2]);
  EXPECT_GT(lit_color.lightness(), anchorColor("cup-1").lightness());
  EXPECT_EQ(scene.builder.anchorColorRgb("cup-2"), rgbOf(anchorColor("cup-2")));

  scene.builder.update(scene.snapshot, scene.trails);
  EXPECT_EQ(scene.builder.anchorColorRgb("cup-1"), lit) << "the highlight holds across updates";

  scene.builder.setHighlightedAnchor("");
  EXPECT_EQ(scene.builder.anchorColorRgb("cup-1"), rgbOf(anchorColor("cup-1")));
}

TEST(SceneBuilder, ReusesActorsAndRemovesThoseOfAnchorsGoneOrLost) {
  BuiltScene scene;
  const int props = propCount(scene.builder);
  scene.builder.update(scene.snapshot, scene.trails);
  EXPECT_EQ(propCount(scene.builder), props) << "the same anchors: no new actors";

  pipeline::Snapshot fewer = scene.snapshot;
  fewer.anchors.erase(fewer.anchors.begin() + 1);          // cup-2 gone
  fewer.anchors[1].state = anchoring::AnchorState::kLost;  // block-1 lost
  scene.builder.update(fewer, scene.trails);
  EXPECT_EQ(scene.builder.boxCount(), 1u);
  EXPECT_EQ(scene.builder.labelTexts(), std::vector<std::string>{"cup-1"});
  EXPECT_EQ(scene.builder.particlePointCount("block-1"), 0u);
  // Box, label, particles and trail: four props per anchor.
  EXPECT_EQ(propCount(scene.builder), props - 2 * 4);

  scene.builder.update(pipeline::Snapshot{}, AnchorTrails{});
  EXPECT_EQ(scene.builder.boxCount(), 0u);
  EXPECT_EQ(scene.builder.cloudPointCount(), 0u);
  EXPECT_EQ(propCount(scene.builder), props - 3 * 4);
}

TEST(SceneBuilder, StacksTheLabelOfAnAnchorHiddenUnderAnother) {
  BuiltScene scene;
  pipeline::Snapshot covered = scene.snapshot;
  covered.anchors[2].position_m = covered.anchors[1].position_m;  // block-1 under cup-2
  covered.anchors[2].size_m = covered.anchors[1].size_m;
  scene.builder.update(covered, scene.trails);
  const auto offsets = labelOffsets(scene.builder);
  ASSERT_EQ(offsets.size(), 3u);
  EXPECT_EQ(offsets.at("cup-1"), 0);
  EXPECT_EQ(offsets.at("cup-2"), 0) << "observed labels keep their place";
  EXPECT_GT(offsets.at("block-1"), 10) << "the tracked one moves up a row";
  EXPECT_EQ(labelPosition(scene.builder, "block-1"), labelPosition(scene.builder, "cup-2"))
      << "over the cup, not inside it";
}

TEST(SceneBuilder, ShowsNoCloudWithoutAView) {
  BuiltScene scene;
  pipeline::Snapshot no_view = scene.snapshot;
  no_view.view = nullptr;
  scene.builder.update(no_view, scene.trails);
  EXPECT_EQ(scene.builder.cloudPointCount(), 0u);
  EXPECT_EQ(scene.builder.boxCount(), 3u);
}

TEST(SceneBuilder, ResetCameraLooksAtTheAnchorsFromTheSensorOrFromFrontAndAbove) {
  BuiltScene scene;
  vtkCamera* camera = scene.builder.renderer()->GetActiveCamera();
  scene.builder.resetCamera(&scene.snapshot);
  const Eigen::Vector3d sensor = test::shellGameCameraToWorld().translation();
  const Eigen::Vector3d position(camera->GetPosition());
  const Eigen::Vector3d focal(camera->GetFocalPoint());
  Eigen::Vector3d anchors_mean = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    anchors_mean += scene.snapshot.anchors[i].position_m / 3.0;
  }
  EXPECT_LT((focal - anchors_mean).norm(), 1e-9) << "looks at the anchors not lost";
  EXPECT_GT((position - focal).normalized().dot((sensor - focal).normalized()), 1.0 - 1e-9)
      << "from the sensor's direction";
  EXPECT_LT((position - focal).norm(), (sensor - focal).norm()) << "nearer than the sensor";
  EXPECT_GT(Eigen::Vector3d(camera->GetViewUp()).z(), 0.5) << "z is up";

  pipeline::Snapshot no_view = scene.snapshot;
  no_view.view = nullptr;
  scene.builder.resetCamera(&no_view);
  const Eigen::Vector3d default_position(camera->GetPosition());
  const Eigen::Vector3d default_focal(camera->GetFocalPoint());
  EXPECT_LT(default_position.y(), default_focal.y()) << "in front";
  EXPECT_GT(default_position.z(), default_focal.z()) << "above";

  scene.builder.resetCamera(nullptr);
  EXPECT_LT((Eigen::Vector3d(camera->GetFocalPoint())).norm(), 1e-9) << "the origin";
}

TEST(SceneBuilder, ShowsEveryCloudPointOfTheShellGame) {
  AnchorTrails trails;
  const std::vector<SnapshotPtr> snapshots = test::playShellGame(30, trails);
  ASSERT_EQ(snapshots.size(), 30u);
  SceneBuilder builder;
  for (const SnapshotPtr& snapshot : snapshots) {
    builder.update(*snapshot, trails);
    ASSERT_NE(snapshot->view, nullptr);
    EXPECT_GT(snapshot->view->cloud_points.size(), 1000u);
    EXPECT_EQ(builder.cloudPointCount(), snapshot->view->cloud_points.size());
    const auto shown =
        std::count_if(snapshot->anchors.begin(), snapshot->anchors.end(),
                      [](const auto& a) { return a.state != anchoring::AnchorState::kLost; });
    EXPECT_EQ(builder.boxCount(), static_cast<std::size_t>(shown));
  }
  const pipeline::Snapshot& last = *snapshots.back();
  EXPECT_EQ(builder.boxCount(), 4u) << "three cups and the block, all in view before 1 s";
  EXPECT_EQ(builder.labelTexts().size(), 4u);
  for (const pipeline::AnchorSummary& anchor : last.anchors) {
    EXPECT_EQ(builder.anchorColorRgb(anchor.id), rgbOf(anchorColor(anchor.id)));
    EXPECT_EQ(builder.trailPointCount(anchor.id), trails.trail(anchor.id).size());
  }
}

}  // namespace
}  // namespace anchorlab::ui
