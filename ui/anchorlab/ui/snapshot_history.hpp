#pragma once

#include <cstddef>
#include <deque>

#include <anchorlab/ui/snapshot_types.hpp>

namespace anchorlab::ui {

/// The recent snapshots of a run, so the window can step back and jump to an event's frame.
///
/// Bounded twice: at most `max_frames` snapshots, and at most `max_bytes` of memory in all —
/// frame views (images and clouds, about 2 MB a frame at 512 × 424), belief particles (300 are
/// 12 KB per hidden anchor) and the rest (a few hundred bytes per anchor of the world model).
/// Over the budget, the oldest frames lose their views and particles first — frames with events
/// last, so the frames a user jumps to from the event log keep their images longest — and keep
/// anchors, beliefs (mean and covariance) and events; when that is not enough, the oldest frames
/// go.
class SnapshotHistory {
 public:
  static constexpr std::size_t kDefaultMaxFrames = 20000;
  static constexpr std::size_t kDefaultMaxBytes = std::size_t{768} << 20;

  explicit SnapshotHistory(std::size_t max_frames = kDefaultMaxFrames,
                           std::size_t max_bytes = kDefaultMaxBytes);

  /// Appends `snapshot`. One of the newest frame replaces it (an annotation re-decided the
  /// frame); one of an earlier frame (a restart, a new source) starts the history over. Null is
  /// ignored.
  void add(const SnapshotPtr& snapshot);
  void clear();

  /// The snapshot of `frame`, or null when it is not (or no longer) kept.
  SnapshotPtr find(std::size_t frame) const;
  /// The newest kept snapshot at or before `frame`, null if none.
  SnapshotPtr atOrBefore(std::size_t frame) const;
  bool empty() const { return snapshots_.empty(); }
  std::size_t size() const { return snapshots_.size(); }
  /// Frame numbers of the oldest and newest snapshot kept; 0 when empty.
  std::size_t firstFrame() const;
  std::size_t lastFrame() const;
  /// Bytes of the frame views and particles kept.
  std::size_t viewBytes() const { return view_bytes_; }
  /// Bytes kept in all, views and the rest: at most the budget (or one snapshot's, if larger).
  std::size_t bytes() const { return view_bytes_ + rest_bytes_; }

  /// The memory a snapshot's view and particles take, bytes.
  static std::size_t viewBytesOf(const pipeline::Snapshot& snapshot);
  /// The memory the rest of a snapshot takes (itself, its anchors, percepts, events, …), bytes;
  /// an estimate from the containers' capacities.
  static std::size_t restBytesOf(const pipeline::Snapshot& snapshot);

 private:
  void count(const pipeline::Snapshot& snapshot);
  void forget(const pipeline::Snapshot& snapshot);
  void enforceBudget();

  std::size_t max_frames_;
  std::size_t max_bytes_;
  std::size_t view_bytes_ = 0;
  std::size_t rest_bytes_ = 0;
  /// Oldest first, frames strictly increasing.
  std::deque<SnapshotPtr> snapshots_;
};

}  // namespace anchorlab::ui
