#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <anchorlab/pipeline/snapshot.hpp>
#include <anchorlab/ui/anchor_trails.hpp>

class vtkRenderer;

namespace anchorlab::ui {

/// The content of the 3-D view as plain VTK actors in a renderer it owns: the frame's coloured
/// cloud, the table outline, a wireframe box and id label per anchor that is not lost, the
/// particles of tracked anchors and short trails, each anchor in anchorColor(id). Needs no
/// render window and no widget, so the scene is built and tested headless (DESIGN.md §2);
/// SceneView puts the renderer in a window where OpenGL exists.
///
/// Positions are taken as given, in the snapshot's target frame (the world frame for the
/// simulator: z up, metres). GUI thread only, like every VTK object.
class SceneBuilder {
 public:
  /// What the scene shows besides boxes and labels, which are always drawn.
  struct Options {
    /// The frame's coloured point cloud (FrameView::cloud_points).
    bool show_cloud = true;
    /// The particles of tracked anchors.
    bool show_particles = true;
    /// The anchors' recent positions (AnchorTrails).
    bool show_trails = true;
  };

  SceneBuilder();
  ~SceneBuilder();
  SceneBuilder(const SceneBuilder&) = delete;
  SceneBuilder& operator=(const SceneBuilder&) = delete;

  /// Shows `snapshot`: its cloud (none when `snapshot.view` is null), table and anchors, with
  /// the trails of `trails`. Actors and their data are reused from frame to frame; those of
  /// anchors no longer shown (gone or lost) are removed.
  void update(const pipeline::Snapshot& snapshot, const AnchorTrails& trails);

  /// Draws `anchor_id`'s box thicker and brighter; empty for none. Applies at once.
  void setHighlightedAnchor(const std::string& anchor_id);

  /// Applies at once to what is shown.
  void setOptions(const Options& options);
  const Options& options() const;

  /// Cloud points shown (0 without a view or with show_cloud off).
  std::size_t cloudPointCount() const;
  /// Particles shown for `anchor_id` (0 unless it is tracked with particles and show_particles
  /// is on).
  std::size_t particlePointCount(const std::string& anchor_id) const;
  /// Anchor boxes shown (one per anchor that is not lost).
  std::size_t boxCount() const;
  /// The texts of the anchor labels shown (the anchor ids), sorted.
  std::vector<std::string> labelTexts() const;
  /// The colour set on `anchor_id`'s box actor, R, G, B in 0..1; {-1, -1, -1} when the anchor
  /// has no box.
  std::array<double, 3> anchorColorRgb(const std::string& anchor_id) const;
  /// Points of `anchor_id`'s trail shown (0 with show_trails off or for an unknown anchor).
  std::size_t trailPointCount(const std::string& anchor_id) const;

  /// The renderer holding every actor; owned by the builder, valid for its lifetime. A view
  /// adds it to its render window.
  vtkRenderer* renderer() const;

  /// Points the camera at the anchors (their mean; the table's centre without anchors; the
  /// origin without either): from the direction of the snapshot's sensor
  /// (FrameView::camera_to_target), nearer than it, when it has a view; else from a default
  /// oblique viewpoint in front of and above them (z up). `snapshot` may be null.
  void resetCamera(const pipeline::Snapshot* snapshot);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace anchorlab::ui
