#include <anchorlab/learning/decision_kind.hpp>

namespace anchorlab::learning {

const char* decisionKindName(DecisionKind kind) {
  switch (kind) {
    case DecisionKind::kMergeSplit:
      return "merge-split";
    case DecisionKind::kMovedWhileHidden:
      return "moved-while-hidden";
    case DecisionKind::kReappearance:
      return "reappearance";
    case DecisionKind::kTwins:
      return "twins";
    case DecisionKind::kPartialOcclusion:
      return "partial-occlusion";
    case DecisionKind::kLightChange:
      return "light-change";
    case DecisionKind::kRoutine:
      break;
  }
  return "routine";
}

std::optional<DecisionKind> decisionKindFromName(const std::string& name) {
  for (const DecisionKind kind : kDecisionKinds) {
    if (name == decisionKindName(kind)) {
      return kind;
    }
  }
  return std::nullopt;
}

DecisionKind classifyDecision(const DecisionFacts& facts, const DecisionKindParams& params) {
  // Precedence: what most often breaks identity first. A merge hides the object inside another
  // object's segment, so its "reappearance" is really the split; an object moved while hidden is
  // the harder reappearance; twins and partial views make the attributes ambiguous while the
  // object stays in view; light changes only colour.
  if (facts.merge_or_split) {
    return DecisionKind::kMergeSplit;
  }
  if (facts.unseen_before) {
    return facts.moved_since_seen_m >= params.moved_m ? DecisionKind::kMovedWhileHidden
                                                      : DecisionKind::kReappearance;
  }
  if (facts.nearest_twin_m && *facts.nearest_twin_m <= params.twin_distance_m) {
    return DecisionKind::kTwins;
  }
  if (facts.visible_fraction < params.partial_visibility) {
    return DecisionKind::kPartialOcclusion;
  }
  return facts.light_changing ? DecisionKind::kLightChange : DecisionKind::kRoutine;
}

}  // namespace anchorlab::learning
