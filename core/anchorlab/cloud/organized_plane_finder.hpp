#pragma once

#include <anchorlab/perception/segmentation_params.hpp>
#include <anchorlab/perception/workspace_tracker.hpp>

namespace anchorlab::cloud {

/// The large planes of a frame for the workspace search: PCL's integral-image normals and
/// organized multi-plane segmentation on a decimated grid (SupportParams::decimation), with
/// the segmentation's normal and distance thresholds and the support's angular one. A few
/// milliseconds for a 640 × 480 frame; run once
/// every few seconds by perception::WorkspaceTracker, not per frame.
class OrganizedPlaneFinder : public perception::PlaneFinder {
 public:
  explicit OrganizedPlaneFinder(perception::SegmentationParams params)
      : params_(std::move(params)) {}

  std::vector<perception::PlaneCandidate> planes(
      const sensing::RgbdFrame& frame, const perception::SupportParams& support) const override;

 private:
  perception::SegmentationParams params_;
};

/// The decimation the plane search uses on a `width` × `height` frame: `requested`, or for 0
/// the step that leaves about 34 000 pixels.
int planeSearchStep(int width, int height, int requested);

}  // namespace anchorlab::cloud
