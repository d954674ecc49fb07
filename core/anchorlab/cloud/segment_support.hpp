#pragma once

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include <anchorlab/perception/segmentation_params.hpp>
#include <anchorlab/perception/segmenter.hpp>
#include <anchorlab/sensing/rgbd_frame.hpp>

#include <Eigen/Core>

namespace anchorlab::cloud {

using perception::Workspace;

/// Throws InputError unless `frame` has CV_32FC3 points and CV_8UC3 colour of one, non-zero
/// size; `who` names the caller in the message.
void requireOrganizedFrame(const sensing::RgbdFrame& frame, const std::string& who);

/// Pixel-count scale of `frame` against qHD, for the count parameters.
double countScale(const sensing::RgbdFrame& frame);

/// Whether the point `p` (optical frame) lies in `workspace` for `frame`.
bool inWorkspace(const Workspace& workspace, const sensing::RgbdFrame& frame,
                 const Eigen::Vector3d& p);

/// The image rectangle of the points of `frame` for which `inside(point)` holds (optical frame,
/// metres; invalid points are NaN); empty when it holds for none.
template <typename Inside>
cv::Rect windowOf(const sensing::RgbdFrame& frame, Inside inside) {
  int u_min = frame.points.cols, v_min = frame.points.rows, u_max = -1, v_max = -1;
  for (int v = 0; v < frame.points.rows; ++v) {
    const cv::Vec3f* row = frame.points.ptr<cv::Vec3f>(v);
    for (int u = 0; u < frame.points.cols; ++u) {
      if (inside(row[u])) {
        u_min = std::min(u_min, u);
        u_max = std::max(u_max, u);
        v_min = std::min(v_min, v);
        v_max = std::max(v_max, v);
      }
    }
  }
  return u_max < 0 ? cv::Rect() : cv::Rect(u_min, v_min, u_max - u_min + 1, v_max - v_min + 1);
}

/// The image rectangle holding every valid point of `frame` inside `workspace`, grown by
/// `margin_px` and clipped to the image; the whole image when the box does not apply to the
/// frame; empty when no valid point is inside. Organized algorithms then run on that window
/// only, so the floor and walls around a table cost nothing.
cv::Rect workspaceWindow(const Workspace& workspace, const sensing::RgbdFrame& frame,
                         int margin_px = 4);

/// Segments from per-pixel cluster lists: each list of ≥ `min_points` pixels becomes a Segment
/// with its mask and box.
std::vector<perception::Segment> segmentsFromPixelLists(const std::vector<std::vector<int>>& lists,
                                                        int width, int height,
                                                        std::size_t min_points);

}  // namespace anchorlab::cloud
