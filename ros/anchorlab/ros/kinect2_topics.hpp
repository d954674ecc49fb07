#pragma once

#include <string>

namespace anchorlab::ros {

/// The topics kinect2_bridge publishes for one resolution, e.g. base "/kinect2" and resolution
/// "qhd": /kinect2/qhd/points, …/image_color_rect, …/image_depth_rect, …/camera_info.
struct Kinect2Topics {
  std::string base = "/kinect2";
  /// "sd" (512 × 424), "qhd" (960 × 540) or "hd" (1920 × 1080).
  std::string resolution = "qhd";

  std::string points() const { return prefix() + "/points"; }
  std::string color() const { return prefix() + "/image_color_rect"; }
  std::string depth() const { return prefix() + "/image_depth_rect"; }
  std::string cameraInfo() const { return prefix() + "/camera_info"; }
  /// Where the camera's pose in the world is, when known (a static transform).
  static constexpr const char* kTfStatic = "/tf_static";

  /// Throws InputError for a resolution other than sd, qhd or hd, or an empty base.
  void check() const;

 private:
  std::string prefix() const { return base + "/" + resolution; }
};

}  // namespace anchorlab::ros
