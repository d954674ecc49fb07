#pragma once

#include <cstddef>
#include <deque>

#include <QString>

#include <anchorlab/pipeline/snapshot.hpp>

namespace anchorlab::ui {

/// The pipeline's pace for the status bar: frames per second over the last two seconds of wall
/// time, and the stage times of a snapshot as one line.
class PipelineStatus {
 public:
  /// Wall time over which frames are counted, milliseconds.
  static constexpr long long kWindowMs = 2000;

  /// A frame was processed at wall time `now_ms` (any monotonic clock, milliseconds).
  void frameArrived(long long now_ms);
  /// Frames per second over the window ending at the newest frame; 0 before two frames.
  double framesPerSecond() const;
  void clear() { arrivals_.clear(); }

  /// "render 4.1 · organized 21.0 · anchoring 0.3 · reasoning 3.9 ms", each stage of
  /// `snapshot.stage_ms` in milliseconds with one decimal, then " · N skipped" when a live
  /// source skipped frames; empty without stage times.
  static QString stageTimesText(const pipeline::Snapshot& snapshot);

 private:
  std::deque<long long> arrivals_;
};

}  // namespace anchorlab::ui
