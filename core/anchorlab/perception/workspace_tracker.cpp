#include <algorithm>

#include <anchorlab/perception/workspace_tracker.hpp>

namespace anchorlab::perception {

bool hasCameraPose(const sensing::RgbdFrame& frame) { return frame.target_frame != "camera"; }

std::pair<Eigen::Vector3d, double> upOf(const sensing::RgbdFrame& frame,
                                        const SupportParams& params) {
  if (hasCameraPose(frame)) {
    return {frame.camera_to_target.linear().transpose() * Eigen::Vector3d::UnitZ(),
            params.max_tilt_deg};
  }
  return {-Eigen::Vector3d::UnitY(), params.max_camera_pitch_deg};
}

SupportSurface WorkspaceTracker::estimate(const sensing::RgbdFrame& frame,
                                          const PlaneFinder& finder) {
  ++searches_;
  last_search_s_ = frame.time_s;
  const auto [up, tilt] = upOf(frame, params_);
  SupportSurface found = chooseSupport(finder.planes(frame, params_), up, tilt, params_);
  found.estimated_at_s = frame.time_s;
  return found;
}

const SupportSurface& WorkspaceTracker::update(const sensing::RgbdFrame& frame,
                                               const PlaneFinder& finder, bool* estimated) {
  if (current_ && frame.time_s < last_search_s_) {
    reset();
  }
  const double period =
      current_ && !current_->hasPlane() ? std::min(1.0, params_.reestimate_s) : params_.reestimate_s;
  const bool due = !current_ || frame.time_s - last_search_s_ >= period;
  if (estimated != nullptr) {
    *estimated = due;
  }
  if (!due) {
    return *current_;
  }
  SupportSurface found = estimate(frame, finder);
  if (!current_ || (!current_->hasPlane() && found.hasPlane())) {
    replacements_ += current_ ? 1 : 0;
    current_ = std::move(found);
    disagreements_ = 0;
  } else if (sameSupport(*current_, found, params_)) {
    disagreements_ = 0;  // the same surface: keep it exactly, so nothing jitters
  } else if (++disagreements_ >= std::max(1, params_.moved_confirmations)) {
    current_ = std::move(found);
    disagreements_ = 0;
    ++replacements_;
  }
  return *current_;
}

void WorkspaceTracker::reset() {
  current_.reset();
  disagreements_ = 0;
  last_search_s_ = 0.0;
}

}  // namespace anchorlab::perception
