#include <algorithm>
#include <memory>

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

}  // namespace

SnapshotHistory::SnapshotHistory(std::size_t max_frames, std::size_t max_view_bytes)
    : max_frames_(std::max<std::size_t>(1, max_frames)), max_view_bytes_(max_view_bytes) {}

std::size_t SnapshotHistory::viewBytesOf(const pipeline::Snapshot& snapshot) {
  // The particles count too: with dozens of hidden anchors they outweighed what was left of a
  // snapshot without its images, and the history grew by 600 KB a frame (found by the soak).
  const std::size_t particles = particleBytesOf(snapshot);
  if (!snapshot.view) {
    return particles;
  }
  const pipeline::FrameView& view = *snapshot.view;
  return particles + view.bgr.total() * view.bgr.elemSize() +
         view.depth_mm.total() * view.depth_mm.elemSize() +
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
      if ((!snapshot->view && particleBytesOf(*snapshot) == 0) ||
          (!strip_events && !snapshot->events.empty())) {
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
