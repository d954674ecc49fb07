#include <anchorlab/ui/anchor_trails.hpp>

namespace anchorlab::ui {

void AnchorTrails::add(const pipeline::Snapshot& snapshot) {
  if (any_ && snapshot.frame <= last_frame_) {
    trails_.clear();
  }
  any_ = true;
  last_frame_ = snapshot.frame;
  for (const pipeline::AnchorSummary& anchor : snapshot.anchors) {
    if (anchor.state == anchoring::AnchorState::kLost) {
      continue;
    }
    std::vector<Eigen::Vector3d>& trail = trails_[anchor.id];
    trail.push_back(anchor.position_m);
    if (trail.size() > length_) {
      trail.erase(trail.begin(), trail.begin() + static_cast<long>(trail.size() - length_));
    }
  }
}

void AnchorTrails::clear() {
  trails_.clear();
  any_ = false;
  last_frame_ = 0;
}

const std::vector<Eigen::Vector3d>& AnchorTrails::trail(const std::string& anchor_id) const {
  static const std::vector<Eigen::Vector3d> kNone;
  const auto found = trails_.find(anchor_id);
  return found == trails_.end() ? kNone : found->second;
}

}  // namespace anchorlab::ui
