#include <algorithm>
#include <cmath>

#include <anchorlab/perception/segmenter.hpp>

namespace anchorlab::perception {

SegmentationResult Segmenter::segmentWithin(const sensing::RgbdFrame& frame,
                                            const SupportSurface& support) const {
  SegmentationResult result = segment(frame);
  const auto outside = [&](const Segment& segment) {
    std::size_t inside = 0;
    std::size_t valid = 0;
    for (const int index : segment.pixel_indices) {
      const cv::Vec3f& q = frame.points.at<cv::Vec3f>(index / frame.points.cols,
                                                       index % frame.points.cols);
      if (std::isfinite(q[2])) {
        ++valid;
        inside += support.contains(Eigen::Vector3d(q[0], q[1], q[2])) ? 1 : 0;
      }
    }
    return 2 * inside <= valid;
  };
  result.segments.erase(
      std::remove_if(result.segments.begin(), result.segments.end(), outside),
      result.segments.end());
  return result;
}

}  // namespace anchorlab::perception
