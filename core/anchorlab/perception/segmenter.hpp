#pragma once

#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include <anchorlab/perception/support_surface.hpp>
#include <anchorlab/sensing/rgbd_frame.hpp>

namespace anchorlab::perception {

/// One object candidate found by a segmenter.
struct Segment {
  /// Full-frame mask, CV_8UC1, 255 on the segment's pixels.
  cv::Mat mask;
  /// Row-major pixel indices (v · width + u) of the segment, ascending.
  std::vector<int> pixel_indices;
  /// Bounding box of the mask, pixels.
  cv::Rect box;
};

/// A segmenter's answer for one frame, with the time its stages took.
struct SegmentationResult {
  std::vector<Segment> segments;
  /// Planes found (table, floor, walls), largest first, by inlier count.
  std::vector<int> plane_inliers;
  /// Wall-clock milliseconds per stage, e.g. {"normals", 3.1}, in stage order.
  std::vector<std::pair<std::string, double>> stage_ms;
  /// Why the frame gave nothing, when it did not (e.g. "no valid points"); empty otherwise.
  std::string warning;
};

/// Frame → object candidates (DESIGN.md §1.1). Implementations: PCL's organized pipeline and,
/// for comparison, the unorganized voxel / RANSAC / k-d tree one (anchorlab_cloud).
class Segmenter {
 public:
  virtual ~Segmenter() = default;
  /// Segments `frame` (bgr and points of one size). Throws InputError when the frame's images
  /// disagree in size or type; a frame with nothing to find gives no segments and a warning.
  virtual SegmentationResult segment(const sensing::RgbdFrame& frame) const = 0;
  /// Segments `frame` inside the prism of a support found from the data (README "The
  /// workspace"): only points `support` contains become segments. The default segments the
  /// whole frame and keeps the segments with most of their points inside.
  virtual SegmentationResult segmentWithin(const sensing::RgbdFrame& frame,
                                           const SupportSurface& support) const;
  /// Short name for reports and benchmarks, e.g. "organized".
  virtual std::string name() const = 0;
};

}  // namespace anchorlab::perception
