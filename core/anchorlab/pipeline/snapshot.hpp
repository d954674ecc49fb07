#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <anchorlab/anchoring/anchor.hpp>
#include <anchorlab/anchoring/anchoring_event.hpp>
#include <anchorlab/pipeline/frame_view.hpp>
#include <anchorlab/pipeline/truth_region.hpp>

#include <Eigen/Core>

namespace anchorlab::anchoring {
class AnchoringSystem;
}  // namespace anchorlab::anchoring

namespace anchorlab::pipeline {

/// An anchor as a view shows it.
struct AnchorSummary {
  std::string id;
  std::string class_label;
  std::string color_word;
  anchoring::AnchorState state = anchoring::AnchorState::kObserved;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();
  double created_s = 0.0;
  double last_observed_s = 0.0;
  std::size_t observation_count = 0;
  std::optional<anchoring::TrackBelief> belief;
  /// Set while the anchor is unseen inside another anchor's merged segment: that anchor's id.
  std::optional<std::string> merged_with;
};

/// One percept of the frame and what it became.
struct PerceptOutcome {
  std::string percept_id;
  std::optional<std::string> truth_id;
  std::string anchor_id;
  anchoring::AnchoringAction action = anchoring::AnchoringAction::kAcquire;
  /// The percept's 3-D box extents, metres (zero when the snapshot came without them).
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();
};

/// Everything views need of one frame. Immutable once made; shared between threads as
/// `std::shared_ptr<const Snapshot>`.
struct Snapshot {
  std::size_t frame = 0;
  /// Frames in the whole input, when known (0 for a live source).
  std::size_t frame_total = 0;
  double time_s = 0.0;
  std::vector<PerceptOutcome> percepts;
  /// Every anchor of the permanent world model, oldest first.
  std::vector<AnchorSummary> anchors;
  /// This frame's events.
  std::vector<anchoring::AnchoringEvent> events;
  /// The matcher in use (Matcher::description()).
  std::string matcher;
  /// The reasoner in use (Reasoner::description()), "none", or "disabled: …" after a model
  /// error.
  std::string reasoner = "none";
  /// Problems of this frame worth a warning (e.g. the reasoner disabled by a model error).
  std::vector<std::string> warnings;
  /// Where the input knows it: objects inside a cup or carried in a hand, object id → holder.
  std::map<std::string, std::string> truth_holders;
  /// Where the input knows it: each ground-truth object's visible fraction of its silhouette
  /// in this frame (PerceptFrame::truth_visibility).
  std::map<std::string, double> truth_visibility;
  /// Where the input knows it: each visible ground-truth object's image box and centre
  /// (PerceptFrame::truth_regions).
  std::map<std::string, TruthRegion> truth_regions;
  /// The frame's images, cloud and outlines (outlines in `percepts` order) when the source
  /// made them; null otherwise.
  std::shared_ptr<const FrameView> view;
  /// Milliseconds per stage: the source's (render, segmentation, …), then "anchoring" and
  /// "reasoning".
  std::vector<std::pair<std::string, double>> stage_ms;
  /// Frames the live source skipped up to this one (PerceptFrame::skipped_frames).
  std::size_t skipped_frames = 0;
  /// The workspace found from the data (PerceptFrame::workspace); null when none was searched.
  std::shared_ptr<const WorkspacePrism> workspace;
};

/// The snapshot of the system right after it processed `decision` from `percepts`.
Snapshot makeSnapshot(const anchoring::AnchoringSystem& system,
                      const std::vector<anchoring::Percept>& percepts,
                      const anchoring::FrameDecision& decision, std::size_t frame_total);

}  // namespace anchorlab::pipeline
