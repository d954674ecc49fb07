#pragma once

#include <map>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include <anchorlab/sensing/camera_intrinsics.hpp>

#include <Eigen/Geometry>

namespace anchorlab::sensing {

/// What a simulator knows about a frame and a real sensor does not: which object each pixel
/// shows. Empty for recorded and live data.
struct FrameTruth {
  /// CV_16UC1 of the frame's size: 0 for the background, i + 1 for `object_ids[i]`.
  cv::Mat instance;
  /// Ground-truth object ids, in instance order.
  std::vector<std::string> object_ids;
  /// Per object: visible pixels / pixels of its unoccluded silhouette (1 fully visible).
  std::vector<double> visible_fraction;
  /// Per object: its class label.
  std::vector<std::string> class_labels;
  /// Objects inside a cup or carried in a hand: object id → the cup's or hand's id.
  std::map<std::string, std::string> holders;
  /// Corners of the table top in the world's x–y plane, metres, counter-clockwise.
  std::vector<Eigen::Vector2d> table_xy;

  bool empty() const { return object_ids.empty(); }
};

/// One organized RGB-D frame, every image of one size and pixel-aligned: the unit every frame
/// source (simulator, PCD sequence, rosbag, ROS topics) delivers to perception.
struct RgbdFrame {
  /// Stream time, seconds from the start of the sequence.
  double time_s = 0.0;
  /// Intrinsics of the stream the images are registered to; all zero when unknown.
  CameraIntrinsics intrinsics;
  /// Optical frame → the frame percepts are given in (`target_frame`).
  Eigen::Isometry3d camera_to_target = Eigen::Isometry3d::Identity();
  /// Name of the target frame: "world" for the simulator, "camera" for a sensor without pose.
  std::string target_frame = "camera";
  /// Colour, CV_8UC3, BGR.
  cv::Mat bgr;
  /// Depth along the optical axis, CV_16UC1, millimetres, 0 where there is no return (may be
  /// empty when the source has only a cloud).
  cv::Mat depth_mm;
  /// Organized points in the optical frame, CV_32FC3, metres, NaN where there is no return.
  cv::Mat points;
  /// Simulator truth, empty otherwise.
  FrameTruth truth;
};

}  // namespace anchorlab::sensing
