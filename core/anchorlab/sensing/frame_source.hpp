#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <anchorlab/sensing/rgbd_frame.hpp>

namespace anchorlab::sensing {

/// Where RGB-D frames come from (DESIGN.md §4.11): the simulator, a recorded PCD sequence, a
/// rosbag or live topics. Consumed one frame at a time, from the thread that owns it.
class FrameSource {
 public:
  virtual ~FrameSource() = default;

  /// "scenario", "sequence", "bag", …: the report's input kind.
  virtual std::string kind() const = 0;
  /// Path or name of the input, for messages and the report.
  virtual std::string name() const = 0;
  /// Frames in the whole input (0 when unknown or endless).
  virtual std::size_t frameCount() const = 0;
  /// Every ground-truth object id of the input, sorted (empty without ground truth).
  virtual std::vector<std::string> truthIds() const { return {}; }
  /// The next frame into `frame`; false at the end. A source that skips a bad frame reports it
  /// through `warning()` and goes on with the next good one.
  virtual bool next(RgbdFrame& frame) = 0;
  /// Back to the first frame.
  virtual void rewind() = 0;
  /// The warnings of the last next() (e.g. "frame_000012.pcd: truncated, skipped"), one line
  /// each; empty when there were none.
  virtual const std::vector<std::string>& warnings() const { return no_warnings_; }
  /// Frames a live source skipped so far because they came faster than next() took them (it
  /// hands out the newest and drops the older); 0 for recorded and simulated input.
  virtual std::size_t skippedFrames() const { return 0; }

 private:
  std::vector<std::string> no_warnings_;
};

}  // namespace anchorlab::sensing
