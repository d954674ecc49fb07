#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include <anchorlab/sim/camera.hpp>
#include <anchorlab/sim/noise_model.hpp>
#include <anchorlab/sim/scene.hpp>

namespace anchorlab::sim {

struct PixelHit;
struct RoomCache;

/// One rendered RGB-D frame, all images of the camera's size and pixel-aligned.
struct RenderedFrame {
  CameraIntrinsics intrinsics;
  /// World → optical frame of the camera that rendered it.
  Eigen::Isometry3d world_to_camera = Eigen::Isometry3d::Identity();
  /// Colour, CV_8UC3, BGR.
  cv::Mat bgr;
  /// Depth along the optical axis, CV_16UC1, millimetres, 0 where there is no return.
  cv::Mat depth_mm;
  /// Organized points in the optical frame, CV_32FC3, metres, NaN where there is no return.
  cv::Mat points;
  /// Ground truth per pixel, CV_16UC1: 0 for the room (table, floor, wall), i + 1 for
  /// `Scene::objects[i]`; from the noiseless render (a dropped return keeps its id).
  cv::Mat instance;
  /// Per scene object: pixels where it is the nearest surface / pixels its silhouette would
  /// cover with nothing in front, so 1 is fully visible and 0 hidden. 0 for absent objects.
  std::vector<double> visible_fraction;
};

/// Renders scenes by casting one ray per pixel against analytic shapes, with Lambert shading
/// and Kinect2-like noise. Deterministic: the same scene, seed and frame index give the same
/// frame. Not thread-safe per instance; use one per thread.
class Renderer {
 public:
  Renderer(CameraIntrinsics intrinsics, CameraPose pose, NoiseModel noise);

  /// Renders `scene`; `seed` and `frame_index` select the noise.
  RenderedFrame render(const Scene& scene, std::uint64_t seed, std::uint64_t frame_index) const;

  /// The same without any noise: exact depth, shading and silhouettes (for tests).
  RenderedFrame renderNoiseless(const Scene& scene) const;

  const CameraIntrinsics& intrinsics() const { return intrinsics_; }
  const Eigen::Isometry3d& worldToCamera() const { return world_to_camera_; }

 private:
  RenderedFrame renderImpl(const Scene& scene, bool noisy, std::uint64_t seed,
                           std::uint64_t frame_index) const;
  const RoomCache& roomHits(const Room& room) const;

  CameraIntrinsics intrinsics_;
  Eigen::Isometry3d world_to_camera_;
  NoiseModel noise_;
  mutable std::shared_ptr<const RoomCache> room_cache_;
};

}  // namespace anchorlab::sim
