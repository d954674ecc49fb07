#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include <anchorlab/pipeline/snapshot.hpp>

#include <Eigen/Core>

namespace anchorlab::ui {

/// Where each anchor was in the last few frames, for the short trails of the map and 3-D views.
/// Fed one snapshot at a time in frame order; a snapshot with an earlier frame than the last
/// (a restart, a step back) starts the trails over.
class AnchorTrails {
 public:
  /// Positions kept per anchor, newest last.
  static constexpr std::size_t kDefaultLength = 45;

  explicit AnchorTrails(std::size_t length = kDefaultLength) : length_(length) {}

  /// Appends every observed or tracked anchor's position (lost anchors do not move).
  void add(const pipeline::Snapshot& snapshot);
  /// Forgets every trail.
  void clear();
  /// The trail of `anchor_id`, oldest first; empty if unknown.
  const std::vector<Eigen::Vector3d>& trail(const std::string& anchor_id) const;
  /// Every trail by anchor id.
  const std::map<std::string, std::vector<Eigen::Vector3d>>& all() const { return trails_; }

 private:
  std::size_t length_;
  std::size_t last_frame_ = 0;
  bool any_ = false;
  std::map<std::string, std::vector<Eigen::Vector3d>> trails_;
};

}  // namespace anchorlab::ui
