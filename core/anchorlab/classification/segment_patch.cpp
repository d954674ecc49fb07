#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include <anchorlab/classification/segment_patch.hpp>

namespace anchorlab::classification {

SegmentPatch cutSegmentPatch(const cv::Mat& bgr, const cv::Mat& mask, int margin_px) {
  if (bgr.type() != CV_8UC3 || mask.type() != CV_8UC1 || bgr.size() != mask.size()) {
    throw std::invalid_argument(
        "a segment patch needs a CV_8UC3 image and a CV_8UC1 mask of one size");
  }
  const cv::Rect tight = cv::boundingRect(mask);
  if (tight.empty()) {
    throw std::invalid_argument("a segment patch needs a mask with at least one pixel set");
  }
  const int margin = std::max(0, margin_px);
  const cv::Rect box = cv::Rect(tight.x - margin, tight.y - margin, tight.width + 2 * margin,
                                tight.height + 2 * margin) &
                       cv::Rect(0, 0, bgr.cols, bgr.rows);
  SegmentPatch patch;
  patch.box = box;
  patch.bgr = bgr(box).clone();
  patch.mask = cv::Mat::zeros(box.size(), CV_8UC1);
  patch.mask.setTo(255, mask(box));
  return patch;
}

}  // namespace anchorlab::classification
