#include <algorithm>

#include <anchorlab/anchoring/anchor_expectations.hpp>
#include <anchorlab/anchoring/similarity.hpp>

namespace anchorlab::anchoring {
namespace {

// Σ w exp(-‖p - y‖) over a belief's particles: a percept near any mode of a multi-modal belief
// scores as that mode's weight says, where the mean may lie between the modes, near nothing.
double particleSimilarity(const TrackBelief& belief, const Eigen::Vector3d& y_m) {
  double similarity = 0.0;
  double total = 0.0;
  for (const WeightedPosition& particle : belief.particles) {
    similarity += particle.weight * positionSimilarity(particle.position_m, y_m);
    total += particle.weight;
  }
  return total > 0.0 ? similarity / total : positionSimilarity(belief.mean_m, y_m);
}

}  // namespace

AnchorExpectations::AnchorExpectations(const PermanentWorldModel& world, const MotionModel& motion,
                                       double time_s, bool position_from_particles)
    : world_(world),
      position_from_particles_(position_from_particles),
      motion_enabled_(motion.params().enabled) {
  const std::vector<Anchor>& anchors = world.anchors();
  from_motion_.reserve(anchors.size());
  for (const Anchor& anchor : anchors) {
    const Anchor* partner = anchor.merged_with ? world.find(*anchor.merged_with) : nullptr;
    from_motion_.push_back(
        motion.expectedPosition(anchor, time_s, partner ? &partner->latest : nullptr));
  }
}

double AnchorExpectations::positionSimilarity(std::size_t a, const Eigen::Vector3d& y_m) const {
  const double from_motion = anchoring::positionSimilarity(from_motion_[a], y_m);
  const Anchor& anchor = world_.anchors()[a];
  if (anchor.state != AnchorState::kTracked || !anchor.belief) {
    return from_motion;
  }
  const TrackBelief& belief = *anchor.belief;
  const double from_belief = position_from_particles_ && !belief.particles.empty()
                                 ? particleSimilarity(belief, y_m)
                                 : anchoring::positionSimilarity(belief.mean_m, y_m);
  // Without the motion model a tracked anchor is where the inference system believes it is, as
  // in the paper; with it, the last-seen motion is a second explanation of where it went.
  return motion_enabled_ ? std::max(from_motion, from_belief) : from_belief;
}

}  // namespace anchorlab::anchoring
