#include <algorithm>
#include <memory>
#include <string>
#include <type_traits>

#include <anchorlab/ui/snapshot_history.hpp>

namespace anchorlab::ui {
namespace {

bool frameLess(const SnapshotPtr& snapshot, std::size_t frame) {
  return snapshot->frame < frame;
}

/// The same snapshot without its view.
// Without its images, cloud and outlines, and without the particles of its beliefs (their
// means and covariances stay): the parts that make an old snapshot heavy.
SnapshotPtr withoutView(const SnapshotPtr& snapshot) {
  auto copy = std::make_shared<pipeline::Snapshot>(*snapshot);
  copy->view.reset();
  for (pipeline::AnchorSummary& anchor : copy->anchors) {
    if (anchor.belief) {
      anchor.belief->particles.clear();
      anchor.belief->particles.shrink_to_fit();
    }
  }
  return copy;
}

std::size_t particleBytesOf(const pipeline::Snapshot& snapshot) {
  std::size_t bytes = 0;
  for (const pipeline::AnchorSummary& anchor : snapshot.anchors) {
    if (anchor.belief) {
      bytes += anchor.belief->particles.size() * sizeof(anchoring::WeightedPosition);
    }
  }
  return bytes;
}

std::size_t heapBytesOf(const std::string& text) {
  // Short strings live inside the object (libstdc++'s small-string buffer of 15 characters).
  return text.capacity() > 15 ? text.capacity() + 1 : 0;
}

template <typename Map>
std::size_t mapBytesOf(const Map& map) {
  // A red-black tree node: the value and four words (colour, parent, left, right).
  std::size_t bytes = map.size() * (sizeof(typename Map::value_type) + 4 * sizeof(void*));
  for (const auto& [key, value] : map) {
    bytes += heapBytesOf(key);
    if constexpr (std::is_same_v<std::decay_t<decltype(value)>, std::string>) {
      bytes += heapBytesOf(value);
    }
  }
  return bytes;
}

}  // namespace

std::size_t SnapshotHistory::restBytesOf(const pipeline::Snapshot& snapshot) {
  std::size_t bytes =
      sizeof(pipeline::Snapshot) + heapBytesOf(snapshot.matcher) + heapBytesOf(snapshot.reasoner);
  bytes += snapshot.percepts.capacity() * sizeof(pipeline::PerceptOutcome);
  for (const pipeline::PerceptOutcome& percept : snapshot.percepts) {
    bytes += heapBytesOf(percept.percept_id) + heapBytesOf(percept.anchor_id) +
             (percept.truth_id ? heapBytesOf(*percept.truth_id) : 0);
  }
  bytes += snapshot.anchors.capacity() * sizeof(pipeline::AnchorSummary);
  for (const pipeline::AnchorSummary& anchor : snapshot.anchors) {
    bytes += heapBytesOf(anchor.id) + heapBytesOf(anchor.class_label) +
             heapBytesOf(anchor.color_word) +
             (anchor.merged_with ? heapBytesOf(*anchor.merged_with) : 0);
    if (anchor.belief) {
      bytes += anchor.belief->relations.capacity() * sizeof(anchoring::RelationBelief);
      for (const anchoring::RelationBelief& relation : anchor.belief->relations) {
        bytes += heapBytesOf(relation.relation) + heapBytesOf(relation.subject) +
                 heapBytesOf(relation.object);
      }
    }
  }
  bytes += snapshot.events.capacity() * sizeof(anchoring::AnchoringEvent);
  for (const anchoring::AnchoringEvent& event : snapshot.events) {
    bytes += heapBytesOf(event.anchor_id) + heapBytesOf(event.percept_id);
  }
  for (const std::string& warning : snapshot.warnings) {
    bytes += sizeof(std::string) + heapBytesOf(warning);
  }
  bytes += snapshot.stage_ms.capacity() * sizeof(snapshot.stage_ms[0]);
  for (const auto& [stage, ms] : snapshot.stage_ms) {
    bytes += heapBytesOf(stage);
  }
  return bytes + mapBytesOf(snapshot.truth_holders) + mapBytesOf(snapshot.truth_visibility) +
         mapBytesOf(snapshot.truth_regions);
}

SnapshotHistory::SnapshotHistory(std::size_t max_frames, std::size_t max_bytes)
    : max_frames_(std::max<std::size_t>(1, max_frames)), max_bytes_(max_bytes) {}

std::size_t SnapshotHistory::viewBytesOf(const pipeline::Snapshot& snapshot) {
  // The particles count too: with dozens of hidden anchors they outweighed what was left of a
  // snapshot without its images, and the history grew by 600 KB a frame (found by the soak).
  const std::size_t particles = particleBytesOf(snapshot);
  if (!snapshot.view) {
    return particles;
  }
  return particles + pipeline::heapBytesOf(*snapshot.view);
}

void SnapshotHistory::add(const SnapshotPtr& snapshot) {
  if (!snapshot) {
    return;
  }
  if (!snapshots_.empty() && snapshot->frame == snapshots_.back()->frame) {
    // The newest frame again, re-decided by an annotation: it replaces the kept one.
    forget(*snapshots_.back());
    snapshots_.back() = snapshot;
    count(*snapshot);
    enforceBudget();
    return;
  }
  if (!snapshots_.empty() && snapshot->frame < snapshots_.back()->frame) {
    clear();
  }
  snapshots_.push_back(snapshot);
  count(*snapshot);
  while (snapshots_.size() > max_frames_) {
    forget(*snapshots_.front());
    snapshots_.pop_front();
  }
  enforceBudget();
}

void SnapshotHistory::count(const pipeline::Snapshot& snapshot) {
  view_bytes_ += viewBytesOf(snapshot);
  rest_bytes_ += restBytesOf(snapshot);
}

void SnapshotHistory::forget(const pipeline::Snapshot& snapshot) {
  view_bytes_ -= viewBytesOf(snapshot);
  rest_bytes_ -= restBytesOf(snapshot);
}

void SnapshotHistory::enforceBudget() {
  // Two sweeps, oldest first: frames without events, then any frame but the newest (the
  // window always shows the newest with its images).
  for (const bool strip_events : {false, true}) {
    for (std::size_t i = 0; i + 1 < snapshots_.size() && bytes() > max_bytes_; ++i) {
      SnapshotPtr& snapshot = snapshots_[i];
      if ((!snapshot->view && particleBytesOf(*snapshot) == 0) ||
          (!strip_events && !snapshot->events.empty())) {
        continue;
      }
      forget(*snapshot);
      snapshot = withoutView(snapshot);
      count(*snapshot);
    }
  }
  // What is left of a snapshot is small but not nothing (a few hundred bytes per anchor of the
  // world model): past the budget even without views, the oldest frames go, so the history's
  // memory stops growing once it is full instead of after max_frames (found by the soak).
  while (snapshots_.size() > 1 && bytes() > max_bytes_) {
    forget(*snapshots_.front());
    snapshots_.pop_front();
  }
}

void SnapshotHistory::clear() {
  snapshots_.clear();
  view_bytes_ = 0;
  rest_bytes_ = 0;
}

SnapshotPtr SnapshotHistory::find(std::size_t frame) const {
  const auto found = std::lower_bound(snapshots_.begin(), snapshots_.end(), frame, frameLess);
  return found != snapshots_.end() && (*found)->frame == frame ? *found : nullptr;
}

SnapshotPtr SnapshotHistory::atOrBefore(std::size_t frame) const {
  auto found = std::upper_bound(
      snapshots_.begin(), snapshots_.end(), frame,
      [](std::size_t f, const SnapshotPtr& snapshot) { return f < snapshot->frame; });
  return found == snapshots_.begin() ? nullptr : *std::prev(found);
}

std::size_t SnapshotHistory::firstFrame() const {
  return snapshots_.empty() ? 0 : snapshots_.front()->frame;
}

std::size_t SnapshotHistory::lastFrame() const {
  return snapshots_.empty() ? 0 : snapshots_.back()->frame;
}

}  // namespace anchorlab::ui
