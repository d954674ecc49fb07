#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <anchorlab/anchoring/percept.hpp>
#include <anchorlab/classification/classifier.hpp>
#include <anchorlab/perception/attribute_extractor.hpp>
#include <anchorlab/perception/segmenter.hpp>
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

  /// Sum of stage_ms.
  double totalMs() const;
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
                     std::shared_ptr<const classification::Classifier> classifier);

  /// Runs every stage on `frame`. Throws InputError when the frame's images disagree; a
  /// classifier failure is a warning and leaves that percept's class "object".
  PerceptionResult perceive(const sensing::RgbdFrame& frame) const;

  const Segmenter& segmenter() const { return *segmenter_; }
  const classification::Classifier* classifier() const { return classifier_.get(); }

 private:
  void classify(const sensing::RgbdFrame& frame, const Segment& segment,
                anchoring::Percept& percept, std::vector<std::string>& warnings) const;

  std::shared_ptr<const Segmenter> segmenter_;
  AttributeExtractor extractor_;
  std::shared_ptr<const classification::Classifier> classifier_;
};

/// The class a percept gets without a classifier.
inline constexpr const char* kUnclassifiedLabel = "object";

}  // namespace anchorlab::perception
