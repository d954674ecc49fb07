#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <anchorlab/ros/kinect2_topics.hpp>
#include <anchorlab/sensing/frame_source.hpp>

namespace anchorlab::ros {

/// How bag_export writes.
struct BagExportParams {
  Kinect2Topics topics;
  /// Frame id of the cloud and images (kinect2_bridge's optical frame).
  std::string frame_id = "kinect2_rgb_optical_frame";
  /// Stamp of stream time 0, whole seconds since the epoch; a frame adds its stream time.
  /// Fixed, so an export is the same file every time.
  std::uint32_t start_s = 1700000000;
  /// Chunk compression: LZ4 shrinks a qHD cloud (16.6 MB, mostly padding and NaN) several
  /// times at little cost; `rosbag play` reads it as it is.
  bool compress = true;
  /// Frames written at most (0: all).
  std::size_t max_frames = 0;
};

/// Writes every frame of `frames` to a new bag at `path` in kinect2_bridge layout (cloud, colour
/// and depth images, camera info per frame, one stamp each), and, when the frames know the
/// camera's pose in a world frame, that pose once on /tf_static, so `rosbag play` and RViz show
/// the scene and RosbagSource reads it back in the world frame. Written through a temporary
/// file and renamed: the bag is whole or absent. Returns the frames written. Throws InputError
/// naming the file when it cannot be written.
std::size_t exportBag(sensing::FrameSource& frames, const std::string& path,
                      const BagExportParams& params);

}  // namespace anchorlab::ros
