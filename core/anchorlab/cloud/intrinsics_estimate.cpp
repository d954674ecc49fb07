#include <algorithm>
#include <cmath>
#include <limits>

#include <anchorlab/cloud/intrinsics_estimate.hpp>

namespace anchorlab::cloud {
namespace {

// Normal equations of a straight line y = slope·a + offset, in double: sums over the points.
struct LineFit {
  double n = 0, sa = 0, saa = 0, sy = 0, say = 0;

  void add(double a, double y) {
    n += 1;
    sa += a;
    saa += a * a;
    sy += y;
    say += a * y;
  }
  // False when the spread of `a` is too small for the slope to mean anything.
  bool solve(double& slope, double& offset) const {
    const double det = n * saa - sa * sa;
    if (n < 2 || !(det > 1e-12 * n * n)) {
      return false;
    }
    slope = (n * say - sa * sy) / det;
    offset = (sy - slope * sa) / n;
    return true;
  }
};

struct Fit {
  double fx = 0, cx = 0, fy = 0, cy = 0;
};

// One pass over the valid points; `bound_px` < ∞ keeps only those within it of `previous`.
bool fitOnce(const cv::Mat& points, const Fit* previous, double bound_px, Fit& fit,
             std::size_t& used, double& rms_px, std::size_t& valid) {
  LineFit fu, fv;
  valid = 0;
  for (int v = 0; v < points.rows; ++v) {
    const cv::Vec3f* row = points.ptr<cv::Vec3f>(v);
    for (int u = 0; u < points.cols; ++u) {
      const cv::Vec3f& p = row[u];
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]) || p[2] <= 0.f) {
        continue;
      }
      ++valid;
      const double a = static_cast<double>(p[0]) / p[2];
      const double b = static_cast<double>(p[1]) / p[2];
      if (previous != nullptr) {
        const double du = previous->fx * a + previous->cx - u;
        const double dv = previous->fy * b + previous->cy - v;
        if (du * du + dv * dv > bound_px * bound_px) {
          continue;
        }
      }
      fu.add(a, u);
      fv.add(b, v);
    }
  }
  if (fu.n < 100 || !fu.solve(fit.fx, fit.cx) || !fv.solve(fit.fy, fit.cy)) {
    return false;
  }
  used = static_cast<std::size_t>(fu.n);
  // Residual sum of squares from the normal equations would lose digits; a second pass keeps it
  // exact enough to report sub-millipixel fits.
  double sum = 0.0;
  for (int v = 0; v < points.rows; ++v) {
    const cv::Vec3f* row = points.ptr<cv::Vec3f>(v);
    for (int u = 0; u < points.cols; ++u) {
      const cv::Vec3f& p = row[u];
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]) || p[2] <= 0.f) {
        continue;
      }
      const double a = static_cast<double>(p[0]) / p[2];
      const double b = static_cast<double>(p[1]) / p[2];
      const double pu = previous ? previous->fx * a + previous->cx - u : 0.0;
      const double pv = previous ? previous->fy * b + previous->cy - v : 0.0;
      if (previous != nullptr && pu * pu + pv * pv > bound_px * bound_px) {
        continue;
      }
      const double du = fit.fx * a + fit.cx - u;
      const double dv = fit.fy * b + fit.cy - v;
      sum += du * du + dv * dv;
    }
  }
  rms_px = std::sqrt(sum / static_cast<double>(used));
  return true;
}

}  // namespace

IntrinsicsEstimate estimateIntrinsics(const cv::Mat& points) {
  IntrinsicsEstimate out;
  out.intrinsics.width = points.cols;
  out.intrinsics.height = points.rows;
  if (points.type() != CV_32FC3 || points.empty()) {
    return out;
  }
  Fit first;
  double rms = 0.0;
  std::size_t used = 0;
  if (!fitOnce(points, nullptr, std::numeric_limits<double>::infinity(), first, used, rms,
               out.valid_points)) {
    return out;
  }
  Fit second;
  const double bound = std::max(0.5, 3.0 * rms);
  std::size_t valid = 0;
  if (!fitOnce(points, &first, bound, second, used, rms, valid)) {
    return out;
  }
  out.ok = true;
  out.points_used = used;
  out.rms_px = rms;
  out.intrinsics.fx = second.fx;
  out.intrinsics.fy = second.fy;
  out.intrinsics.cx = second.cx;
  out.intrinsics.cy = second.cy;
  return out;
}

}  // namespace anchorlab::cloud
