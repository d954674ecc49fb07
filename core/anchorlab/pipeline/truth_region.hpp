#pragma once

#include <limits>
#include <map>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace anchorlab::pipeline {

/// Where a ground-truth object is in one frame, from the simulator's instance image.
struct TruthRegion {
  /// Bounding box of the object's visible pixels, pixels.
  cv::Rect box;
  /// Visible pixels.
  int pixels = 0;
  /// Mean of the object's visible points with a depth return, target frame, metres (what a
  /// perfect segment's position would be); NaN when none of its pixels has a return.
  Eigen::Vector3d centre_m = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
};

/// The region of every object of `object_ids` with at least one pixel in `instance` (CV_16UC1,
/// 0 background, i + 1 for object_ids[i]); `points` (CV_32FC3, optical frame, metres, NaN
/// without a return, same size, may be empty) give the centres, moved by `camera_to_target`.
/// One pass over the image.
std::map<std::string, TruthRegion> truthRegions(const cv::Mat& instance, const cv::Mat& points,
                                                const Eigen::Isometry3d& camera_to_target,
                                                const std::vector<std::string>& object_ids);

}  // namespace anchorlab::pipeline
