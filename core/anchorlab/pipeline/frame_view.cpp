#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include <anchorlab/pipeline/frame_view.hpp>
#include <anchorlab/sensing/rgbd_frame.hpp>

namespace anchorlab::pipeline {

WorkspacePrism makeWorkspacePrism(const perception::SupportSurface& support,
                                  const Eigen::Isometry3d& camera_to_target) {
  WorkspacePrism prism;
  prism.max_distance_m = support.max_distance_m;
  prism.area_m2 = support.area_m2;
  prism.estimated_at_s = support.estimated_at_s;
  prism.description = perception::describeSupport(support);
  if (!support.hasPlane()) {
    return prism;
  }
  const Eigen::Isometry3d to_target = camera_to_target * support.supportToOptical();
  prism.camera_height_m = support.cameraHeight();
  for (const Eigen::Vector2d& corner : support.hull) {
    prism.base.push_back(to_target * Eigen::Vector3d(corner.x(), corner.y(), support.min_height_m));
    prism.top.push_back(to_target * Eigen::Vector3d(corner.x(), corner.y(), support.max_height_m));
  }
  return prism;
}

FrameView makeFrameView(const sensing::RgbdFrame& frame, int cloud_step) {
  FrameView view;
  view.intrinsics = frame.intrinsics;
  view.camera_to_target = frame.camera_to_target;
  view.target_frame = frame.target_frame;
  // The frame's images belong to the source, which may reuse them: views keep their own copy.
  view.bgr = frame.bgr.clone();
  view.depth_mm = frame.depth_mm.clone();
  view.table_xy = frame.truth.table_xy;
  view.cloud_step = std::max(1, cloud_step);
  const bool coloured = frame.bgr.size() == frame.points.size() && frame.bgr.type() == CV_8UC3;
  if (frame.points.type() != CV_32FC3) {
    return view;
  }
  const Eigen::Isometry3f to_target = frame.camera_to_target.cast<float>();
  const std::size_t most = static_cast<std::size_t>(frame.points.total()) /
                           static_cast<std::size_t>(view.cloud_step * view.cloud_step);
  view.cloud_points.reserve(most);
  view.cloud_rgb.reserve(most);
  for (int v = 0; v < frame.points.rows; v += view.cloud_step) {
    const auto* row = frame.points.ptr<cv::Vec3f>(v);
    const auto* colours = coloured ? frame.bgr.ptr<cv::Vec3b>(v) : nullptr;
    for (int u = 0; u < frame.points.cols; u += view.cloud_step) {
      const cv::Vec3f& p = row[u];
      if (!std::isfinite(p[2])) {
        continue;
      }
      view.cloud_points.push_back(to_target * Eigen::Vector3f(p[0], p[1], p[2]));
      if (colours != nullptr) {
        const cv::Vec3b& c = colours[u];
        view.cloud_rgb.push_back({c[2], c[1], c[0]});
      } else {
        view.cloud_rgb.push_back({200, 200, 200});
      }
    }
  }
  // Invalid points leave the reserve partly unused; histories keep thousands of views, so the
  // vectors give the rest back (the heap profile of the soak found the colours grown to twice
  // their size by push_back).
  view.cloud_points.shrink_to_fit();
  view.cloud_rgb.shrink_to_fit();
  return view;
}

namespace {

std::size_t matBytesOf(const cv::Mat& mat) {
  return mat.total() * mat.elemSize();
}

}  // namespace

std::size_t heapBytesOf(const FrameView& view) {
  std::size_t bytes = matBytesOf(view.bgr) + matBytesOf(view.depth_mm) +
                      view.cloud_points.capacity() * sizeof(Eigen::Vector3f) +
                      view.cloud_rgb.capacity() * sizeof(view.cloud_rgb[0]) +
                      view.table_xy.capacity() * sizeof(Eigen::Vector2d) +
                      view.outlines.capacity() * sizeof(PerceptOutline);
  for (const PerceptOutline& outline : view.outlines) {
    bytes += matBytesOf(outline.mask) + outline.contours.capacity() * sizeof(outline.contours[0]);
    for (const std::vector<cv::Point>& contour : outline.contours) {
      bytes += contour.capacity() * sizeof(cv::Point);
    }
  }
  return bytes;
}

void addOutline(FrameView& view, const std::string& percept_id, const cv::Mat& mask) {
  PerceptOutline outline;
  outline.percept_id = percept_id;
  if (!mask.empty()) {
    cv::Mat binary = mask != 0;
    cv::findContours(binary, outline.contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    outline.box = cv::boundingRect(binary);
    outline.mask = binary(outline.box).clone();
  }
  view.outlines.push_back(std::move(outline));
}

bool projectToImage(const FrameView& view, const Eigen::Vector3d& point, cv::Point2d& pixel) {
  const sensing::CameraIntrinsics& k = view.intrinsics;
  if (k.fx <= 0.0 || k.fy <= 0.0) {
    return false;
  }
  const Eigen::Vector3d p = view.camera_to_target.inverse() * point;
  if (p.z() <= 1e-6) {
    return false;
  }
  pixel = {k.fx * p.x() / p.z() + k.cx, k.fy * p.y() / p.z() + k.cy};
  return true;
}

}  // namespace anchorlab::pipeline
