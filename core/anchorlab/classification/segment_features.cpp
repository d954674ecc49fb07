#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include <anchorlab/classification/segment_features.hpp>

namespace anchorlab::classification {
namespace {

using anchoring::HsvBins;

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

void checkInput(const ClassifierInput& input) {
  if (input.bgr_patch.empty() || input.bgr_patch.type() != CV_8UC3) {
    throw std::runtime_error("segment features need a CV_8UC3 BGR patch");
  }
  if (input.mask_patch.type() != CV_8UC1 || input.mask_patch.size() != input.bgr_patch.size()) {
    throw std::runtime_error("segment features need a CV_8UC1 mask of the patch's size");
  }
  if (!input.attributes) {
    throw std::runtime_error("segment features need the segment's attributes (its 3-D size)");
  }
  if (!input.attributes->size_m.allFinite()) {
    throw std::runtime_error("segment features need a finite 3-D size");
  }
}

// The fraction of set mask pixels among the pixels of rows (or columns) [begin, end).
double bandFill(const cv::Mat& mask, int begin, int end, bool rows) {
  if (end <= begin) {
    return 0.0;
  }
  const cv::Mat band = rows ? mask.rowRange(begin, end) : mask.colRange(begin, end);
  return static_cast<double>(cv::countNonZero(band)) / static_cast<double>(band.total());
}

}  // namespace

const std::vector<std::string>& featureNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = {"extent_0_m",  "extent_1_m",  "extent_2_m",  "ratio_1_0",
                                  "ratio_2_0",   "size_z_m",    "mask_fill",   "aspect_2d",
                                  "fill_top",    "fill_middle", "fill_bottom", "fill_left",
                                  "fill_centre", "fill_right",  "hue_cos_sat", "hue_sin_sat",
                                  "sat_mean",    "sat_std",     "value_mean",  "value_std"};
    for (int i = 0; i < HsvBins::kHue; ++i) {
      n.push_back("hue_" + std::to_string(i));
    }
    for (int i = 0; i < HsvBins::kSaturation; ++i) {
      n.push_back("sat_" + std::to_string(i));
    }
    for (int i = 0; i < HsvBins::kValue; ++i) {
      n.push_back("value_" + std::to_string(i));
    }
    for (int i = 0; i < HsvBins::kCount; ++i) {
      n.push_back("hist_" + std::to_string(i));
    }
    return n;
  }();
  return names;
}

std::vector<float> segmentFeatures(const ClassifierInput& input) {
  checkInput(input);
  const cv::Mat& mask = input.mask_patch;
  const int pixels = cv::countNonZero(mask);
  if (pixels == 0) {
    throw std::runtime_error("segment features need a mask with at least one pixel set");
  }
  std::vector<float> f;
  f.reserve(kFeatureCount);

  // Shape: the 3-D box, sorted so the features do not depend on the object's yaw.
  const Eigen::Vector3d size = input.attributes->size_m.cwiseMax(0.0);
  std::array<double, 3> extents{size.x(), size.y(), size.z()};
  std::sort(extents.begin(), extents.end(), std::greater<>());
  f.insert(f.end(), {static_cast<float>(extents[0]), static_cast<float>(extents[1]),
                     static_cast<float>(extents[2])});
  f.push_back(extents[0] > 0 ? static_cast<float>(extents[1] / extents[0]) : 0.0f);
  f.push_back(extents[0] > 0 ? static_cast<float>(extents[2] / extents[0]) : 0.0f);
  f.push_back(static_cast<float>(size.z()));

  // Shape in the image: how the silhouette fills its box, overall and per third.
  f.push_back(static_cast<float>(pixels) / static_cast<float>(mask.total()));
  f.push_back(static_cast<float>(mask.cols) / static_cast<float>(mask.rows));
  for (bool rows : {true, false}) {
    const int length = rows ? mask.rows : mask.cols;
    for (int third = 0; third < 3; ++third) {
      f.push_back(
          static_cast<float>(bandFill(mask, third * length / 3, (third + 1) * length / 3, rows)));
    }
  }

  // Colour statistics over the masked pixels.
  cv::Mat bgr_float;
  input.bgr_patch.convertTo(bgr_float, CV_32FC3, 1.0 / 255.0);
  cv::Mat hsv;
  cv::cvtColor(bgr_float, hsv, cv::COLOR_BGR2HSV);
  double cos_sum = 0, sin_sum = 0, s_sum = 0, s_sq = 0, v_sum = 0, v_sq = 0;
  std::vector<anchoring::Hsv> colours;
  colours.reserve(static_cast<std::size_t>(pixels));
  for (int r = 0; r < mask.rows; ++r) {
    const std::uint8_t* inside = mask.ptr<std::uint8_t>(r);
    const cv::Vec3f* row = hsv.ptr<cv::Vec3f>(r);
    for (int c = 0; c < mask.cols; ++c) {
      if (!inside[c]) {
        continue;
      }
      const double h = row[c][0], s = row[c][1], v = row[c][2];
      cos_sum += std::cos(h * kDegToRad) * s;
      sin_sum += std::sin(h * kDegToRad) * s;
      s_sum += s;
      s_sq += s * s;
      v_sum += v;
      v_sq += v * v;
      colours.push_back({h, s, v});
    }
  }
  const double n = pixels;
  const double s_mean = s_sum / n;
  const double v_mean = v_sum / n;
  f.push_back(static_cast<float>(cos_sum / n));
  f.push_back(static_cast<float>(sin_sum / n));
  f.push_back(static_cast<float>(s_mean));
  f.push_back(static_cast<float>(std::sqrt(std::max(0.0, s_sq / n - s_mean * s_mean))));
  f.push_back(static_cast<float>(v_mean));
  f.push_back(static_cast<float>(std::sqrt(std::max(0.0, v_sq / n - v_mean * v_mean))));

  // The histogram, its three marginals first (trees split on them far more easily).
  const anchoring::ColorHistogram& own = input.attributes->color_histogram;
  const anchoring::ColorHistogram histogram =
      own.size() == static_cast<std::size_t>(HsvBins::kCount)
          ? own
          : anchoring::histogramFromPixels(colours);
  std::array<float, HsvBins::kHue> hue{};
  std::array<float, HsvBins::kSaturation> saturation{};
  std::array<float, HsvBins::kValue> value{};
  for (int h = 0; h < HsvBins::kHue; ++h) {
    for (int s = 0; s < HsvBins::kSaturation; ++s) {
      for (int v = 0; v < HsvBins::kValue; ++v) {
        const float bin = histogram[static_cast<std::size_t>(
            (h * HsvBins::kSaturation + s) * HsvBins::kValue + v)];
        hue[static_cast<std::size_t>(h)] += bin;
        saturation[static_cast<std::size_t>(s)] += bin;
        value[static_cast<std::size_t>(v)] += bin;
      }
    }
  }
  f.insert(f.end(), hue.begin(), hue.end());
  f.insert(f.end(), saturation.begin(), saturation.end());
  f.insert(f.end(), value.begin(), value.end());
  f.insert(f.end(), histogram.begin(), histogram.end());
  return f;
}

}  // namespace anchorlab::classification
