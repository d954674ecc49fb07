#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <stdexcept>

#include <anchorlab/learning/oracle_labeller.hpp>

namespace anchorlab::learning {
namespace {

// What the labeller remembers of each ground-truth object between frames.
struct TruthTrack {
  std::size_t last_frame = 0;
  Eigen::Vector3d last_position_m = Eigen::Vector3d::Zero();
};

// The objects in a merge at one frame: those whose segment covered another object, those whose
// pixels were inside another object's segment, and those with two or more percepts (split).
std::set<std::string> objectsInMerges(const pipeline::PerceptFrame& frame) {
  std::set<std::string> merged;
  std::map<std::string, int> percepts_of;
  for (const anchoring::Percept& percept : frame.percepts) {
    if (!percept.truth_id) {
      continue;
    }
    if (++percepts_of[*percept.truth_id] > 1) {
      merged.insert(*percept.truth_id);
    }
    const auto covered = frame.truth_merged.find(percept.id);
    if (covered != frame.truth_merged.end() && !covered->second.empty()) {
      merged.insert(*percept.truth_id);
      merged.insert(covered->second.begin(), covered->second.end());
    }
  }
  return merged;
}

// Distance to the nearest anchor other than `except` with the percept's class and colour word.
std::optional<double> nearestTwin(const anchoring::AnchoringSystem& system,
                                  const anchoring::Percept& percept,
                                  const std::optional<std::string>& except) {
  std::optional<double> nearest;
  for (const anchoring::Anchor& anchor : system.world().anchors()) {
    if ((except && anchor.id == *except) || anchor.class_label != percept.class_label ||
        anchor.latest.color_word != percept.color_word) {
      continue;
    }
    const double distance = (anchor.position() - percept.position_m).norm();
    nearest = nearest ? std::min(*nearest, distance) : distance;
  }
  return nearest;
}

// FNV-1a: the same seed for a session on every platform (std::hash is not specified).
std::uint64_t hashText(const std::string& text) {
  std::uint64_t hash = 1469598103934665603ULL;
  for (const char c : text) {
    hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  }
  return hash;
}

bool inSpans(const std::vector<std::pair<double, double>>& spans, double time_s) {
  return std::any_of(spans.begin(), spans.end(), [time_s](const auto& span) {
    return time_s >= span.first && time_s <= span.second;
  });
}

}  // namespace

OracleLabeller::OracleLabeller(Params params, anchoring::AnchoringSystem::Params anchoring,
                               std::shared_ptr<const anchoring::Matcher> candidate_matcher)
    : params_(std::move(params)), anchoring_(anchoring), matcher_(std::move(candidate_matcher)) {
  if (params_.candidate_count < 1 || params_.routine_frame_stride < 1 ||
      !(params_.window_k_s > 0.0) || !(params_.max_negatives_per_positive >= 0.0)) {
    throw std::invalid_argument(
        "labeller needs ≥ 1 candidate, a stride ≥ 1, a window > 0 and a balance ratio ≥ 0");
  }
}

std::size_t OracleLabeller::balance(std::vector<Decision>& decisions,
                                    double max_negatives_per_positive, std::uint64_t seed) {
  if (!(max_negatives_per_positive > 0.0)) {
    return 0;
  }
  // (decision, candidate) of every negative row, and the positive count, per kind.
  std::map<std::string, std::vector<std::pair<std::size_t, std::size_t>>> negatives;
  std::map<std::string, std::size_t> positives;
  for (std::size_t d = 0; d < decisions.size(); ++d) {
    for (std::size_t c = 0; c < decisions[d].candidates.size(); ++c) {
      if (decisions[d].candidates[c].label == 1) {
        ++positives[decisions[d].kind];
      } else {
        negatives[decisions[d].kind].emplace_back(d, c);
      }
    }
  }
  std::mt19937_64 random(seed);
  std::set<std::pair<std::size_t, std::size_t>> dropped;
  for (auto& [kind, rows] : negatives) {
    const auto keep = static_cast<std::size_t>(
        std::floor(max_negatives_per_positive * static_cast<double>(positives[kind])));
    if (rows.size() <= keep) {
      continue;
    }
    // A seeded shuffle, so the same labels come from the same run on every machine.
    for (std::size_t i = rows.size() - 1; i > 0; --i) {
      std::swap(rows[i], rows[std::uniform_int_distribution<std::size_t>(0, i)(random)]);
    }
    dropped.insert(rows.begin() + static_cast<std::ptrdiff_t>(keep), rows.end());
  }
  std::vector<Decision> kept;
  for (std::size_t d = 0; d < decisions.size(); ++d) {
    Decision decision = std::move(decisions[d]);
    std::vector<Decision::Candidate> candidates;
    for (std::size_t c = 0; c < decision.candidates.size(); ++c) {
      if (dropped.count({d, c}) == 0) {
        candidates.push_back(std::move(decision.candidates[c]));
      }
    }
    decision.candidates = std::move(candidates);
    if (!decision.candidates.empty()) {
      kept.push_back(std::move(decision));
    }
  }
  decisions = std::move(kept);
  return dropped.size();
}

OracleLabeller::Counts OracleLabeller::label(pipeline::PerceptSource& source, LabelStore& store,
                                             const std::string& session,
                                             pipeline::Reasoner* reasoner) const {
  anchoring::AnchoringSystem system(anchoring_, matcher_);
  // The merge / split kind needs the truth objects each merged segment covers.
  source.setTruthDetail(true);
  source.rewind();
  std::map<std::string, std::string> anchor_of_truth;
  std::map<std::string, TruthTrack> tracks;
  std::set<std::string> merged_before;  // objects in a merge in the frame before
  std::vector<Decision> decisions;
  std::size_t reappearances = 0;
  Counts counts;
  pipeline::PerceptFrame frame;
  for (std::size_t index = 0; source.next(frame); ++index) {
    ++counts.frames;
    const std::set<std::string> merged_now = objectsInMerges(frame);
    std::vector<std::optional<std::string>> decided(frame.percepts.size());
    std::set<std::string> given;
    std::map<std::string, TruthTrack> seen_now;
    for (std::size_t p = 0; p < frame.percepts.size(); ++p) {
      const anchoring::Percept& percept = frame.percepts[p];
      if (!percept.truth_id) {
        continue;
      }
      const std::string& truth = *percept.truth_id;
      const auto known = anchor_of_truth.find(truth);
      const std::optional<std::string> true_anchor =
          known == anchor_of_truth.end() ? std::nullopt : std::optional(known->second);
      const auto track = tracks.find(truth);
      const bool first_sight = track == tracks.end();
      DecisionFacts facts;
      facts.merge_or_split = merged_now.count(truth) > 0 || merged_before.count(truth) > 0;
      facts.unseen_before = !first_sight && track->second.last_frame + 1 < index;
      if (facts.unseen_before) {
        facts.moved_since_seen_m = (percept.position_m - track->second.last_position_m).norm();
      }
      facts.nearest_twin_m = nearestTwin(system, percept, true_anchor);
      const auto visible = frame.truth_visibility.find(truth);
      facts.visible_fraction = visible == frame.truth_visibility.end() ? 1.0 : visible->second;
      facts.light_changing = inSpans(params_.light_changing_s, frame.time_s);
      const DecisionKind kind = classifyDecision(facts, params_.kinds);
      seen_now.emplace(truth, TruthTrack{index, percept.position_m});
      if (true_anchor && given.insert(*true_anchor).second) {
        decided[p] = true_anchor;
      }
      const bool sampled = kind != DecisionKind::kRoutine || first_sight ||
                           index % params_.routine_frame_stride == 0;
      if (system.world().anchors().empty() || !sampled) {
        continue;
      }
      // All anchors ranked, so the true one can be found beyond the first N as with the slider.
      std::vector<anchoring::Candidate> ranked = system.bestCandidates(
          percept, frame.time_s, system.world().anchors().size(), params_.window_k_s);
      std::vector<anchoring::Candidate> shown(
          ranked.begin(), ranked.begin() + static_cast<std::ptrdiff_t>(
                                               std::min(ranked.size(), params_.candidate_count)));
      if (true_anchor && std::none_of(shown.begin(), shown.end(),
                                      [&](const auto& c) { return c.anchor_id == *true_anchor; })) {
        for (const anchoring::Candidate& candidate :
             system.bestCandidates(percept, frame.time_s, system.world().anchors().size())) {
          if (candidate.anchor_id == *true_anchor) {
            shown.push_back(candidate);
          }
        }
      }
      if (shown.empty()) {
        continue;
      }
      Decision decision;
      decision.annotator = "oracle";
      decision.session = session;
      decision.frame_time_s = frame.time_s;
      decision.percept_id = percept.id;
      decision.k_s = params_.window_k_s;
      decision.kind = decisionKindName(kind);
      for (const anchoring::Candidate& candidate : shown) {
        const int label = true_anchor && candidate.anchor_id == *true_anchor ? 1 : 0;
        decision.candidates.push_back({candidate.anchor_id, candidate.similarities, label});
      }
      decisions.push_back(std::move(decision));
      reappearances += (facts.unseen_before && true_anchor) ? 1 : 0;
    }
    for (const auto& [truth, seen] : seen_now) {
      tracks[truth] = seen;
    }
    merged_before = merged_now;
    const anchoring::FrameDecision applied = system.commit(frame.percepts, frame.time_s, decided);
    if (reasoner) {
      for (const auto& [anchor_id, belief] : reasoner->update(system.world(), frame.time_s)) {
        system.track(anchor_id, belief);
      }
    }
    for (std::size_t p = 0; p < frame.percepts.size(); ++p) {
      if (frame.percepts[p].truth_id && !decided[p]) {
        anchor_of_truth.emplace(*frame.percepts[p].truth_id, applied.anchor_of_percept[p]);
      }
    }
  }
  counts.negatives_dropped =
      balance(decisions, params_.max_negatives_per_positive, params_.seed ^ hashText(session));
  counts.reappearances = reappearances;
  for (const Decision& decision : decisions) {
    store.addDecision(decision);
    ++counts.decisions;
    ++counts.decisions_by_kind[decision.kind];
    counts.rows += decision.candidates.size();
    for (const Decision::Candidate& candidate : decision.candidates) {
      counts.positives += static_cast<std::size_t>(candidate.label);
    }
  }
  return counts;
}

}  // namespace anchorlab::learning
