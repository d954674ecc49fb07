#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include <anchorlab/perception/support_surface.hpp>
#include <anchorlab/sensing/camera_intrinsics.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace anchorlab::sensing {
struct RgbdFrame;
}  // namespace anchorlab::sensing

namespace anchorlab::pipeline {

/// One percept's outline in the image, for the camera view.
struct PerceptOutline {
  /// The percept's id in its frame (Percept::id).
  std::string percept_id;
  /// Outer contours of its mask, pixels (OpenCV's findContours, simplified).
  std::vector<std::vector<cv::Point>> contours;
  /// Bounding box of the mask, pixels.
  cv::Rect box;
  /// The mask inside `box`, CV_8UC1, 255 on the percept (what a class label is made from);
  /// empty when the view came without it (a snapshot from another process).
  cv::Mat mask;
};

/// The workspace found from the data (perception::SupportSurface) as views and the report
/// show it: its prism in the target frame.
struct WorkspacePrism {
  /// The prism's base (on the support, min_height_m up) and top (max_height_m up), target
  /// frame, metres, corner i of one above corner i of the other; empty when no support plane
  /// was found and only the distance bound holds.
  std::vector<Eigen::Vector3d> base;
  std::vector<Eigen::Vector3d> top;
  /// Nothing farther from the camera becomes an object, metres.
  double max_distance_m = 0.0;
  /// Area of the support's inliers within reach (convex hull), m².
  double area_m2 = 0.0;
  /// The camera's height above the support, metres (0 without a plane).
  double camera_height_m = 0.0;
  /// Stream time of the estimate, seconds.
  double estimated_at_s = 0.0;
  /// perception::describeSupport's line.
  std::string description;
};

/// The prism of `support` in the target frame of a frame whose optical frame → target frame is
/// `camera_to_target`.
WorkspacePrism makeWorkspacePrism(const perception::SupportSurface& support,
                                  const Eigen::Isometry3d& camera_to_target);

/// What views show of one frame besides the anchors: the images, a decimated coloured cloud in
/// the target frame, the segment outlines and, where the source knows it, the table. Immutable
/// once made; shared between threads like the snapshot that carries it. About 2 MB for a
/// 512 × 424 frame.
struct FrameView {
  /// Intrinsics of the images.
  sensing::CameraIntrinsics intrinsics;
  /// Optical frame → target frame (the frame anchor positions are in).
  Eigen::Isometry3d camera_to_target = Eigen::Isometry3d::Identity();
  /// "world" for the simulator, "camera" for a sensor without pose.
  std::string target_frame = "camera";
  /// Colour, CV_8UC3, BGR.
  cv::Mat bgr;
  /// Depth, CV_16UC1, millimetres, 0 where there is no return; may be empty.
  cv::Mat depth_mm;
  /// Every `cloud_step`-th valid point in rows and columns, target frame, metres.
  std::vector<Eigen::Vector3f> cloud_points;
  /// Colour of each cloud point, R, G, B.
  std::vector<std::array<std::uint8_t, 3>> cloud_rgb;
  /// The decimation of the cloud (1 keeps every point).
  int cloud_step = 1;
  /// One per percept of the frame, in percept order.
  std::vector<PerceptOutline> outlines;
  /// Corners of the table top in the target frame's x–y plane, metres, counter-clockwise;
  /// empty when the source does not know the table.
  std::vector<Eigen::Vector2d> table_xy;
  /// The workspace found from the data; null when the frame was not searched (the configured
  /// box applied).
  std::shared_ptr<const WorkspacePrism> workspace;
};

/// A view of `frame`'s images and cloud (every `cloud_step`-th point, ≥ 1), without outlines.
FrameView makeFrameView(const sensing::RgbdFrame& frame, int cloud_step = 2);

/// The heap memory `view` holds: its images, the capacity of its cloud and table vectors and its
/// outlines' contours and masks, bytes (what a history of views is budgeted by).
std::size_t heapBytesOf(const FrameView& view);

/// Appends `percept_id`'s outline, traced from `mask` (CV_8UC1, non-zero on the percept).
void addOutline(FrameView& view, const std::string& percept_id, const cv::Mat& mask);

/// Projects `point` (target frame, metres) into the view's image; false behind the camera or
/// without intrinsics.
bool projectToImage(const FrameView& view, const Eigen::Vector3d& point, cv::Point2d& pixel);

}  // namespace anchorlab::pipeline
