#pragma once

#include <string>

#include <anchorlab/sensing/camera_intrinsics.hpp>

#include <Eigen/Geometry>

namespace anchorlab::sim {

/// The intrinsics type is the sensing one; the simulator renders with it.
using sensing::CameraIntrinsics;

/// The Kinect v2 streams as kinect2_bridge publishes them (iai_kinect2's default calibration):
/// - `sd`: the depth/IR camera, 512×424, fx = fy = 365.46, cx = 254.88, cy = 205.40;
/// - `qhd`: the colour camera at quarter HD, 960×540, fx = fy = 540.69, cx = 479.75, cy = 269.75
///   (half of the HD calibration 1081.37 / 959.5 / 539.5).
/// Throws std::invalid_argument for another name.
CameraIntrinsics kinect2Preset(const std::string& name);

/// Where the camera is: its optical centre and the point it looks at, in the world frame
/// (metres, z up). `up` is the world direction that appears up in the image.
struct CameraPose {
  Eigen::Vector3d position_m{0.0, -0.9, 0.6};
  Eigen::Vector3d look_at_m{0.0, 0.1, 0.0};
  Eigen::Vector3d up{0.0, 0.0, 1.0};

  /// The transform taking world points into the optical frame (x right, y down, z forward).
  /// Throws std::invalid_argument when position and look_at coincide or `up` is parallel to
  /// the viewing direction.
  Eigen::Isometry3d worldToCamera() const;
};

}  // namespace anchorlab::sim
