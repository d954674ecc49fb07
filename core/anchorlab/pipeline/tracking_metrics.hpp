#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace anchorlab::pipeline {

struct Snapshot;

/// One hypothesis of a frame, as a tracker reports it: a percept with the anchor it became.
struct TrackHypothesis {
  /// The hypothesis (track) id: the anchor the percept was given. Empty: a detection with no
  /// track, always a false positive.
  std::string track_id;
  /// The ground-truth object the percept's segment mostly shows, if any.
  std::optional<std::string> truth_id;
};

/// The standard multi-object-tracking figures of a run. Counts are detections summed over
/// frames unless named otherwise; ratios are 0 when their denominator is 0.
struct TrackingResult {
  std::size_t frames = 0;
  /// Σ_t g_t: ground-truth objects over all frames.
  std::size_t ground_truth = 0;
  /// Σ_t: hypotheses (percepts) over all frames.
  std::size_t hypotheses = 0;
  /// CLEAR-MOT: object–hypothesis correspondences made (Σ_t c_t).
  std::size_t matches = 0;
  /// CLEAR-MOT: ground-truth objects without a correspondence (FN, Σ_t m_t).
  std::size_t misses = 0;
  /// CLEAR-MOT: hypotheses without a correspondence (FP, Σ_t fp_t).
  std::size_t false_positives = 0;
  /// CLEAR-MOT mismatches: an object matched to another hypothesis than the one it was last
  /// matched to, however many frames ago (IDSW, Σ_t mme_t).
  std::size_t id_switches = 0;
  /// Interruptions of a ground-truth trajectory: over the frames in which the object is ground
  /// truth, each run of unmatched frames that lies between two matched frames.
  std::size_t fragmentations = 0;
  /// 1 − (FN + FP + IDSW) / GT; may be negative.
  double mota = 0.0;
  /// Ristani et al.: identity true positives, false positives and false negatives under the
  /// one-to-one truth ↔ track assignment that maximises IDTP.
  std::size_t idtp = 0;
  std::size_t idfp = 0;
  std::size_t idfn = 0;
  /// IDTP / (IDTP + IDFP), IDTP / (IDTP + IDFN), 2 IDTP / (2 IDTP + IDFP + IDFN).
  double idp = 0.0;
  double idr = 0.0;
  double idf1 = 0.0;
  /// Ground-truth trajectories (objects ground truth in at least one frame) and tracks.
  std::size_t truth_trajectories = 0;
  std::size_t track_trajectories = 0;
  /// Trajectories matched in ≥ mostly_tracked_fraction of their ground-truth frames, in less
  /// than mostly_lost_fraction of them, and the rest.
  std::size_t mostly_tracked = 0;
  std::size_t partially_tracked = 0;
  std::size_t mostly_lost = 0;
  /// The truth ↔ track assignment behind IDF1 (pairs with at least one common frame), by
  /// truth id.
  std::map<std::string, std::string> track_of_truth;
};

/// CLEAR-MOT (Bernardin & Stiefelhagen 2008) and identity measures (Ristani et al. 2016) of a
/// run, fed frame by frame. The correspondence of an object and a hypothesis in a frame is
/// mask overlap, as in MOTS: the hypothesis's percept has the object as truth_id (its segment
/// is mostly that object). There is no distance, so no MOTP.
class TrackingMetrics {
 public:
  struct Params {
    /// An object is ground truth in a frame when at least this fraction of its silhouette is
    /// in view (the oracle segmenter's default), or when a percept of the frame shows it.
    double min_visible_fraction = 0.3;
    /// Mostly tracked: matched in at least this fraction of its ground-truth frames.
    double mostly_tracked_fraction = 0.8;
    /// Mostly lost: matched in less than this fraction of its ground-truth frames.
    double mostly_lost_fraction = 0.2;
  };

  TrackingMetrics();
  explicit TrackingMetrics(Params params);

  /// Adds one frame: `visibility` maps each object of the scene to its visible fraction
  /// (may be empty, e.g. for recorded percepts), `hypotheses` are the frame's percepts.
  void addFrame(const std::map<std::string, double>& visibility,
                const std::vector<TrackHypothesis>& hypotheses);
  /// The same from a snapshot's truth_visibility and percepts.
  void addFrame(const Snapshot& snapshot);

  /// The objects that count as ground truth in a frame of `visibility` and `hypotheses`.
  std::vector<std::string> groundTruthOf(const std::map<std::string, double>& visibility,
                                         const std::vector<TrackHypothesis>& hypotheses) const;

  /// The figures of the frames added so far (solves the IDF1 assignment).
  TrackingResult result() const;

  const Params& params() const { return params_; }

 private:
  struct TruthState {
    std::size_t frames = 0;
    std::size_t matched_frames = 0;
    /// The hypothesis it was last matched to (for switches), and in the previous frame.
    std::optional<std::string> last_track;
    bool matched_in_previous_frame = false;
    /// Unmatched since its last match (a fragmentation if it is matched again).
    bool interrupted = false;
  };

  Params params_;
  TrackingResult counts_;
  std::map<std::string, TruthState> truths_;
  /// Frames each track was reported in (IDF1's hypothesis trajectory lengths).
  std::map<std::string, std::size_t> track_frames_;
  /// Frames in which a track corresponded to an object, by (truth, track).
  std::map<std::pair<std::string, std::string>, std::size_t> common_frames_;
};

}  // namespace anchorlab::pipeline
