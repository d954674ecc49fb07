#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include <QColor>

#include <anchorlab/anchoring/anchoring_system.hpp>
#include <anchorlab/anchoring/rule_matcher.hpp>
#include <anchorlab/pipeline/frame_view.hpp>
#include <anchorlab/pipeline/reasoner.hpp>
#include <anchorlab/pipeline/replay_runner.hpp>
#include <anchorlab/pipeline/scenario_source.hpp>
#include <anchorlab/pipeline/snapshot.hpp>
#include <anchorlab/sim/builtin_scenarios.hpp>
#include <anchorlab/sim/camera.hpp>
#include <anchorlab/ui/anchor_trails.hpp>
#include <anchorlab/ui/snapshot_types.hpp>

namespace anchorlab::ui::test {

inline constexpr std::size_t kHandCloudPoints = 1000;
inline constexpr std::size_t kHandParticles = 50;

inline std::array<double, 3> rgbOf(const QColor& color) {
  return {color.redF(), color.greenF(), color.blueF()};
}

inline pipeline::AnchorSummary anchorAt(const std::string& id, anchoring::AnchorState state,
                                        const Eigen::Vector3d& position_m) {
  pipeline::AnchorSummary anchor;
  anchor.id = id;
  anchor.class_label = id.substr(0, id.find('-'));
  anchor.state = state;
  anchor.position_m = position_m;
  anchor.size_m = {0.09, 0.09, 0.10};
  return anchor;
}

/// The shell game's camera (sim::CameraPose's default: in front of the table, above it).
inline Eigen::Isometry3d shellGameCameraToWorld() {
  return sim::CameraPose{}.worldToCamera().inverse();
}

/// A frame view with `kHandCloudPoints` points on a 10 × 100 grid over the table top, a
/// 0.8 m × 0.6 m table around the origin and the shell game's camera.
inline std::shared_ptr<const pipeline::FrameView> handMadeView() {
  auto view = std::make_shared<pipeline::FrameView>();
  view->target_frame = "world";
  view->camera_to_target = shellGameCameraToWorld();
  view->intrinsics = {960, 540, 540.686, 540.686, 479.75, 269.75};
  for (std::size_t i = 0; i < kHandCloudPoints; ++i) {
    view->cloud_points.emplace_back(-0.4f + 0.008f * static_cast<float>(i % 100),
                                    -0.3f + 0.06f * static_cast<float>(i / 100), 0.0f);
    view->cloud_rgb.push_back({200, 180, 150});
  }
  view->table_xy = {{-0.4, -0.3}, {0.4, -0.3}, {0.4, 0.3}, {-0.4, 0.3}};
  return view;
}

/// Two observed cups, a tracked block with `kHandParticles` particles around (0, 0.15, 0.02),
/// a lost ball, and handMadeView(); `frame` sets the frame number (for trails).
inline pipeline::Snapshot handMadeSnapshot(std::size_t frame = 0) {
  using anchoring::AnchorState;
  pipeline::Snapshot snapshot;
  snapshot.frame = frame;
  snapshot.time_s = 0.1 * static_cast<double>(frame);
  const double step = 0.01 * static_cast<double>(frame);
  snapshot.anchors.push_back(anchorAt("cup-1", AnchorState::kObserved, {-0.15 + step, 0.15, 0.05}));
  snapshot.anchors.push_back(anchorAt("cup-2", AnchorState::kObserved, {0.15, 0.15 + step, 0.05}));
  pipeline::AnchorSummary block = anchorAt("block-1", AnchorState::kTracked, {0.0, 0.15, 0.02});
  block.size_m = {0.04, 0.04, 0.04};
  anchoring::TrackBelief belief;
  for (std::size_t i = 0; i < kHandParticles; ++i) {
    const double angle = 0.4 * static_cast<double>(i);
    belief.particles.push_back(
        {Eigen::Vector3d(0.03 * std::cos(angle), 0.15 + 0.03 * std::sin(angle), 0.02),
         1.0 / kHandParticles});
  }
  belief.particle_count = kHandParticles;
  belief.mean_m = block.position_m;
  block.belief = belief;
  snapshot.anchors.push_back(block);
  snapshot.anchors.push_back(anchorAt("ball-1", AnchorState::kLost, {0.3, 0.0, 0.03}));
  snapshot.view = handMadeView();
  return snapshot;
}

/// The shipped shell game, perceived by the simulator's oracle, with frame views: its first
/// `frames` snapshots, each also fed to `trails`. With `reasoner`, anchors hidden under a cup
/// are tracked with particles.
inline std::vector<SnapshotPtr> playShellGame(std::size_t frames, AnchorTrails& trails,
                                              std::shared_ptr<pipeline::Reasoner> reasoner = {}) {
  pipeline::ScenarioSource source(sim::builtinScenario("shell-game"), std::nullopt, {});
  source.setFrameViews(true);
  anchoring::AnchoringSystem system({}, std::make_shared<anchoring::RuleMatcher>());
  pipeline::ReplayRunner runner(source, system);
  runner.setReasoner(std::move(reasoner));
  std::vector<SnapshotPtr> snapshots;
  while (snapshots.size() < frames && !runner.finished()) {
    snapshots.push_back(runner.step());
    trails.add(*snapshots.back());
  }
  return snapshots;
}

}  // namespace anchorlab::ui::test
