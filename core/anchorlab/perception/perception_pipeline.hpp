#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <anchorlab/anchoring/percept.hpp>
#include <anchorlab/classification/classifier.hpp>
#include <anchorlab/perception/attribute_extractor.hpp>
#include <anchorlab/perception/segmenter.hpp>
#include <anchorlab/perception/workspace_tracker.hpp>
#include <anchorlab/sensing/rgbd_frame.hpp>

namespace anchorlab::perception {

/// What perception made of one frame.
struct PerceptionResult {
  /// One per segment that had enough geometry, ids p0, p1, … in segment order.
  std::vector<anchoring::Percept> percepts;
  /// The segment of each percept (same order), for views and annotation.
  std::vector<Segment> segments;
  /// Planes found, largest first (inlier counts).
  std::vector<int> plane_inliers;
  /// Milliseconds per stage: the segmenter's stages, then "attributes" and "classification".
  std::vector<std::pair<std::string, double>> stage_ms;
  /// One line each: why the frame gave nothing, a classifier that failed.
  std::vector<std::string> warnings;

  /// The support the frame was segmented within, when the workspace was found from the data.
  std::shared_ptr<const SupportSurface> support;

  /// Sum of stage_ms.
  double totalMs() const;
};

/// How a pipeline finds the workspace from the data (README "The workspace").
struct WorkspaceFinding {
  /// Finds the planes; null: never search.
  std::shared_ptr<const PlaneFinder> finder;
  SupportParams params;
  /// The frame of the configured workspace box: in mode "auto" only frames in another frame
  /// (a camera without pose, a pose in another frame) are searched.
  std::string box_frame = "world";
};

/// The paper's pre-processing (DESIGN.md §1.1–2): segment the frame, compute each segment's
/// attributes, classify it. Positions are in the frame's target frame. When the frame carries
/// simulator truth, each percept's `truth_id` is the object most of its pixels show (for
/// evaluation only; nothing downstream decides by it).
class PerceptionPipeline {
 public:
  /// `classifier` may be null: percepts then have class "object" with confidence 0.
  PerceptionPipeline(std::shared_ptr<const Segmenter> segmenter,
                     AttributeExtractor::Params attributes,
                     std::shared_ptr<const classification::Classifier> classifier,
                     WorkspaceFinding workspace = {});

  /// Runs every stage on `frame`. Throws InputError when the frame's images disagree; a
  /// classifier failure is a warning and leaves that percept's class "object".
  PerceptionResult perceive(const sensing::RgbdFrame& frame) const;
  /// As perceive(frame), inside the workspace `tracker` keeps for this stream (re-estimated
  /// when due, see WorkspaceTracker). A frame without a camera pose gets the support's frame as
  /// its pose (target frame "table": the support at z = 0, z up), so positions, views and the
  /// reasoner are gravity-aligned; a frame with a pose keeps it.
  PerceptionResult perceive(sensing::RgbdFrame& frame, WorkspaceTracker* tracker) const;
  /// Whether `frame` would be searched for its support.
  bool findsWorkspace(const sensing::RgbdFrame& frame) const;
  const WorkspaceFinding& workspaceFinding() const { return workspace_; }

  const Segmenter& segmenter() const { return *segmenter_; }
  const classification::Classifier* classifier() const { return classifier_.get(); }
  /// This pipeline with another classifier (segmenter and finder shared, parameters copied).
  PerceptionPipeline withClassifier(std::shared_ptr<const classification::Classifier> classifier)
      const;

 private:
  PerceptionResult perceiveSegmentation(const sensing::RgbdFrame& frame,
                                        SegmentationResult segmentation) const;
  void classify(const sensing::RgbdFrame& frame, const Segment& segment,
                anchoring::Percept& percept, std::vector<std::string>& warnings) const;

  std::shared_ptr<const Segmenter> segmenter_;
  AttributeExtractor extractor_;
  std::shared_ptr<const classification::Classifier> classifier_;
  WorkspaceFinding workspace_;
};

/// The class a percept gets without a classifier.
inline constexpr const char* kUnclassifiedLabel = "object";

}  // namespace anchorlab::perception
