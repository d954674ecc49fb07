#pragma once

#include <optional>
#include <vector>

#include <anchorlab/perception/support_surface.hpp>
#include <anchorlab/sensing/rgbd_frame.hpp>

namespace anchorlab::perception {

/// Finds the large planes of a frame, the candidates for its support (cloud::PlaneFinder runs
/// PCL's organized multi-plane segmentation on a decimated grid).
class PlaneFinder {
 public:
  virtual ~PlaneFinder() = default;
  /// The planes of `frame` with at least a few dozen inliers, optical frame.
  virtual std::vector<PlaneCandidate> planes(const sensing::RgbdFrame& frame,
                                             const SupportParams& params) const = 0;
};

/// The workspace of one stream, found from the data and kept stable: estimated on the first
/// frame, re-estimated every SupportParams::reestimate_s of stream time (every second while no
/// plane is found), and replaced only when re-estimates agree that the camera moved. Between
/// re-estimates the support is exactly the same, so positions in its frame do not jitter.
class WorkspaceTracker {
 public:
  explicit WorkspaceTracker(SupportParams params) : params_(std::move(params)) {}

  /// The support for `frame`, re-estimated with `finder` when due. `estimated` (may be null)
  /// says whether this call searched for planes. A frame earlier than the last estimate (a
  /// rewound stream) starts over.
  const SupportSurface& update(const sensing::RgbdFrame& frame, const PlaneFinder& finder,
                               bool* estimated = nullptr);
  /// Forgets the support: the next frame is searched.
  void reset();

  /// The support in use; empty before the first update.
  const std::optional<SupportSurface>& current() const { return current_; }
  /// Plane searches run, and how often the support was replaced after the first.
  int searches() const { return searches_; }
  int replacements() const { return replacements_; }
  const SupportParams& params() const { return params_; }

 private:
  SupportSurface estimate(const sensing::RgbdFrame& frame, const PlaneFinder& finder);

  SupportParams params_;
  std::optional<SupportSurface> current_;
  double last_search_s_ = 0.0;
  int disagreements_ = 0;
  int searches_ = 0;
  int replacements_ = 0;
};

/// The direction "up" in `frame`'s optical frame and how far a support's normal may tilt from
/// it: the target frame's z for a frame with a pose, the camera's −y (pitch allowed) without.
std::pair<Eigen::Vector3d, double> upOf(const sensing::RgbdFrame& frame,
                                        const SupportParams& params);

/// Whether `frame` carries a camera pose of its own (simulator, `/tf_static`, camera.yaml).
bool hasCameraPose(const sensing::RgbdFrame& frame);

}  // namespace anchorlab::perception
