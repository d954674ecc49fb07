#include <geometry_msgs/TransformStamped.h>

#include <anchorlab/ros/camera_pose.hpp>

namespace anchorlab::ros {

tf2_msgs::TFMessage cameraPoseMessage(const sensing::RgbdFrame& frame, const ::ros::Time& stamp,
                                      const std::string& frame_id) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = frame.target_frame;
  t.child_frame_id = frame_id;
  const Eigen::Vector3d p = frame.camera_to_target.translation();
  const Eigen::Quaterniond q(frame.camera_to_target.rotation());
  t.transform.translation.x = p.x();
  t.transform.translation.y = p.y();
  t.transform.translation.z = p.z();
  t.transform.rotation.x = q.x();
  t.transform.rotation.y = q.y();
  t.transform.rotation.z = q.z();
  t.transform.rotation.w = q.w();
  tf2_msgs::TFMessage message;
  message.transforms.push_back(t);
  return message;
}

tf2_msgs::TFMessage supportFrameMessage(const Eigen::Isometry3d& camera_to_support,
                                        const std::string& support_frame,
                                        const ::ros::Time& stamp,
                                        const std::string& camera_frame_id) {
  sensing::RgbdFrame frame;  // cameraPoseMessage's parent → child, with the roles swapped
  frame.target_frame = camera_frame_id;
  frame.camera_to_target = camera_to_support.inverse();
  return cameraPoseMessage(frame, stamp, support_frame);
}

void addCameraPoses(const tf2_msgs::TFMessage& message, CameraPoses& poses) {
  for (const geometry_msgs::TransformStamped& t : message.transforms) {
    const auto& q = t.transform.rotation;
    const auto& p = t.transform.translation;
    CameraPose pose;
    pose.parent = t.header.frame_id;
    pose.camera_to_parent.linear() =
        Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
    pose.camera_to_parent.translation() = Eigen::Vector3d(p.x, p.y, p.z);
    poses[t.child_frame_id] = pose;
  }
}

void applyCameraPose(const CameraPoses& poses, const std::string& frame_id,
                     sensing::RgbdFrame& frame) {
  const auto pose = poses.find(frame_id);
  if (pose != poses.end()) {
    frame.target_frame = pose->second.parent;
    frame.camera_to_target = pose->second.camera_to_parent;
  }
}

}  // namespace anchorlab::ros
