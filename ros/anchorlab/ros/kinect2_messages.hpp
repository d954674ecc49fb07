#pragma once

#include <string>

#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>

#include <anchorlab/sensing/rgbd_frame.hpp>

namespace anchorlab::ros {

/// One kinect2_bridge frame as messages: the organized coloured cloud (optical frame, metres),
/// the registered colour image (bgr8), the depth image (16UC1, millimetres) and the intrinsics,
/// all with the same stamp and frame id.
struct Kinect2Messages {
  sensor_msgs::PointCloud2 points;
  sensor_msgs::Image color;
  sensor_msgs::Image depth;
  sensor_msgs::CameraInfo info;
};

/// The frame as kinect2_bridge would publish it, stamped `stamp`, in `frame_id` (e.g.
/// "kinect2_rgb_optical_frame"). The cloud has fields x, y, z (float32) and rgb (float32
/// packing B, G, R, 0 as kinect2_bridge and PCL do), organized width × height, NaN where there
/// is no return.
Kinect2Messages toMessages(const sensing::RgbdFrame& frame, const ::ros::Time& stamp,
                           const std::string& frame_id);

/// An RgbdFrame from the four messages, stream time `time_s`, in the optical frame ("camera").
/// Throws InputError naming `source` and what is wrong: an unorganized cloud (height 1), a
/// cloud without float32 x, y, z, images of another encoding than bgr8 / rgb8 and 16UC1, sizes
/// that disagree, data shorter than its header says, or intrinsics of another size.
sensing::RgbdFrame fromMessages(const sensor_msgs::PointCloud2& points,
                                const sensor_msgs::Image& color, const sensor_msgs::Image& depth,
                                const sensor_msgs::CameraInfo& info, double time_s,
                                const std::string& source);

}  // namespace anchorlab::ros
