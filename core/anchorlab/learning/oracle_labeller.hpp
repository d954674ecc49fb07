#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <anchorlab/anchoring/anchoring_system.hpp>
#include <anchorlab/learning/decision_kind.hpp>
#include <anchorlab/learning/label_store.hpp>
#include <anchorlab/pipeline/percept_source.hpp>
#include <anchorlab/pipeline/reasoner.hpp>

namespace anchorlab::learning {

/// Labels acquire / re-acquire decisions as a person in the annotation view would, with the
/// simulator's ground truth as the person: for a percept, the candidates are the best N anchors
/// by the current matcher among those last seen within [t − k, t] (the view's list and time
/// slider), plus the true anchor if the list missed it (the person would slide k to find it);
/// the true anchor is labelled 1, every other candidate 0, and with no true anchor all are 0.
/// The decision is then applied — re-acquire the true anchor, or acquire — so the world model
/// grows as an annotator's would, whatever the matcher thought.
///
/// Every decision gets a kind from the truth (DecisionKind, classifyDecision). Sampling leans
/// toward the hard kinds: every decision of a hard kind, and of an object's first sight, is
/// labelled; routine ones only on every `routine_frame_stride`-th frame. Then, per kind, the
/// classes are balanced: when a kind has more negative rows than `max_negatives_per_positive`
/// times its positive rows, a seeded subsample of its negative rows is kept (the positive rows
/// all stay); a decision left without candidates is dropped.
class OracleLabeller {
 public:
  struct Params {
    /// Candidates shown per decision.
    std::size_t candidate_count = 3;
    /// The time slider: anchors last seen within this many seconds are candidates.
    double window_k_s = 10.0;
    /// Routine decisions are labelled on every `routine_frame_stride`-th frame only (≥ 1).
    std::size_t routine_frame_stride = 10;
    /// Thresholds of the decision kinds.
    DecisionKindParams kinds;
    /// Spans of stream time [start, end] (seconds) in which the light is changing; decisions
    /// inside one are of kind light-change (unless a kind before it applies).
    std::vector<std::pair<double, double>> light_changing_s;
    /// Class balance per kind: at most this many negative rows per positive row (> 0); 0 turns
    /// balancing off.
    double max_negatives_per_positive = 1.0;
    /// Seed of the balancing subsample (mixed with the session's name).
    std::uint64_t seed = 1;
  };

  /// What one run added.
  struct Counts {
    std::size_t frames = 0;
    std::size_t decisions = 0;
    std::size_t rows = 0;
    std::size_t positives = 0;
    /// Decisions on an object seen again after at least one frame unseen.
    std::size_t reappearances = 0;
    /// Negative rows the balancing left out.
    std::size_t negatives_dropped = 0;
    /// Decisions stored, by kind name.
    std::map<std::string, std::size_t> decisions_by_kind;
  };

  /// `candidate_matcher` ranks the candidates (the matcher the view would show scores of).
  /// Throws std::invalid_argument for no candidates, a stride of 0, a window ≤ 0 or a negative
  /// balance ratio.
  OracleLabeller(Params params, anchoring::AnchoringSystem::Params anchoring,
                 std::shared_ptr<const anchoring::Matcher> candidate_matcher);

  /// Plays `source` from its start and adds its decisions to `store`, annotator "oracle",
  /// session `session`, each in its own transaction once the source has ended. Percepts
  /// without a ground-truth id are anchored but not labelled. With `reasoner`, it steps after
  /// every frame and its beliefs track the anchors not observed, as in a run: the candidates'
  /// similarities are then those the running system compares (a hidden object where the
  /// reasoner believes it is).
  Counts label(pipeline::PerceptSource& source, LabelStore& store, const std::string& session,
               pipeline::Reasoner* reasoner = nullptr) const;

  /// Keeps, per kind, at most `max_negatives_per_positive` negative rows per positive row by a
  /// seeded subsample of the negative rows, in place; drops decisions left without candidates.
  /// Returns the number of negative rows dropped. 0 or less keeps everything.
  static std::size_t balance(std::vector<Decision>& decisions, double max_negatives_per_positive,
                             std::uint64_t seed);

 private:
  Params params_;
  anchoring::AnchoringSystem::Params anchoring_;
  std::shared_ptr<const anchoring::Matcher> matcher_;
};

}  // namespace anchorlab::learning
