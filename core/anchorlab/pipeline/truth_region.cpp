#include <algorithm>
#include <cmath>
#include <cstdint>

#include <anchorlab/pipeline/truth_region.hpp>

namespace anchorlab::pipeline {

std::map<std::string, TruthRegion> truthRegions(const cv::Mat& instance, const cv::Mat& points,
                                                const Eigen::Isometry3d& camera_to_target,
                                                const std::vector<std::string>& object_ids) {
  std::map<std::string, TruthRegion> regions;
  if (instance.empty() || instance.type() != CV_16UC1 || object_ids.empty()) {
    return regions;
  }
  const bool with_points = points.type() == CV_32FC3 && points.size() == instance.size();
  const std::size_t n = object_ids.size();
  // Per object: pixel bounds, pixel count, and the sum and count of its points with a return.
  std::vector<int> left(n, instance.cols), top(n, instance.rows), right(n, -1), bottom(n, -1);
  std::vector<int> pixels(n, 0), returns(n, 0);
  std::vector<Eigen::Vector3d> sum(n, Eigen::Vector3d::Zero());
  for (int v = 0; v < instance.rows; ++v) {
    const auto* ids = instance.ptr<std::uint16_t>(v);
    const auto* row = with_points ? points.ptr<cv::Vec3f>(v) : nullptr;
    for (int u = 0; u < instance.cols; ++u) {
      if (ids[u] == 0 || ids[u] > n) {
        continue;
      }
      const std::size_t i = ids[u] - 1u;
      left[i] = std::min(left[i], u);
      right[i] = std::max(right[i], u);
      top[i] = std::min(top[i], v);
      bottom[i] = std::max(bottom[i], v);
      ++pixels[i];
      if (row != nullptr && std::isfinite(row[u][2])) {
        sum[i] += Eigen::Vector3d(row[u][0], row[u][1], row[u][2]);
        ++returns[i];
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (pixels[i] == 0) {
      continue;
    }
    TruthRegion& region = regions[object_ids[i]];
    region.box = cv::Rect(left[i], top[i], right[i] - left[i] + 1, bottom[i] - top[i] + 1);
    region.pixels = pixels[i];
    if (returns[i] > 0) {
      region.centre_m = camera_to_target * (sum[i] / returns[i]);
    }
  }
  return regions;
}

}  // namespace anchorlab::pipeline
