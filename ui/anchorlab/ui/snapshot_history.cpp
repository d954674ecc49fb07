#include <algorithm>
#include <memory>

#include <anchorlab/ui/snapshot_history.hpp>

namespace anchorlab::ui {
namespace {

bool frameLess(const SnapshotPtr& snapshot, std::size_t frame) {
  return snapshot->frame < frame;
}

/// The same snapshot without its view.
SnapshotPtr withoutView(const SnapshotPtr& snapshot) {
  auto copy = std::make_shared<pipeline::Snapshot>(*snapshot);
  copy->view.reset();
  return copy;
}

}  // namespace

SnapshotHistory::SnapshotHistory(std::size_t max_frames, std::size_t max_view_bytes)
    : max_frames_(std::max<std::size_t>(1, max_frames)), max_view_bytes_(max_view_bytes) {}

std::size_t SnapshotHistory::viewBytesOf(const pipeline::Snapshot& snapshot) {
  if (!snapshot.view) {
    return 0;
  }
  const pipeline::FrameView& view = *snapshot.view;
  return view.bgr.total() * view.bgr.elemSize() + view.depth_mm.total() * view.depth_mm.elemSize() +
         view.cloud_points.size() * (sizeof(Eigen::Vector3f) + 3);
}

void SnapshotHistory::add(const SnapshotPtr& snapshot) {
  if (!snapshot) {
    return;
  }
  if (!snapshots_.empty() && snapshot->frame == snapshots_.back()->frame) {
    // The newest frame again, re-decided by an annotation: it replaces the kept one.
    view_bytes_ -= viewBytesOf(*snapshots_.back());
    snapshots_.back() = snapshot;
    view_bytes_ += viewBytesOf(*snapshot);
    enforceViewBudget();
    return;
  }
  if (!snapshots_.empty() && snapshot->frame < snapshots_.back()->frame) {
    clear();
  }
  snapshots_.push_back(snapshot);
  view_bytes_ += viewBytesOf(*snapshot);
  while (snapshots_.size() > max_frames_) {
    view_bytes_ -= viewBytesOf(*snapshots_.front());
    snapshots_.pop_front();
  }
  enforceViewBudget();
}

void SnapshotHistory::enforceViewBudget() {
  // Two sweeps, oldest first: frames without events, then any frame but the newest (the
  // window always shows the newest with its images).
  for (const bool strip_events : {false, true}) {
    for (std::size_t i = 0; i + 1 < snapshots_.size() && view_bytes_ > max_view_bytes_; ++i) {
      SnapshotPtr& snapshot = snapshots_[i];
      if (!snapshot->view || (!strip_events && !snapshot->events.empty())) {
        continue;
      }
      view_bytes_ -= viewBytesOf(*snapshot);
      snapshot = withoutView(snapshot);
    }
  }
}

void SnapshotHistory::clear() {
  snapshots_.clear();
  view_bytes_ = 0;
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
