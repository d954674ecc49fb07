#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <anchorlab/anchoring/anchoring_event.hpp>
#include <anchorlab/anchoring/global_assignment.hpp>
#include <anchorlab/anchoring/matcher.hpp>
#include <anchorlab/anchoring/motion_model.hpp>
#include <anchorlab/anchoring/permanent_world_model.hpp>

namespace anchorlab::anchoring {

class AnchorExpectations;

/// Acquire / re-acquire on the permanent world model, with one matcher and a global decision
/// per frame.
class AnchoringSystem {
 public:
  struct Params {
    PermanentWorldModel::Params world;
    /// How many candidates `bestCandidates` returns by default.
    std::size_t candidate_count = 3;
    /// A tracked anchor's position similarity: the weight-averaged exp(-L2) over its belief's
    /// particles (true), or exp(-L2) to the belief's mean as in the paper (false).
    bool position_from_particles = true;
    /// A tracked anchor's time similarity: from the time of its belief (true: the inference
    /// system keeps it up to date) or from its last observation (false).
    bool tracked_time_from_belief = false;
    /// Where an anchor is expected now from its own motion, and when an unseen one counts as
    /// merged into another's segment.
    MotionModel::Params motion;
  };

  /// `matcher` must not be null.
  AnchoringSystem(Params params, std::shared_ptr<const Matcher> matcher);

  /// Matches the frame's percepts (all stamped `time_s`, which must not go back in time)
  /// against every anchor, decides globally, acquires and re-acquires, and settles the states.
  /// Throws std::invalid_argument for an invalid percept, before changing anything.
  FrameDecision process(const std::vector<Percept>& percepts, double time_s);

  /// Applies decisions taken outside the matcher — a person annotating, the simulator's
  /// labeller: percept i re-acquires anchor `anchor_of_percept[i]` when it is set, else it is
  /// acquired as a new anchor. Re-acquire events carry the pair's similarities and the
  /// matcher's score. Throws std::invalid_argument, before changing anything, for an invalid
  /// percept, sizes that differ, an unknown anchor, or one anchor given twice.
  FrameDecision commit(const std::vector<Percept>& percepts, double time_s,
                       const std::vector<std::optional<std::string>>& anchor_of_percept);

  /// Replaces the matcher; the next frame uses it.
  void setMatcher(std::shared_ptr<const Matcher> matcher);
  const Matcher& matcher() const { return *matcher_; }

  /// The permanent world model.
  const PermanentWorldModel& world() const { return world_; }
  /// Track functionality: the inference system's belief about a not-observed anchor.
  void track(const std::string& anchor_id, const TrackBelief& belief);
  /// A person's correction from the next frame on: anchor `from` is `into`
  /// (PermanentWorldModel::mergeInto).
  void mergeAnchor(const std::string& from, const std::string& into) {
    world_.mergeInto(from, into);
  }

  /// The best `count` anchors for `percept` at `time_s`, best score first, with their
  /// similarities. With `window_k_s`, only anchors last seen within [time_s − k, time_s].
  std::vector<Candidate> bestCandidates(const Percept& percept, double time_s, std::size_t count,
                                        std::optional<double> window_k_s = std::nullopt) const;

  /// Frames processed so far.
  std::size_t frameCount() const { return frame_count_; }

 private:
  Params params_;
  std::shared_ptr<const Matcher> matcher_;
  PermanentWorldModel world_;
  MotionModel motion_;
  std::vector<ObservationFeatures> validatedFeatures(const std::vector<Percept>& percepts,
                                                     double time_s) const;
  /// Acquires or re-acquires every percept as `chosen` says, records the events, settles.
  FrameDecision apply(const std::vector<Percept>& percepts, double time_s,
                      const std::vector<std::optional<Candidate>>& chosen,
                      const std::vector<std::optional<Candidate>>& rejected,
                      const AnchorExpectations& expectations,
                      const std::vector<bool>& merged_segment);
  /// After a frame's decisions: the velocity of every observed anchor (kept for those in
  /// `in_merged_segments`), and which unseen ones are merged into an observed one's segment.
  /// `anchors_before`: anchors before the frame.
  void updateMotion(const AnchorExpectations& expectations, double time_s,
                    std::size_t anchors_before, const std::set<std::string>& in_merged_segments);
  /// The observed anchor whose segment holds `expected_m`, where the unseen `anchor` is
  /// expected: for a new merge the segment must also have grown (MotionModel::mergedInto).
  std::optional<std::string> mergePartner(const Anchor& anchor, const Eigen::Vector3d& expected_m,
                                          double time_s) const;

  std::size_t frame_count_ = 0;
  double last_time_s_ = -1e300;
  // Per-frame buffers kept between frames: a frame of 20 × 500 pairs needs about 1 MB, and
  // allocating it anew each frame cost more than the matching itself (page faults).
  std::vector<SimilarityVector> pair_vectors_;
  cv::Mat pair_rows_;
  std::vector<double> pair_scores_;
  std::vector<ScoredPair> pairs_;
};

}  // namespace anchorlab::anchoring
