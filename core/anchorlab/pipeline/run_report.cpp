#include <algorithm>
#include <cstdio>
#include <sstream>

#include <anchorlab/common/version.hpp>
#include <anchorlab/pipeline/run_report.hpp>
#include <anchorlab/pipeline/snapshot_json.hpp>

namespace anchorlab::pipeline {

using nlohmann::json;

namespace {

json trackingJson(const TrackingResult& r, const TrackingMetrics::Params& params) {
  return {{"min_visible_fraction", params.min_visible_fraction},
          {"frames", r.frames},
          {"ground_truth", r.ground_truth},
          {"hypotheses", r.hypotheses},
          {"matches", r.matches},
          {"misses", r.misses},
          {"false_positives", r.false_positives},
          {"id_switches", r.id_switches},
          {"fragmentations", r.fragmentations},
          {"mota", r.mota},
          {"idtp", r.idtp},
          {"idfp", r.idfp},
          {"idfn", r.idfn},
          {"idp", r.idp},
          {"idr", r.idr},
          {"idf1", r.idf1},
          {"truth_trajectories", r.truth_trajectories},
          {"track_trajectories", r.track_trajectories},
          {"mostly_tracked", r.mostly_tracked},
          {"partially_tracked", r.partially_tracked},
          {"mostly_lost", r.mostly_lost},
          {"track_of_truth", r.track_of_truth}};
}

}  // namespace

RunReportBuilder::RunReportBuilder(const PerceptSource& source, TrackingMetrics::Params tracking)
    : input_kind_(source.kind()),
      input_perception_(source.perception()),
      input_name_(source.name()),
      input_frames_(source.frameCount()),
      truth_ids_(source.truthIds()),
      tracking_(tracking) {
  summary_.truth_objects = truth_ids_.size();
}

void RunReportBuilder::addFrame(const Snapshot& snapshot) {
  matcher_ = snapshot.matcher;
  reasoner_ = snapshot.reasoner;
  summary_.skipped_frames = snapshot.skipped_frames;
  if (snapshot.workspace) {
    if (!workspace_ || workspace_->estimated_at_s != snapshot.workspace->estimated_at_s ||
        workspace_->base != snapshot.workspace->base) {
      ++summary_.workspace_estimates;
    }
    workspace_ = snapshot.workspace;
    summary_.workspace = workspace_->description;
  }
  hidden_.addFrame(snapshot);
  if (!truth_ids_.empty()) {
    tracking_.addFrame(snapshot);
  }
  for (const PerceptOutcome& outcome : snapshot.percepts) {
    ++summary_.percepts;
    if (!outcome.truth_id) {
      continue;
    }
    const std::string& object = *outcome.truth_id;
    std::map<std::string, std::size_t>& counts = anchor_counts_of_truth_[object];
    if (outcome.action == anchoring::AnchoringAction::kAcquire && !counts.empty()) {
      ++summary_.spurious_acquisitions;
    }
    const auto last_frame = last_frame_of_truth_.find(object);
    if (last_frame != last_frame_of_truth_.end() && last_frame->second + 1 < snapshot.frame) {
      // Seen again after at least one frame unseen.
      ++(last_anchor_of_truth_[object] == outcome.anchor_id ? summary_.reacquired_after_unseen
                                                            : summary_.not_reacquired_after_unseen);
    }
    last_frame_of_truth_[object] = snapshot.frame;
    const auto last = last_anchor_of_truth_.find(object);
    if (last != last_anchor_of_truth_.end() && last->second != outcome.anchor_id) {
      ++summary_.identity_switches;
    }
    last_anchor_of_truth_[object] = outcome.anchor_id;
    ++counts[outcome.anchor_id];
  }
  for (const anchoring::AnchoringEvent& event : snapshot.events) {
    events_.push_back(eventJson(event));
    if (event.action == anchoring::AnchoringAction::kAcquire) {
      ++summary_.acquires;
    } else if (event.action == anchoring::AnchoringAction::kReacquire) {
      ++summary_.reacquires;
    } else {
      ++summary_.tracks;
    }
  }
  frames_.push_back(frameJson(snapshot, truth_ids_));
  ++summary_.frames;
  summary_.anchors = snapshot.anchors.size();
  summary_.fragmented_objects = 0;
  summary_.consistent_percepts = 0;
  for (const auto& [object, counts] : anchor_counts_of_truth_) {
    summary_.fragmented_objects += counts.size() > 1 ? 1 : 0;
    std::size_t most = 0;
    for (const auto& entry : counts) {
      most = std::max(most, entry.second);
    }
    summary_.consistent_percepts += most;
  }
}

RunSummary RunReportBuilder::summary() const {
  RunSummary summary = summary_;
  summary.hidden_spells = hidden_.spells();
  if (!truth_ids_.empty()) {
    summary.tracking = tracking_.result();
  }
  return summary;
}

json RunReportBuilder::report() const {
  json summary = {{"frames", summary_.frames},
                  {"percepts", summary_.percepts},
                  {"anchors", summary_.anchors},
                  {"acquires", summary_.acquires},
                  {"reacquires", summary_.reacquires},
                  {"truth_objects", summary_.truth_objects},
                  {"identity_switches", summary_.identity_switches},
                  {"fragmented_objects", summary_.fragmented_objects},
                  {"consistent_percepts", summary_.consistent_percepts},
                  {"reacquired_after_unseen", summary_.reacquired_after_unseen},
                  {"not_reacquired_after_unseen", summary_.not_reacquired_after_unseen},
                  {"spurious_acquisitions", summary_.spurious_acquisitions},
                  {"tracks", summary_.tracks},
                  {"skipped_frames", summary_.skipped_frames},
                  {"workspace_estimates", summary_.workspace_estimates},
                  {"hidden", hiddenSpellsJson(hidden_.spells())}};
  if (!truth_ids_.empty()) {
    summary["tracking"] = trackingJson(tracking_.result(), tracking_.params());
  }
  return {{"schema", "anchorlab-run-report"},
          {"version", 1},
          {"anchorlab_version", versionString()},
          {"input",
           {{"kind", input_kind_},
            {"perception", input_perception_},
            {"source", input_name_},
            {"frames", input_frames_},
            {"truth_ids", truth_ids_}}},
          {"matcher", matcher_},
          {"reasoner", reasoner_},
          {"workspace", workspace_ ? workspaceJson(*workspace_) : json(nullptr)},
          {"frames", frames_},
          {"events", events_},
          {"queries", queries_},
          {"summary", std::move(summary)}};
}

std::string formatSummary(const RunSummary& summary) {
  std::ostringstream text;
  text << summary.frames << " frames, " << summary.percepts << " percepts, " << summary.anchors
       << " anchors (" << summary.acquires << " acquire, " << summary.reacquires << " re-acquire)";
  if (summary.truth_objects > 0) {
    text << "; truth: " << summary.truth_objects << " objects, " << summary.identity_switches
         << " identity switches, " << summary.fragmented_objects << " fragmented, "
         << summary.consistent_percepts << "/" << summary.percepts << " percepts consistent, "
         << summary.reacquired_after_unseen << " of "
         << summary.reacquired_after_unseen + summary.not_reacquired_after_unseen
         << " reappearances re-acquired, " << summary.spurious_acquisitions
         << " spurious acquisitions";
  }
  if (summary.tracks > 0) {
    text << "; " << summary.tracks << " tracking spells";
  }
  if (summary.skipped_frames > 0) {
    text << "; " << summary.skipped_frames << " live frames skipped (behind the camera)";
  }
  if (!summary.workspace.empty()) {
    text << "\nworkspace: " << summary.workspace;
  }
  if (summary.tracking) {
    text << "\n" << formatTracking(*summary.tracking);
  }
  const std::string spells = formatHiddenSpells(summary.hidden_spells);
  if (!spells.empty()) {
    text << "\n" << spells.substr(0, spells.size() - 1);
  }
  return text.str();
}

std::string formatTracking(const TrackingResult& r) {
  char line[320];
  std::snprintf(line, sizeof line,
                "tracking: MOTA %.3f, IDF1 %.3f (IDP %.3f, IDR %.3f), %zu ID switches, %zu "
                "fragmentations, %zu misses, %zu false positives of %zu ground-truth detections; "
                "%zu mostly tracked, %zu mostly lost of %zu objects",
                r.mota, r.idf1, r.idp, r.idr, r.id_switches, r.fragmentations, r.misses,
                r.false_positives, r.ground_truth, r.mostly_tracked, r.mostly_lost,
                r.truth_trajectories);
  return line;
}

}  // namespace anchorlab::pipeline
