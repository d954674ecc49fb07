#include <cstdio>
#include <filesystem>

#include <geometry_msgs/TransformStamped.h>
#include <rosbag/bag.h>
#include <tf2_msgs/TFMessage.h>

#include <anchorlab/common/error.hpp>
#include <anchorlab/ros/bag_export.hpp>
#include <anchorlab/ros/camera_pose.hpp>
#include <anchorlab/ros/kinect2_messages.hpp>

namespace anchorlab::ros {
namespace {}  // namespace

std::size_t exportBag(sensing::FrameSource& frames, const std::string& path,
                      const BagExportParams& params) {
  params.topics.check();
  const std::string temporary = path + ".part";
  std::size_t written = 0;
  try {
    rosbag::Bag bag;
    bag.open(temporary, rosbag::bagmode::Write);
    bag.setCompression(params.compress ? rosbag::compression::LZ4
                                       : rosbag::compression::Uncompressed);
    frames.rewind();
    sensing::RgbdFrame frame;
    while ((params.max_frames == 0 || written < params.max_frames) && frames.next(frame)) {
      // Whole seconds plus a duration: a double of 1.7e9 + t would lose the nanoseconds.
      const ::ros::Time stamp = ::ros::Time(params.start_s, 0) + ::ros::Duration(frame.time_s);
      if (written == 0 && frame.target_frame != "camera") {
        bag.write(Kinect2Topics::kTfStatic, stamp,
                  cameraPoseMessage(frame, stamp, params.frame_id));
      }
      const Kinect2Messages messages = toMessages(frame, stamp, params.frame_id);
      bag.write(params.topics.cameraInfo(), stamp, messages.info);
      bag.write(params.topics.color(), stamp, messages.color);
      bag.write(params.topics.depth(), stamp, messages.depth);
      bag.write(params.topics.points(), stamp, messages.points);
      ++written;
    }
    bag.close();
  } catch (const rosbag::BagException& e) {
    std::filesystem::remove(temporary);
    throw InputError(path + ": cannot write the bag (" + e.what() + ")");
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::filesystem::remove(temporary);
    throw InputError(path + ": cannot write the bag (" + error.message() + ")");
  }
  return written;
}

}  // namespace anchorlab::ros
