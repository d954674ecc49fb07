#include <anchorlab/anchoring/anchoring_system.hpp>
#include <anchorlab/pipeline/snapshot.hpp>

namespace anchorlab::pipeline {

Snapshot makeSnapshot(const anchoring::AnchoringSystem& system,
                      const std::vector<anchoring::Percept>& percepts,
                      const anchoring::FrameDecision& decision, std::size_t frame_total) {
  Snapshot snapshot;
  snapshot.frame = decision.frame;
  snapshot.frame_total = frame_total;
  snapshot.time_s = decision.time_s;
  snapshot.matcher = system.matcher().description();
  for (std::size_t i = 0; i < percepts.size(); ++i) {
    snapshot.percepts.push_back({percepts[i].id, percepts[i].truth_id,
                                 decision.anchor_of_percept[i], decision.events[i].action,
                                 percepts[i].size_m});
  }
  for (const anchoring::Anchor& anchor : system.world().anchors()) {
    AnchorSummary summary;
    summary.id = anchor.id;
    summary.class_label = anchor.class_label;
    summary.color_word = anchor.latest.color_word;
    summary.state = anchor.state;
    summary.position_m = anchor.position();
    summary.size_m = anchor.latest.size_m;
    summary.created_s = anchor.created_s;
    summary.last_observed_s = anchor.last_observed_s;
    summary.observation_count = anchor.observation_count;
    summary.belief = anchor.belief;
    summary.merged_with = anchor.merged_with;
    snapshot.anchors.push_back(std::move(summary));
  }
  snapshot.events = decision.events;
  return snapshot;
}

}  // namespace anchorlab::pipeline
