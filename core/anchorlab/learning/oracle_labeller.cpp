#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

#include <anchorlab/learning/oracle_labeller.hpp>

namespace anchorlab::learning {

OracleLabeller::OracleLabeller(Params params, anchoring::AnchoringSystem::Params anchoring,
                               std::shared_ptr<const anchoring::Matcher> candidate_matcher)
    : params_(params), anchoring_(anchoring), matcher_(std::move(candidate_matcher)) {
  if (params_.candidate_count < 1 || params_.frame_stride < 1 || !(params_.window_k_s > 0.0)) {
    throw std::invalid_argument("labeller needs ≥ 1 candidate, a stride ≥ 1 and a window > 0");
  }
}

OracleLabeller::Counts OracleLabeller::label(pipeline::PerceptSource& source, LabelStore& store,
                                             const std::string& session,
                                             pipeline::Reasoner* reasoner) const {
  anchoring::AnchoringSystem system(anchoring_, matcher_);
  source.rewind();
  std::map<std::string, std::string> anchor_of_truth;
  std::map<std::string, std::size_t> last_frame_of_truth;
  Counts counts;
  pipeline::PerceptFrame frame;
  for (std::size_t index = 0; source.next(frame); ++index) {
    ++counts.frames;
    std::vector<std::optional<std::string>> decided(frame.percepts.size());
    std::set<std::string> given;
    for (std::size_t p = 0; p < frame.percepts.size(); ++p) {
      const anchoring::Percept& percept = frame.percepts[p];
      if (!percept.truth_id) {
        continue;
      }
      const std::string& truth = *percept.truth_id;
      const auto known = anchor_of_truth.find(truth);
      const std::optional<std::string> true_anchor =
          known == anchor_of_truth.end() ? std::nullopt : std::optional(known->second);
      const auto last = last_frame_of_truth.find(truth);
      const bool unseen_before = last == last_frame_of_truth.end() || last->second + 1 < index;
      last_frame_of_truth[truth] = index;
      if (true_anchor && given.insert(*true_anchor).second) {
        decided[p] = true_anchor;
      }
      if (system.world().anchors().empty() ||
          (index % params_.frame_stride != 0 && !unseen_before)) {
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
      for (const anchoring::Candidate& candidate : shown) {
        const int label = true_anchor && candidate.anchor_id == *true_anchor ? 1 : 0;
        decision.candidates.push_back({candidate.anchor_id, candidate.similarities, label});
        counts.positives += static_cast<std::size_t>(label);
      }
      store.addDecision(decision);
      ++counts.decisions;
      counts.rows += decision.candidates.size();
      counts.reappearances += (unseen_before && true_anchor) ? 1 : 0;
    }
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
  return counts;
}

}  // namespace anchorlab::learning
