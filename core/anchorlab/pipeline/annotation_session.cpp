#include <algorithm>
#include <limits>
#include <stdexcept>
#include <utility>

#include <anchorlab/pipeline/annotation_session.hpp>

namespace anchorlab::pipeline {

AnnotationSession::AnnotationSession(learning::LabelStore store, Params params)
    : store_(std::move(store)), params_(std::move(params)) {}

AnnotationSession::AnnotationSession(Params params) : params_(std::move(params)) {}

const learning::Decision* AnnotationSession::newestLabels() const {
  for (auto made = done_.rbegin(); made != done_.rend(); ++made) {
    if (!made->class_label) {
      return &made->labels;
    }
  }
  return nullptr;
}

const learning::LabelStore& AnnotationSession::store() const {
  if (!store_) {
    throw std::logic_error("this annotation session has no label store");
  }
  return *store_;
}

learning::LabelStore& AnnotationSession::store() {
  return const_cast<learning::LabelStore&>(std::as_const(*this).store());
}

void AnnotationSession::beforeFrame(const anchoring::AnchoringSystem& system) {
  next_before_ = system;
}

void AnnotationSession::afterFrame(std::vector<anchoring::Percept> percepts,
                                   anchoring::FrameDecision decision,
                                   std::shared_ptr<const Snapshot> snapshot) {
  if (hasFrame() && (!snapshot || snapshot->frame > snapshot_->frame)) {
    past_.push_back(keepFrame());
    // By stream time as well as by count: a node slower than its camera (a frame a second)
    // would otherwise hold an hour of candidates, and its memory grow for that hour.
    const double newest_s = snapshot ? snapshot->time_s : past_.back().time_s;
    while (past_.size() > kPastFrames || past_.front().time_s < newest_s - kPastSeconds) {
      past_.pop_front();
    }
  } else if (hasFrame()) {
    past_.clear();  // the frames went back: a restart
  }
  before_ = std::move(next_before_);
  next_before_.reset();
  percepts_ = std::move(percepts);
  automatic_ = std::move(decision);
  snapshot_ = std::move(snapshot);
}

void AnnotationSession::clearFrame() {
  before_.reset();
  next_before_.reset();
  percepts_.clear();
  snapshot_.reset();
  past_.clear();
  // No frame of a later run is the frame these decisions were about.
  for (std::vector<Made>* decisions : {&done_, &undone_}) {
    for (Made& made : *decisions) {
      made.frame = std::numeric_limits<std::size_t>::max();
    }
  }
}

std::size_t AnnotationSession::frame() const {
  return snapshot_ ? snapshot_->frame : 0;
}

std::size_t AnnotationSession::perceptIndex(const std::string& percept_id) const {
  for (std::size_t i = 0; i < percepts_.size(); ++i) {
    if (percepts_[i].id == percept_id) {
      return i;
    }
  }
  throw std::invalid_argument("no percept '" + percept_id + "' in the frame");
}

AnnotationSession::PastFrame AnnotationSession::keepFrame() const {
  PastFrame kept;
  kept.frame = snapshot_->frame;
  kept.time_s = snapshot_->time_s;
  for (const anchoring::Percept& percept : percepts_) {
    kept.percept_ids.push_back(percept.id);
    kept.candidates.push_back(
        before_->bestCandidates(percept, snapshot_->time_s, kPastCandidates, std::nullopt));
    std::vector<double> seen;
    for (const anchoring::Candidate& candidate : kept.candidates.back()) {
      const anchoring::Anchor* anchor = before_->world().find(candidate.anchor_id);
      seen.push_back(anchor ? anchor->last_observed_s : 0.0);
    }
    kept.last_seen_s.push_back(std::move(seen));
  }
  // What the frame ended as, the annotations of it included.
  for (const PerceptOutcome& outcome : snapshot_->percepts) {
    kept.anchor_ids.push_back(outcome.anchor_id);
    kept.acquired.push_back(outcome.action == anchoring::AnchoringAction::kAcquire);
  }
  return kept;
}

const AnnotationSession::PastFrame* AnnotationSession::pastFrame(std::size_t frame) const {
  const auto found = std::lower_bound(
      past_.begin(), past_.end(), frame,
      [](const PastFrame& kept, std::size_t wanted) { return kept.frame < wanted; });
  return found != past_.end() && found->frame == frame ? &*found : nullptr;
}

bool AnnotationSession::canAnnotate(std::size_t frame) const {
  return hasFrame() && (frame == this->frame() || pastFrame(frame) != nullptr);
}

std::vector<anchoring::Candidate> AnnotationSession::candidatesAt(
    std::size_t frame, const std::string& percept_id, std::size_t count,
    std::optional<double> window_k_s) const {
  if (hasFrame() && frame == this->frame()) {
    return candidates(percept_id, count, window_k_s);
  }
  const PastFrame* kept = pastFrame(frame);
  if (!kept) {
    throw std::invalid_argument("frame " + std::to_string(frame + 1) +
                                " is no longer kept for annotation");
  }
  const auto percept = std::find(kept->percept_ids.begin(), kept->percept_ids.end(), percept_id);
  if (percept == kept->percept_ids.end()) {
    throw std::invalid_argument("no percept '" + percept_id + "' in frame " +
                                std::to_string(frame + 1));
  }
  const auto index = static_cast<std::size_t>(percept - kept->percept_ids.begin());
  std::vector<anchoring::Candidate> result;
  for (std::size_t i = 0; i < kept->candidates[index].size() && result.size() < count; ++i) {
    if (!window_k_s || kept->last_seen_s[index][i] >= kept->time_s - *window_k_s) {
      result.push_back(kept->candidates[index][i]);
    }
  }
  return result;
}

std::vector<anchoring::Candidate> AnnotationSession::candidates(
    const std::string& percept_id, std::size_t count, std::optional<double> window_k_s) const {
  if (!hasFrame()) {
    throw std::invalid_argument("no frame to annotate");
  }
  const anchoring::Percept& percept = percepts_[perceptIndex(percept_id)];
  return before_->bestCandidates(percept, snapshot_->time_s, count, window_k_s);
}

std::shared_ptr<const Snapshot> AnnotationSession::decide(
    anchoring::AnchoringSystem& system, const std::string& percept_id,
    const std::vector<anchoring::Candidate>& shown, const std::optional<std::string>& chosen,
    double k_s) {
  if (!hasFrame()) {
    throw std::invalid_argument("no frame to annotate");
  }
  perceptIndex(percept_id);  // throws for an unknown percept
  record(frame(), snapshot_->time_s, percept_id, shown, chosen, k_s);
  return recommit(system);
}

std::shared_ptr<const Snapshot> AnnotationSession::decideAt(
    anchoring::AnchoringSystem& system, std::size_t frame, const std::string& percept_id,
    const std::vector<anchoring::Candidate>& shown, const std::optional<std::string>& chosen,
    double k_s) {
  if (hasFrame() && frame == this->frame()) {
    return decide(system, percept_id, shown, chosen, k_s);
  }
  const PastFrame* kept = pastFrame(frame);
  if (!kept) {
    throw std::invalid_argument("frame " + std::to_string(frame + 1) +
                                " is no longer kept for annotation");
  }
  if (std::find(kept->percept_ids.begin(), kept->percept_ids.end(), percept_id) ==
      kept->percept_ids.end()) {
    throw std::invalid_argument("no percept '" + percept_id + "' in frame " +
                                std::to_string(frame + 1));
  }
  record(frame, kept->time_s, percept_id, shown, chosen, k_s);
  const auto index = static_cast<std::size_t>(
      std::find(kept->percept_ids.begin(), kept->percept_ids.end(), percept_id) -
      kept->percept_ids.begin());
  if (chosen && index < kept->anchor_ids.size() && kept->acquired[index] &&
      kept->anchor_ids[index] != *chosen) {
    done_.back().merge = std::make_pair(kept->anchor_ids[index], *chosen);
  }
  return nullptr;
}

std::string AnnotationSession::pendingCorrection() const {
  if (done_.empty() || !done_.back().merge || done_.back().merge_applied) {
    return {};
  }
  return done_.back().merge->first + " is " + done_.back().merge->second;
}

std::vector<std::string> AnnotationSession::applyCorrections(anchoring::AnchoringSystem& system) {
  std::vector<std::string> applied;
  for (Made& made : done_) {
    if (!made.merge || made.merge_applied) {
      continue;
    }
    made.merge_applied = true;  // once: if either anchor is gone, there is nothing to merge
    const auto& [from, into] = *made.merge;
    if (system.world().find(from) && system.world().find(into)) {
      system.mergeAnchor(from, into);
      applied.push_back(from + " is " + into + " from frame " +
                        std::to_string(system.frameCount() + 1) + " on");
    }
  }
  return applied;
}

void AnnotationSession::record(std::size_t frame, double time_s, const std::string& percept_id,
                               const std::vector<anchoring::Candidate>& shown,
                               const std::optional<std::string>& chosen, double k_s) {
  if (chosen && std::none_of(shown.begin(), shown.end(), [&](const anchoring::Candidate& c) {
        return c.anchor_id == *chosen;
      })) {
    throw std::invalid_argument("'" + *chosen + "' is not among the candidates shown");
  }
  Made made;
  made.frame = frame;
  made.percept_id = percept_id;
  made.chosen = chosen;
  made.labels.annotator = params_.annotator;
  made.labels.session = params_.session;
  made.labels.frame_time_s = time_s;
  made.labels.percept_id = percept_id;
  made.labels.k_s = k_s;
  for (const anchoring::Candidate& candidate : shown) {
    made.labels.candidates.push_back({candidate.anchor_id, candidate.similarities,
                                      chosen && candidate.anchor_id == *chosen ? 1 : 0});
  }
  // No anchor to compare with (the first object of a run) is an acquire without labels.
  if (!made.labels.candidates.empty() && store_) {
    made.decision_id = store_->addDecision(made.labels);
  }
  done_.push_back(std::move(made));
  undone_.clear();
}

std::int64_t AnnotationSession::labelClass(learning::ClassLabel label) {
  if (!store_) {
    throw std::logic_error("class labels need a label store");
  }
  label.annotator = params_.annotator;
  label.session = params_.session;
  Made made;
  made.frame = std::numeric_limits<std::size_t>::max();  // never re-decides a frame
  made.percept_id = label.percept_id;
  made.decision_id = store_->addClassLabel(label);
  made.class_label = std::move(label);
  done_.push_back(std::move(made));
  undone_.clear();
  return done_.back().decision_id;
}

void AnnotationSession::store(Made& made) {
  if (!store_) {
    made.decision_id = 0;
  } else if (made.class_label) {
    made.decision_id = store_->addClassLabel(*made.class_label);
  } else {
    made.decision_id = made.labels.candidates.empty() ? 0 : store_->addDecision(made.labels);
  }
}

AnnotationSession::Change AnnotationSession::undo(anchoring::AnchoringSystem& system) {
  Change change;
  if (done_.empty()) {
    return change;
  }
  Made made = done_.back();
  if (made.decision_id != 0 && store_) {
    if (made.class_label) {
      store_->removeClassLabel(made.decision_id);
    } else {
      store_->removeDecision(made.decision_id);
    }
  }
  done_.pop_back();
  undone_.push_back(made);
  change.done = true;
  if (hasFrame() && made.frame == frame()) {
    change.snapshot = recommit(system);
  }
  return change;
}

AnnotationSession::Change AnnotationSession::redo(anchoring::AnchoringSystem& system) {
  Change change;
  if (undone_.empty()) {
    return change;
  }
  Made made = undone_.back();
  store(made);
  made.merge_applied = false;  // a correction undone before it applied applies again
  undone_.pop_back();
  done_.push_back(made);
  change.done = true;
  if (hasFrame() && made.frame == frame()) {
    change.snapshot = recommit(system);
  }
  return change;
}

AnnotationSession::Counts AnnotationSession::counts() const {
  Counts counts;
  counts.decisions = done_.size();
  for (const Made& made : done_) {
    if (made.class_label) {
      ++counts.class_labels;
      --counts.decisions;
    }
    for (const learning::Decision::Candidate& candidate : made.labels.candidates) {
      ++counts.labels;
      ++(candidate.label == 1 ? counts.matches : counts.non_matches);
    }
  }
  return counts;
}

std::shared_ptr<const Snapshot> AnnotationSession::recommit(
    anchoring::AnchoringSystem& system) const {
  system = *before_;
  // The matcher's decisions first (an acquire stays an acquire: its new anchor does not exist
  // before the frame), then every annotation of the frame in the order made, so a later one
  // wins and an anchor an annotation gives away is taken from the percept that had it.
  std::vector<std::optional<std::string>> assignment(percepts_.size());
  for (std::size_t i = 0; i < percepts_.size(); ++i) {
    if (automatic_.events[i].action != anchoring::AnchoringAction::kAcquire) {
      assignment[i] = automatic_.anchor_of_percept[i];
    }
  }
  for (const Made& made : done_) {
    if (made.frame != frame()) {
      continue;
    }
    const std::size_t index = perceptIndex(made.percept_id);
    if (made.chosen) {
      for (std::optional<std::string>& other : assignment) {
        if (other == made.chosen) {
          other.reset();
        }
      }
    }
    assignment[index] = made.chosen;
  }
  const anchoring::FrameDecision decision = system.commit(percepts_, snapshot_->time_s, assignment);
  // The reasoner stepped once for this frame; its beliefs stay with the anchors still unseen.
  for (const AnchorSummary& anchor : snapshot_->anchors) {
    const anchoring::Anchor* now = system.world().find(anchor.id);
    if (anchor.state == anchoring::AnchorState::kTracked && anchor.belief && now &&
        now->state != anchoring::AnchorState::kObserved) {
      system.track(anchor.id, *anchor.belief);
    }
  }
  auto snapshot =
      std::make_shared<Snapshot>(makeSnapshot(system, percepts_, decision, snapshot_->frame_total));
  snapshot->reasoner = snapshot_->reasoner;
  snapshot->warnings = snapshot_->warnings;
  snapshot->truth_holders = snapshot_->truth_holders;
  snapshot->truth_visibility = snapshot_->truth_visibility;
  snapshot->truth_regions = snapshot_->truth_regions;
  snapshot->view = snapshot_->view;
  snapshot->stage_ms = snapshot_->stage_ms;
  snapshot->skipped_frames = snapshot_->skipped_frames;
  snapshot->workspace = snapshot_->workspace;
  for (const anchoring::AnchoringEvent& event : snapshot_->events) {
    if (event.action == anchoring::AnchoringAction::kTrack) {
      snapshot->events.push_back(event);
    }
  }
  return snapshot;
}

}  // namespace anchorlab::pipeline
