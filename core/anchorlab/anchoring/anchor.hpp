#pragma once

#include <cstddef>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include <anchorlab/anchoring/percept.hpp>

#include <Eigen/Core>

namespace anchorlab::anchoring {

/// What the system knows of an anchor at the current frame.
enum class AnchorState {
  kObserved,  ///< a percept was matched to it in this frame
  kTracked,   ///< not observed, but the inference system holds a belief about it
  kLost       ///< neither observed nor tracked
};

/// "observed", "tracked" or "lost".
const char* anchorStateName(AnchorState state);

/// One particle of a belief: where it puts the object, and its normalised weight.
struct WeightedPosition {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  double weight = 0.0;
};

/// A relation the inference system believes holds of an anchor, e.g. under(block-3, cup-2)
/// with probability 0.91.
struct RelationBelief {
  /// The relation's name ("under", "occluded_by") and its two arguments, the first the anchor.
  std::string relation;
  std::string subject;
  std::string object;
  /// The weight of the particles where it holds.
  double probability = 0.0;

  /// "under(block-3, cup-2)".
  std::string text() const { return relation + "(" + subject + ", " + object + ")"; }
};

/// The inference system's belief about an anchor that is not observed (track functionality).
struct TrackBelief {
  /// Stream time of the belief, seconds.
  double time_s = 0.0;
  /// Weighted mean of the particles' positions, metres.
  Eigen::Vector3d mean_m = Eigen::Vector3d::Zero();
  /// Per-axis weighted standard deviation of the particles' positions, metres.
  Eigen::Vector3d stddev_m = Eigen::Vector3d::Zero();
  /// Number of particles behind the belief.
  std::size_t particle_count = 0;
  /// Weighted covariance of the particles' positions, m².
  Eigen::Matrix3d covariance_m2 = Eigen::Matrix3d::Zero();
  /// The particles themselves (those that place the object), weights summing to 1: a belief
  /// may have several modes (under cup 1 or cup 2), which the mean alone hides.
  std::vector<WeightedPosition> particles;
  /// The relations believed of the anchor, most probable first.
  std::vector<RelationBelief> relations;
};

/// A persistent symbolic representation of one object: the permanent world model holds one per
/// object ever acquired.
struct Anchor {
  /// `<class>-<n>`, n counting per class from 1 (e.g. "cup-2").
  std::string id;
  /// Class of the percept that created the anchor.
  std::string class_label;
  /// Stream times, seconds.
  double created_s = 0.0;
  double last_observed_s = 0.0;
  AnchorState state = AnchorState::kObserved;
  /// Number of frames in which a percept was matched to the anchor (acquire included).
  std::size_t observation_count = 0;
  /// The newest percept; its attributes are what percepts are compared with.
  Percept latest;
  /// The newest percepts, oldest first, at most the store's history length (latest included).
  std::deque<Percept> history;
  /// Set while the anchor is tracked.
  std::optional<TrackBelief> belief;
  /// Velocity fitted to the newest observations (MotionModel), m/s in the percepts' frame;
  /// zero when standing still or unknown. Kept, not updated, while the anchor is unseen.
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();
  /// Set while the anchor is unseen because its segment merged with another anchor's (two
  /// touching objects segmented as one): that anchor's id. Cleared when it is observed again or
  /// leaves the merged segment.
  std::optional<std::string> merged_with;

  /// Where the anchor is believed to be: the belief's mean while tracked, else the newest
  /// percept's position (metres).
  Eigen::Vector3d position() const;
  /// Whether the anchor was last observed within [time_s − k_s, time_s].
  bool lastSeenWithin(double time_s, double k_s) const {
    return last_observed_s >= time_s - k_s && last_observed_s <= time_s;
  }
};

}  // namespace anchorlab::anchoring
