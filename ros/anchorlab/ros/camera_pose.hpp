#pragma once

#include <map>
#include <string>

#include <ros/time.h>
#include <tf2_msgs/TFMessage.h>

#include <anchorlab/sensing/rgbd_frame.hpp>

#include <Eigen/Geometry>

namespace anchorlab::ros {

/// Where a camera is: its optical frame's pose in a parent frame ("world"), as a static
/// transform on /tf_static carries it.
struct CameraPose {
  std::string parent;
  Eigen::Isometry3d camera_to_parent = Eigen::Isometry3d::Identity();
};
/// Poses by the camera's (child) frame id.
using CameraPoses = std::map<std::string, CameraPose>;

/// `frame`'s pose (camera_to_target in target_frame) as a /tf_static message for the camera
/// frame `frame_id`.
tf2_msgs::TFMessage cameraPoseMessage(const sensing::RgbdFrame& frame, const ::ros::Time& stamp,
                                      const std::string& frame_id);

/// The frame of a support found from the data (target frame "table") as a /tf message: the
/// support's pose in the camera frame `camera_frame_id`, from the frame's `camera_to_support`
/// (optical → support), so the support hangs below the camera in any TF tree it is in.
tf2_msgs::TFMessage supportFrameMessage(const Eigen::Isometry3d& camera_to_support,
                                        const std::string& support_frame,
                                        const ::ros::Time& stamp,
                                        const std::string& camera_frame_id);

/// Adds (or replaces) the transforms of `message` to `poses`.
void addCameraPoses(const tf2_msgs::TFMessage& message, CameraPoses& poses);

/// Puts the pose of the camera frame `frame_id`, when `poses` has one, into `frame` (target
/// frame and camera_to_target); otherwise the frame stays in the optical frame ("camera").
void applyCameraPose(const CameraPoses& poses, const std::string& frame_id,
                     sensing::RgbdFrame& frame);

}  // namespace anchorlab::ros
