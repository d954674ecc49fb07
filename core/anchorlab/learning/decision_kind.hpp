#pragma once

#include <array>
#include <optional>
#include <string>

namespace anchorlab::learning {

/// What kind of moment a labelled decision was, decided from the simulator's truth. The hard
/// kinds are the moments that decide identity; `kRoutine` is everything else (an object seen a
/// fraction of a second ago, where it was).
enum class DecisionKind {
  /// The frame after the object's segment also covered another object, or the object's own
  /// pixels were inside another object's segment (it comes back out of a merge); or the object
  /// gets two or more percepts in this frame (a split).
  kMergeSplit,
  /// A reappearance at least `moved_m` from where the object was last seen.
  kMovedWhileHidden,
  /// The object was unseen (no percept) for at least one frame before.
  kReappearance,
  /// Another anchor of the same class and colour word is within `twin_distance_m`.
  kTwins,
  /// Less than `partial_visibility` of the object's silhouette is in view.
  kPartialOcclusion,
  /// The scenario's light is changing.
  kLightChange,
  kRoutine,
};

/// Every kind, in precedence order (the first that applies is the decision's kind).
constexpr std::array<DecisionKind, 7> kDecisionKinds = {
    DecisionKind::kMergeSplit, DecisionKind::kMovedWhileHidden, DecisionKind::kReappearance,
    DecisionKind::kTwins,      DecisionKind::kPartialOcclusion, DecisionKind::kLightChange,
    DecisionKind::kRoutine};

/// "merge-split", "moved-while-hidden", "reappearance", "twins", "partial-occlusion",
/// "light-change", "routine": the names the label store holds.
const char* decisionKindName(DecisionKind kind);
/// The kind named `name`, or nullopt (e.g. "unknown", the kind of older stores' decisions).
std::optional<DecisionKind> decisionKindFromName(const std::string& name);

/// What the truth says of one decision (one percept of one object in one frame).
struct DecisionFacts {
  /// Merged or split now or in the frame before (see DecisionKind::kMergeSplit).
  bool merge_or_split = false;
  /// The object had no percept in the frame before (and was seen at some time before that).
  bool unseen_before = false;
  /// Distance from where the object was last seen to its percept now, metres (reappearances).
  double moved_since_seen_m = 0.0;
  /// Distance to the nearest other anchor of the same class and colour word, metres; nullopt
  /// when there is none.
  std::optional<double> nearest_twin_m;
  /// Fraction of the object's silhouette in view, [0, 1] (1 when the input does not know).
  double visible_fraction = 1.0;
  /// The light is changing at the frame's time.
  bool light_changing = false;
};

/// Thresholds of the kinds.
struct DecisionKindParams {
  /// A reappearance this far or farther from where the object was last seen moved while hidden.
  double moved_m = 0.05;
  /// A same-class, same-colour anchor this close is a twin.
  double twin_distance_m = 0.20;
  /// Below this visible fraction an object is partly occluded.
  double partial_visibility = 0.7;
};

/// The first kind of kDecisionKinds whose condition holds of `facts`.
DecisionKind classifyDecision(const DecisionFacts& facts, const DecisionKindParams& params = {});

}  // namespace anchorlab::learning
