#include <cmath>
#include <stdexcept>

#include <anchorlab/perception/segmentation_quality.hpp>

namespace anchorlab::perception {

double SegmentationQuality::foundFraction() const {
  return expected == 0 ? 1.0 : static_cast<double>(found) / static_cast<double>(expected);
}

double SegmentationQuality::meanIou() const {
  return found == 0 ? 0.0 : iou_sum / static_cast<double>(found);
}

SegmentationQuality& SegmentationQuality::operator+=(const SegmentationQuality& other) {
  frames += other.frames;
  expected += other.expected;
  found += other.found;
  split += other.split;
  missed += other.missed;
  poor += other.poor;
  merged += other.merged;
  spurious += other.spurious;
  segments += other.segments;
  iou_sum += other.iou_sum;
  return *this;
}

namespace {

bool hasReturn(const cv::Mat& points, int index) {
  return std::isfinite(points.at<cv::Vec3f>(index / points.cols, index % points.cols)[2]);
}

// The segment's pixels per instance id: [0] the background, [i + 1] truth object i.
std::vector<std::size_t> pixelsPerInstance(const sensing::FrameTruth& truth,
                                           const Segment& segment) {
  std::vector<std::size_t> counts(truth.object_ids.size() + 1, 0);
  for (const int index : segment.pixel_indices) {
    const std::uint16_t id =
        truth.instance.at<std::uint16_t>(index / truth.instance.cols, index % truth.instance.cols);
    if (id < counts.size()) {
      ++counts[id];
    }
  }
  return counts;
}

// The object with the most pixels in `counts`, or −1 when none has any.
int majorityOf(const std::vector<std::size_t>& counts) {
  std::size_t best = 0;
  for (std::size_t id = 1; id < counts.size(); ++id) {
    if (counts[id] > counts[best]) {
      best = id;
    }
  }
  return best == 0 ? -1 : static_cast<int>(best) - 1;
}

}  // namespace

int majorityObject(const sensing::FrameTruth& truth, const Segment& segment) {
  return majorityOf(pixelsPerInstance(truth, segment));
}

std::vector<int> coveredObjects(const sensing::FrameTruth& truth, const Segment& segment,
                                double min_fraction) {
  const std::vector<std::size_t> counts = pixelsPerInstance(truth, segment);
  const int majority = majorityOf(counts);
  const double needed = min_fraction * static_cast<double>(segment.pixel_indices.size());
  std::vector<int> covered;
  for (std::size_t id = 1; id < counts.size(); ++id) {
    const int object = static_cast<int>(id) - 1;
    if (object != majority && counts[id] > 0 && static_cast<double>(counts[id]) >= needed) {
      covered.push_back(object);
    }
  }
  return covered;
}

SegmentationQuality scoreSegmentation(const sensing::RgbdFrame& frame,
                                      const std::vector<Segment>& segments,
                                      const QualityParams& params) {
  const sensing::FrameTruth& truth = frame.truth;
  if (truth.empty() || truth.instance.empty()) {
    throw std::invalid_argument("segmentation quality needs a frame with ground truth");
  }
  const std::size_t objects = truth.object_ids.size();
  // Pixels of each object that have a return: all any depth segmentation can find.
  std::vector<std::size_t> object_pixels(objects, 0);
  const int total = truth.instance.rows * truth.instance.cols;
  for (int index = 0; index < total; ++index) {
    const std::uint16_t id =
        truth.instance.at<std::uint16_t>(index / truth.instance.cols, index % truth.instance.cols);
    if (id > 0 && id <= objects && hasReturn(frame.points, index)) {
      ++object_pixels[id - 1];
    }
  }
  // overlap[s][o]: pixels of segment s showing object o.
  std::vector<std::vector<std::size_t>> overlap(segments.size(), std::vector<std::size_t>(objects));
  SegmentationQuality quality;
  quality.frames = 1;
  quality.segments = segments.size();
  for (std::size_t s = 0; s < segments.size(); ++s) {
    std::size_t background = 0;
    for (const int index : segments[s].pixel_indices) {
      const std::uint16_t id = truth.instance.at<std::uint16_t>(index / truth.instance.cols,
                                                                index % truth.instance.cols);
      if (id > 0 && id <= objects) {
        ++overlap[s][id - 1];
      } else {
        ++background;
      }
    }
    std::size_t held = 0;
    for (std::size_t o = 0; o < objects; ++o) {
      held += object_pixels[o] > 0 &&
                      overlap[s][o] >= params.min_share * static_cast<double>(object_pixels[o])
                  ? 1
                  : 0;
    }
    quality.merged += held >= 2 ? 1 : 0;
    quality.spurious += 2 * background > segments[s].pixel_indices.size() ? 1 : 0;
  }
  for (std::size_t o = 0; o < objects; ++o) {
    if (object_pixels[o] == 0 || o >= truth.visible_fraction.size() ||
        truth.visible_fraction[o] < params.min_visible_fraction) {
      continue;
    }
    ++quality.expected;
    std::size_t holders = 0;
    std::size_t holder = 0;
    for (std::size_t s = 0; s < segments.size(); ++s) {
      if (overlap[s][o] >= params.min_share * static_cast<double>(object_pixels[o])) {
        ++holders;
        holder = s;
      }
    }
    if (holders == 0) {
      ++quality.missed;
    } else if (holders > 1) {
      ++quality.split;
    } else {
      const double intersection = static_cast<double>(overlap[holder][o]);
      const double iou = intersection / (static_cast<double>(object_pixels[o]) +
                                         segments[holder].pixel_indices.size() - intersection);
      if (iou >= params.min_iou) {
        ++quality.found;
        quality.iou_sum += iou;
      } else {
        ++quality.poor;
      }
    }
  }
  return quality;
}

}  // namespace anchorlab::perception
