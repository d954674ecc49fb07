#pragma once

#include <cstddef>
#include <deque>

#include <anchorlab/anchoring/anchor.hpp>
#include <anchorlab/anchoring/percept.hpp>

#include <Eigen/Core>

namespace anchorlab::anchoring {

/// Where an anchor is expected at a given time from its own recent motion: a velocity fitted
/// to its newest observations, carried on after the last one and fading, so that an object that
/// rolls behind an occluder or merges with a neighbour's segment is looked for where it was
/// going, not where it was last seen. The reasoner's belief, where there is one, is the other
/// expectation (AnchoringSystem compares a percept with both).
class MotionModel {
 public:
  struct Params {
    /// Off: every anchor is expected where it was last seen (the paper's position similarity).
    bool enabled = true;
    /// Observations within this many seconds of the newest one give the velocity.
    double velocity_window_s = 0.3;
    /// Fewer observations, or a shorter span of time, give no velocity (zero): two noisy
    /// centroids a frame apart say nothing about motion.
    std::size_t min_observations = 4;
    double min_span_s = 0.1;
    /// Speeds above this (m/s) are clipped to it: a tabletop object moved by hand.
    double max_speed_m_s = 1.0;
    /// Speeds below this (m/s) count as standing still: noise of a centroid is about 2 mm a
    /// frame, which a fit over 0.3 s turns into a few cm/s.
    double min_speed_m_s = 0.03;
    /// After the last observation the expected motion fades with this time constant (s): an
    /// anchor unseen for Δt is expected v·τ·(1 − e^(−Δt/τ)) on, at most v·τ from where it was.
    double fade_s = 0.5;
    /// A segment counts as two merged objects when it is this much larger than the partner
    /// anchor's previous percept (sum of the box extents, as a factor).
    double merge_growth = 1.25;
    /// Margin around a merged segment's box within which a vanished anchor counts as inside
    /// it (metres).
    double merge_margin_m = 0.02;
  };

  /// With the default Params.
  MotionModel();
  explicit MotionModel(Params params) : params_(params) {}

  const Params& params() const { return params_; }

  /// The velocity (m/s, in the percepts' frame) of a least-squares line through the positions
  /// of `history` (oldest first) within velocity_window_s of its newest percept; zero when
  /// disabled, too few, too short or too slow.
  Eigen::Vector3d velocity(const std::deque<Percept>& history) const;

  /// Where `anchor` is expected at `time_s` from its motion: its newest percept's position
  /// carried on with its velocity, fading after the last observation. While merged
  /// (`anchor.merged_with`), the expectation stays inside `merged_box` (centre and extents of
  /// the partner's newest percept, metres) when one is given.
  Eigen::Vector3d expectedPosition(const Anchor& anchor, double time_s,
                                   const Percept* merged_box = nullptr) const;

  /// Whether `segment` (this frame's percept of another anchor, whose previous percept was
  /// `partner_before`) looks like two objects merged, with `expected_m` inside it: it grew by
  /// merge_growth and its box, widened by merge_margin_m, holds `expected_m`.
  bool mergedInto(const Eigen::Vector3d& expected_m, const Percept& segment,
                  const Percept& partner_before) const;
  /// Whether `expected_m` lies in `segment`'s box widened by merge_margin_m.
  bool insideBox(const Eigen::Vector3d& expected_m, const Percept& segment) const;

 private:
  Params params_;
};

}  // namespace anchorlab::anchoring
