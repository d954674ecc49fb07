#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <anchorlab/perception/segmenter.hpp>
#include <anchorlab/sensing/rgbd_frame.hpp>

namespace anchorlab::perception {

/// How segments are scored against the simulator's truth (issue 4's quality figure).
struct QualityParams {
  /// Objects at least this visible are expected to be found.
  double min_visible_fraction = 0.7;
  /// A found object's one segment overlaps its true mask at least this much (intersection over
  /// union, over the pixels with a depth return).
  double min_iou = 0.7;
  /// A segment "holds" an object when it contains at least this fraction of the object's pixels.
  double min_share = 0.1;
};

/// Counts over one or more frames. Every expected object is exactly one of found, split, missed
/// or poor (one segment, IoU too low); a segment holding two or more objects is merged.
struct SegmentationQuality {
  std::size_t frames = 0;
  /// Objects ≥ min_visible_fraction visible (with at least one pixel with a return).
  std::size_t expected = 0;
  /// …held by exactly one segment, with IoU ≥ min_iou.
  std::size_t found = 0;
  /// …held by two or more segments (over-segmentation).
  std::size_t split = 0;
  /// …held by no segment.
  std::size_t missed = 0;
  /// …held by one segment whose IoU is below min_iou.
  std::size_t poor = 0;
  /// Segments holding two or more objects, any visibility (under-segmentation).
  std::size_t merged = 0;
  /// Segments that are mostly background (table, floor, wall pixels or noise).
  std::size_t spurious = 0;
  /// Segments in all.
  std::size_t segments = 0;
  /// Sum of IoU over found objects (mean = iou_sum / found).
  double iou_sum = 0.0;

  /// found / expected (1 when nothing was expected).
  double foundFraction() const;
  double meanIou() const;
  SegmentationQuality& operator+=(const SegmentationQuality& other);
};

/// Scores `segments` of `frame` against `frame.truth`. Throws std::invalid_argument when the
/// frame has no truth.
SegmentationQuality scoreSegmentation(const sensing::RgbdFrame& frame,
                                      const std::vector<Segment>& segments,
                                      const QualityParams& params = {});

/// The ground-truth object most of `segment`'s pixels show, as an index into
/// `truth.object_ids`, or -1 when most are background.
int majorityObject(const sensing::FrameTruth& truth, const Segment& segment);

/// The ground-truth objects other than the majority one that make up at least `min_fraction`
/// (in (0, 1]) of `segment`'s pixels: the objects a merged segment also covers. Indices into
/// `truth.object_ids`, ascending; empty for a clean segment.
std::vector<int> coveredObjects(const sensing::FrameTruth& truth, const Segment& segment,
                                double min_fraction = 0.1);

}  // namespace anchorlab::perception
