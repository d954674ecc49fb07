#pragma once

#include <cstddef>
#include <vector>

#include <anchorlab/anchoring/motion_model.hpp>
#include <anchorlab/anchoring/permanent_world_model.hpp>

#include <Eigen/Core>

namespace anchorlab::anchoring {

/// Where every anchor of a world model is expected at one instant, and how near a percept's
/// position is to that. Two expectations are kept: the anchor's own motion (MotionModel: where
/// it was going when last seen, inside the merged segment while merged), and, for a tracked
/// anchor, the inference system's belief (which knows what carries a hidden object: a cup, a
/// hand). A percept near either is near the anchor, so the position similarity is the larger
/// of the two.
class AnchorExpectations {
 public:
  /// `world` must outlive this object and not change while it is used.
  /// `position_from_particles`: a tracked anchor's belief is compared particle by particle
  /// (the weight-averaged exp(−L2)) instead of by its mean.
  AnchorExpectations(const PermanentWorldModel& world, const MotionModel& motion, double time_s,
                     bool position_from_particles);

  /// Where `world.anchors()[a]` is expected from its motion, metres.
  const Eigen::Vector3d& fromMotion(std::size_t a) const { return from_motion_[a]; }

  /// The position similarity (in [0, 1]) of a percept at `y_m` to `world.anchors()[a]`: the
  /// larger of exp(−‖y − motion expectation‖) and, for a tracked anchor, the belief's (the
  /// belief's alone when the motion model is off).
  double positionSimilarity(std::size_t a, const Eigen::Vector3d& y_m) const;

 private:
  const PermanentWorldModel& world_;
  bool position_from_particles_;
  bool motion_enabled_;
  std::vector<Eigen::Vector3d> from_motion_;
};

}  // namespace anchorlab::anchoring
