#include <chrono>
#include <cstdio>
#include <set>
#include <stdexcept>

#include <anchorlab/common/stopwatch.hpp>
#include <anchorlab/pipeline/replay_runner.hpp>

namespace anchorlab::pipeline {

ReplayRunner::ReplayRunner(PerceptSource& source, anchoring::AnchoringSystem& system)
    : source_(&source), system_(system) {
  readAhead();
}

ReplayRunner::ReplayRunner(anchoring::AnchoringSystem& system) : system_(system) {}

void ReplayRunner::readAhead() {
  PerceptFrame frame;
  if (source_ && source_->next(frame)) {
    ahead_ = std::move(frame);
  } else {
    ahead_.reset();
  }
}

void ReplayRunner::setReasoner(std::shared_ptr<Reasoner> reasoner) {
  reasoner_ = std::move(reasoner);
  reasoner_status_ = reasoner_ ? reasoner_->description() : "none";
}

std::vector<anchoring::AnchoringEvent> ReplayRunner::reason(std::size_t frame, double time_s,
                                                            std::vector<std::string>& warnings) {
  std::vector<anchoring::AnchoringEvent> events;
  if (!reasoner_) {
    tracked_.clear();
    return events;
  }
  try {
    std::set<std::string> tracked;
    for (const auto& [anchor_id, belief] : reasoner_->update(system_.world(), time_s)) {
      system_.track(anchor_id, belief);
      tracked.insert(anchor_id);
      if (tracked_.count(anchor_id) == 0) {
        // A tracking spell starts: the event log shows track once, not every frame.
        anchoring::AnchoringEvent event;
        event.frame = frame;
        event.time_s = time_s;
        event.action = anchoring::AnchoringAction::kTrack;
        event.anchor_id = anchor_id;
        events.push_back(std::move(event));
      }
    }
    tracked_ = std::move(tracked);
  } catch (const std::runtime_error& e) {
    // A model that fails at run time must not stop anchoring: it goes on alone, visibly.
    char when[32];
    std::snprintf(when, sizeof when, "%.3f", time_s);
    warnings.push_back(std::string("reasoning disabled at ") + when +
                       " s, anchoring goes on alone: " + e.what());
    reasoner_status_ = "disabled: " + std::string(e.what());
    reasoner_.reset();
    tracked_.clear();
  }
  return events;
}

std::shared_ptr<const Snapshot> ReplayRunner::step() {
  if (finished()) {
    throw std::logic_error("replay already finished");
  }
  PerceptFrame frame = std::move(*ahead_);
  // The next frame is read before this one is processed, so pacing knows its time.
  readAhead();
  return process(std::move(frame), source_->frameCount());
}

std::shared_ptr<const Snapshot> ReplayRunner::process(PerceptFrame next, std::size_t frame_total) {
  last_frame_ = std::move(next);
  const PerceptFrame& frame = last_frame_;
  auto start = std::chrono::steady_clock::now();
  last_decision_ = system_.process(frame.percepts, frame.time_s);
  const anchoring::FrameDecision& decision = last_decision_;
  const double anchoring_ms = msSince(start);
  start = std::chrono::steady_clock::now();
  std::vector<std::string> warnings;
  std::vector<anchoring::AnchoringEvent> track_events =
      reason(decision.frame, frame.time_s, warnings);
  const double reasoning_ms = msSince(start);
  ++processed_;
  last_time_s_ = frame.time_s;
  auto snapshot =
      std::make_shared<Snapshot>(makeSnapshot(system_, frame.percepts, decision, frame_total));
  snapshot->reasoner = reasoner_status_;
  snapshot->warnings = std::move(warnings);
  snapshot->events.insert(snapshot->events.end(), track_events.begin(), track_events.end());
  snapshot->truth_holders = frame.truth_holders;
  snapshot->truth_visibility = frame.truth_visibility;
  snapshot->truth_regions = frame.truth_regions;
  snapshot->view = frame.view;
  snapshot->stage_ms = frame.stage_ms;
  snapshot->skipped_frames = frame.skipped_frames;
  snapshot->workspace = frame.workspace;
  snapshot->stage_ms.emplace_back("anchoring", anchoring_ms);
  snapshot->stage_ms.emplace_back("reasoning", reasoning_ms);
  return snapshot;
}

}  // namespace anchorlab::pipeline
