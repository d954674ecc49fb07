#pragma once

#include <cstddef>

#include <opencv2/core/mat.hpp>

#include <anchorlab/sensing/camera_intrinsics.hpp>

namespace anchorlab::cloud {

/// Pinhole intrinsics recovered from an organized cloud, and how well they explain it.
struct IntrinsicsEstimate {
  /// width/height always set; fx, fy, cx, cy zero when `ok` is false.
  sensing::CameraIntrinsics intrinsics;
  /// False when too few valid points (< 100) or too narrow a spread of them to fit.
  bool ok = false;
  /// Points the final fit used (the valid ones within the outlier bound).
  std::size_t points_used = 0;
  /// Valid points (finite, z > 0) in the cloud.
  std::size_t valid_points = 0;
  /// Root-mean-square reprojection residual over the points used, pixels (u and v together).
  double rms_px = 0.0;
};

/// Least-squares fit of u = fx·x/z + cx and v = fy·y/z + cy over the valid points of an
/// organized cloud (CV_32FC3, optical frame, metres, NaN where no return), each point at its
/// pixel (u, v). A first fit over every valid point, then a second over those within
/// max(0.5 px, 3 × rms) of it, so a few flying pixels do not pull the result.
IntrinsicsEstimate estimateIntrinsics(const cv::Mat& points);

}  // namespace anchorlab::cloud
