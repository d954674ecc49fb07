#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <anchorlab/common/atomic_file.hpp>
#include <anchorlab/common/error.hpp>
#include <anchorlab/learning/decision_boundary.hpp>

namespace anchorlab::learning {
namespace {

// Room around the plot for the title, the axis labels and the tick values, pixels.
constexpr int kLeft = 70;
constexpr int kRight = 20;
constexpr int kTop = 50;
constexpr int kBottom = 60;
const cv::Scalar kInk(0, 0, 0);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

bool inUnit(double value) {
  return value >= 0.0 && value <= 1.0;
}

}  // namespace

DecisionBoundary::DecisionBoundary(Params params) : params_(params) {
  const Params& p = params_;
  if (!inUnit(p.fixed_similarity) || !inUnit(p.position_min) || !inUnit(p.position_max) ||
      !inUnit(p.time_min) || !inUnit(p.time_max) || !(p.position_min < p.position_max) ||
      !(p.time_min < p.time_max) || p.plot_px < 50 || !(p.score_scale > 0.0)) {
    throw std::invalid_argument(
        "decision boundary: similarities and ranges in [0, 1] with min < max, a plot of ≥ 50 px "
        "and a score scale > 0");
  }
}

cv::Mat DecisionBoundary::scores(const anchoring::Matcher& matcher) const {
  const int n = params_.plot_px;
  std::vector<anchoring::SimilarityVector> grid;
  grid.reserve(static_cast<std::size_t>(n) * static_cast<std::size_t>(n));
  for (int row = 0; row < n; ++row) {
    // Pixel centres, so both ends of each range are half a pixel inside.
    const double time = params_.time_max - (row + 0.5) / n * (params_.time_max - params_.time_min);
    for (int col = 0; col < n; ++col) {
      const double position =
          params_.position_min + (col + 0.5) / n * (params_.position_max - params_.position_min);
      anchoring::SimilarityVector v{};
      v[static_cast<std::size_t>(anchoring::Feature::kClass)] = params_.fixed_similarity;
      v[static_cast<std::size_t>(anchoring::Feature::kColor)] = params_.fixed_similarity;
      v[static_cast<std::size_t>(anchoring::Feature::kSize)] = params_.fixed_similarity;
      v[static_cast<std::size_t>(anchoring::Feature::kPosition)] = position;
      v[static_cast<std::size_t>(anchoring::Feature::kTime)] = time;
      grid.push_back(v);
    }
  }
  std::vector<double> values;
  matcher.scoreBatch(anchoring::featureRows(grid, matcher.featureSet()), values);
  cv::Mat result(n, n, CV_64F);
  for (int row = 0; row < n; ++row) {
    for (int col = 0; col < n; ++col) {
      result.at<double>(row, col) = values[static_cast<std::size_t>(row * n + col)];
    }
  }
  return result;
}

cv::Mat DecisionBoundary::draw(const anchoring::Matcher& matcher, const std::string& title) const {
  const int n = params_.plot_px;
  const cv::Mat score = scores(matcher);
  cv::Mat image(kTop + n + kBottom, kLeft + n + kRight, CV_8UC3, cv::Scalar(255, 255, 255));
  for (int row = 0; row < n; ++row) {
    for (int col = 0; col < n; ++col) {
      const double s = score.at<double>(row, col);
      const double strength = std::min(1.0, std::abs(s) / params_.score_scale);
      // From near-white at the boundary to saturated green (match) or red (no match), BGR.
      const cv::Vec3d pale(240, 240, 240);
      const cv::Vec3d full = s > 0.0 ? cv::Vec3d(60, 170, 60) : cv::Vec3d(70, 70, 210);
      const cv::Vec3d colour = pale + (full - pale) * strength;
      image.at<cv::Vec3b>(kTop + row, kLeft + col) = cv::Vec3b(
          cv::saturate_cast<unsigned char>(colour[0]), cv::saturate_cast<unsigned char>(colour[1]),
          cv::saturate_cast<unsigned char>(colour[2]));
    }
  }
  // The 0 contour: pixels whose right or lower neighbour has the other sign.
  for (int row = 0; row < n; ++row) {
    for (int col = 0; col < n; ++col) {
      const bool match = score.at<double>(row, col) > 0.0;
      const bool right = col + 1 < n && (score.at<double>(row, col + 1) > 0.0) != match;
      const bool below = row + 1 < n && (score.at<double>(row + 1, col) > 0.0) != match;
      if (right || below) {
        cv::circle(image, {kLeft + col, kTop + row}, 1, kInk, cv::FILLED);
      }
    }
  }
  cv::rectangle(image, {kLeft, kTop}, {kLeft + n - 1, kTop + n - 1}, kInk, 1);
  char text[64];
  for (int i = 0; i <= 10; ++i) {
    const double x = params_.position_min + i * (params_.position_max - params_.position_min) / 10;
    const int px = kLeft + static_cast<int>(std::lround(i * (n - 1) / 10.0));
    cv::line(image, {px, kTop + n - 1}, {px, kTop + n + 4}, kInk, 1);
    std::snprintf(text, sizeof text, "%.2f", x);
    cv::putText(image, text, {px - 14, kTop + n + 18}, kFont, 0.35, kInk, 1, cv::LINE_AA);
    const double y = params_.time_min + i * (params_.time_max - params_.time_min) / 10;
    const int py = kTop + n - 1 - static_cast<int>(std::lround(i * (n - 1) / 10.0));
    cv::line(image, {kLeft - 5, py}, {kLeft, py}, kInk, 1);
    std::snprintf(text, sizeof text, "%.2f", y);
    cv::putText(image, text, {kLeft - 40, py + 4}, kFont, 0.35, kInk, 1, cv::LINE_AA);
  }
  cv::putText(image, "position similarity", {kLeft + n / 2 - 70, kTop + n + 42}, kFont, 0.5, kInk,
              1, cv::LINE_AA);
  // The y label written sideways: drawn horizontally, then rotated into place.
  cv::Mat label(20, 130, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(label, "time similarity", {2, 15}, kFont, 0.5, kInk, 1, cv::LINE_AA);
  cv::rotate(label, label, cv::ROTATE_90_COUNTERCLOCKWISE);
  label.copyTo(image(cv::Rect(4, kTop + n / 2 - 65, label.cols, label.rows)));
  cv::putText(image, title, {8, 18}, kFont, 0.4, kInk, 1, cv::LINE_AA);
  std::snprintf(text, sizeof text, "class, colour, size = %.2f; green: match; black: score 0",
                params_.fixed_similarity);
  cv::putText(image, text, {8, 38}, kFont, 0.4, kInk, 1, cv::LINE_AA);
  return image;
}

void DecisionBoundary::writePng(const anchoring::Matcher& matcher, const std::string& title,
                                const std::string& path) const {
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", draw(matcher, title), png)) {
    throw InputError(path + ": could not encode the picture as PNG");
  }
  writeFileAtomically(path, std::string(png.begin(), png.end()));
}

}  // namespace anchorlab::learning
