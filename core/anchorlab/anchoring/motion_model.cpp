#include <algorithm>
#include <cmath>

#include <anchorlab/anchoring/motion_model.hpp>

namespace anchorlab::anchoring {
namespace {

double extentSum(const Percept& percept) {
  return percept.size_m.sum();
}

}  // namespace

MotionModel::MotionModel() : MotionModel(Params{}) {}

Eigen::Vector3d MotionModel::velocity(const std::deque<Percept>& history) const {
  if (!params_.enabled || history.empty()) {
    return Eigen::Vector3d::Zero();
  }
  const double newest_s = history.back().time_s;
  std::size_t first = history.size();
  while (first > 0 && history[first - 1].time_s >= newest_s - params_.velocity_window_s) {
    --first;
  }
  const std::size_t count = history.size() - first;
  if (count < std::max<std::size_t>(params_.min_observations, 2) ||
      newest_s - history[first].time_s < params_.min_span_s) {
    return Eigen::Vector3d::Zero();
  }
  // Least squares of position over time, per axis: the slope is the velocity. A fit over the
  // window, not the last step, because one centroid is a few millimetres off and 33 ms apart.
  double mean_t = 0.0;
  Eigen::Vector3d mean_p = Eigen::Vector3d::Zero();
  for (std::size_t i = first; i < history.size(); ++i) {
    mean_t += history[i].time_s;
    mean_p += history[i].position_m;
  }
  mean_t /= static_cast<double>(count);
  mean_p /= static_cast<double>(count);
  double spread = 0.0;
  Eigen::Vector3d covariance = Eigen::Vector3d::Zero();
  for (std::size_t i = first; i < history.size(); ++i) {
    const double dt = history[i].time_s - mean_t;
    spread += dt * dt;
    covariance += dt * (history[i].position_m - mean_p);
  }
  if (!(spread > 0.0)) {
    return Eigen::Vector3d::Zero();
  }
  Eigen::Vector3d v = covariance / spread;
  const double speed = v.norm();
  if (!std::isfinite(speed) || speed < params_.min_speed_m_s) {
    return Eigen::Vector3d::Zero();
  }
  if (speed > params_.max_speed_m_s) {
    v *= params_.max_speed_m_s / speed;
  }
  return v;
}

Eigen::Vector3d MotionModel::expectedPosition(const Anchor& anchor, double time_s,
                                              const Percept* merged_box) const {
  const Eigen::Vector3d& last = anchor.latest.position_m;
  if (!params_.enabled) {
    return last;
  }
  const double dt = std::max(0.0, time_s - anchor.last_observed_s);
  // The integral of v·e^(−t/τ): what the anchor was doing carries on, but less and less, so a
  // long spell unseen does not send the expectation off the table.
  const double travel_s =
      params_.fade_s > 0.0 ? params_.fade_s * (1.0 - std::exp(-dt / params_.fade_s)) : 0.0;
  Eigen::Vector3d expected = last + anchor.velocity_m_s * travel_s;
  if (merged_box) {
    // Merged into another anchor's segment: wherever it goes, it is somewhere in that segment.
    const Eigen::Vector3d half = merged_box->size_m / 2.0;
    expected =
        expected.cwiseMax(merged_box->position_m - half).cwiseMin(merged_box->position_m + half);
  }
  return expected;
}

bool MotionModel::insideBox(const Eigen::Vector3d& expected_m, const Percept& segment) const {
  const Eigen::Vector3d reach =
      segment.size_m / 2.0 + Eigen::Vector3d::Constant(params_.merge_margin_m);
  return ((expected_m - segment.position_m).cwiseAbs().array() <= reach.array()).all();
}

bool MotionModel::mergedInto(const Eigen::Vector3d& expected_m, const Percept& segment,
                             const Percept& partner_before) const {
  if (!params_.enabled) {
    return false;
  }
  // A segment that holds two objects is larger than either was: growth tells a merge from an
  // object that merely passes behind another (whose segment keeps its size).
  return extentSum(segment) >= params_.merge_growth * extentSum(partner_before) &&
         insideBox(expected_m, segment);
}

}  // namespace anchorlab::anchoring
