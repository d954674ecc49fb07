#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include <anchorlab/cloud/segment_support.hpp>
#include <anchorlab/common/error.hpp>

namespace anchorlab::cloud {

void requireOrganizedFrame(const sensing::RgbdFrame& frame, const std::string& who) {
  if (frame.points.empty() || frame.points.type() != CV_32FC3) {
    throw InputError(who + ": the frame has no organized CV_32FC3 points");
  }
  if (frame.points.rows < 2 || frame.points.cols < 2) {
    throw InputError(who + ": the frame is not organized (" + std::to_string(frame.points.cols) +
                     "×" + std::to_string(frame.points.rows) + " points)");
  }
  if (frame.bgr.empty() || frame.bgr.type() != CV_8UC3) {
    throw InputError(who + ": the frame has no CV_8UC3 colour image");
  }
  if (frame.bgr.size() != frame.points.size()) {
    throw InputError(who + ": colour image " + std::to_string(frame.bgr.cols) + "×" +
                     std::to_string(frame.bgr.rows) + " and cloud " +
                     std::to_string(frame.points.cols) + "×" + std::to_string(frame.points.rows) +
                     " differ in size");
  }
}

double countScale(const sensing::RgbdFrame& frame) {
  return static_cast<double>(frame.points.cols) * frame.points.rows / (960.0 * 540.0);
}

bool inWorkspace(const Workspace& workspace, const sensing::RgbdFrame& frame,
                 const Eigen::Vector3d& p) {
  if (frame.target_frame != workspace.frame) {
    return true;
  }
  const Eigen::Vector3d q = frame.camera_to_target * p;
  return (q.array() >= workspace.min_m.array()).all() &&
         (q.array() <= workspace.max_m.array()).all();
}

cv::Rect workspaceWindow(const Workspace& workspace, const sensing::RgbdFrame& frame,
                         int margin_px) {
  const cv::Rect image(0, 0, frame.points.cols, frame.points.rows);
  if (frame.target_frame != workspace.frame) {
    return image;
  }
  const Eigen::Matrix3f rotation = frame.camera_to_target.linear().cast<float>();
  const Eigen::Vector3f translation = frame.camera_to_target.translation().cast<float>();
  const Eigen::Array3f low = workspace.min_m.cast<float>().array();
  const Eigen::Array3f high = workspace.max_m.cast<float>().array();
  const cv::Rect inside = windowOf(frame, [&](const cv::Vec3f& p) {
    if (!std::isfinite(p[2])) {
      return false;
    }
    const Eigen::Array3f q = (rotation * Eigen::Vector3f(p[0], p[1], p[2]) + translation).array();
    return (q >= low).all() && (q <= high).all();
  });
  if (inside.empty()) {
    return {};
  }
  const cv::Rect window(inside.x - margin_px, inside.y - margin_px,
                        inside.width + 2 * margin_px, inside.height + 2 * margin_px);
  return window & image;
}

std::vector<perception::Segment> segmentsFromPixelLists(const std::vector<std::vector<int>>& lists,
                                                        int width, int height,
                                                        std::size_t min_points) {
  std::vector<perception::Segment> segments;
  for (const std::vector<int>& list : lists) {
    if (list.size() < min_points) {
      continue;
    }
    perception::Segment segment;
    segment.pixel_indices = list;
    std::sort(segment.pixel_indices.begin(), segment.pixel_indices.end());
    segment.mask = cv::Mat::zeros(height, width, CV_8UC1);
    int u_min = width, v_min = height, u_max = -1, v_max = -1;
    for (const int index : segment.pixel_indices) {
      const int u = index % width;
      const int v = index / width;
      segment.mask.at<std::uint8_t>(v, u) = 255;
      u_min = std::min(u_min, u);
      u_max = std::max(u_max, u);
      v_min = std::min(v_min, v);
      v_max = std::max(v_max, v);
    }
    segment.box = cv::Rect(u_min, v_min, u_max - u_min + 1, v_max - v_min + 1);
    segments.push_back(std::move(segment));
  }
  // Largest first: a stable order that says nothing of identity.
  std::stable_sort(segments.begin(), segments.end(), [](const auto& a, const auto& b) {
    return a.pixel_indices.size() > b.pixel_indices.size();
  });
  return segments;
}

}  // namespace anchorlab::cloud
