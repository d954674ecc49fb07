#pragma once

#include <string>

#include <opencv2/core/mat.hpp>

namespace anchorlab::cloud {

/// What a quick look at a PCD file (its header and size, not its points) says about it as a
/// frame: empty `problem` when it may be played.
struct PcdFileCheck {
  /// Cloud size from the header (height 1: unorganized).
  int width = 0;
  int height = 0;
  /// Why it cannot be a frame ("truncated: 1200 of 40000 data bytes", "no rgb or rgba field",
  /// …), without the file name; empty when it may be one.
  std::string problem;
  /// The problem is that the cloud is unorganized (height 1).
  bool unorganized = false;
};

/// Reads the header of the PCD file `path` and checks, without decoding the points, that it is
/// an organized cloud (height > 1) with FLOAT32 x, y, z and a 4-byte rgb or rgba field, and that
/// the file holds all the data its header announces.
PcdFileCheck checkPcdFrameFile(const std::string& path);

/// Reads the PCD file `path` (ASCII, binary or binary compressed) as an organized XYZRGB or
/// XYZRGBA cloud: `points` CV_32FC3 (metres, as stored, NaN where x, y or z is not finite or
/// z ≤ 0) and `bgr` CV_8UC3 from the packed colour (alpha ignored). Returns "" on success, else
/// the problem (as in PcdFileCheck), and then leaves the outputs unspecified. PCL's own console
/// messages are silenced meanwhile, so the problem is said once.
std::string readPcdFrame(const std::string& path, cv::Mat& points, cv::Mat& bgr);

/// Depth along the optical axis from organized points: CV_16UC1, millimetres rounded, 0 where
/// there is no return (NaN or z ≤ 0), 65535 for anything farther than 65.535 m.
cv::Mat depthFromPoints(const cv::Mat& points);

}  // namespace anchorlab::cloud
