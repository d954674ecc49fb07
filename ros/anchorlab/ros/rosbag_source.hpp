#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <anchorlab/ros/kinect2_topics.hpp>
#include <anchorlab/sensing/frame_source.hpp>

namespace anchorlab::ros {

/// Frames from a rosbag in kinect2_bridge layout (Kinect2Topics): the cloud, colour and depth
/// images and camera info of one stamp make a frame (synchronised on exact header stamps, as
/// kinect2_bridge stamps them); stream time is the stamp relative to the first frame's. A camera
/// pose on /tf_static (parent → the cloud's frame) puts percepts in that parent frame (e.g.
/// "world" for a simulated scenario); without one they are in the camera's optical frame.
///
/// Messages are read as the bag is played, so memory stays at a few frames whatever its length.
/// A frame that cannot be read (wrong encoding, sizes that disagree) is skipped with a warning
/// naming the bag and the stamp; so is a stamp that never got all four messages.
class RosbagSource : public sensing::FrameSource {
 public:
  /// Opens `path`. Throws InputError naming the file when it is not a readable bag or holds none
  /// of the four topics (listing what it does hold).
  RosbagSource(std::string path, Kinect2Topics topics);
  ~RosbagSource() override;

  std::string kind() const override { return "bag"; }
  std::string name() const override { return path_; }
  /// The clouds in the bag (each becomes a frame when its images and info came too).
  std::size_t frameCount() const override { return cloud_count_; }
  bool next(sensing::RgbdFrame& frame) override;
  void rewind() override;
  const std::vector<std::string>& warnings() const override { return warnings_; }

 private:
  struct Playback;

  std::string path_;
  Kinect2Topics topics_;
  std::size_t cloud_count_ = 0;
  std::unique_ptr<Playback> playback_;
  std::vector<std::string> warnings_;
};

}  // namespace anchorlab::ros
