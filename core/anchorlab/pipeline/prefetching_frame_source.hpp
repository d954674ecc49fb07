#pragma once

#include <condition_variable>
#include <cstddef>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <anchorlab/sensing/frame_source.hpp>

namespace anchorlab::pipeline {

/// A frame source read one frame ahead on a thread of its own: while the consumer perceives,
/// anchors and reasons over frame t, frame t + 1 is rendered or read (issue 16's pipelined
/// stages). The frames, their order and their warnings are the wrapped source's. For recorded
/// and simulated input; a live source has a thread of its own and hands out the newest frame.
class PrefetchingFrameSource : public sensing::FrameSource {
 public:
  explicit PrefetchingFrameSource(std::unique_ptr<sensing::FrameSource> inner);
  ~PrefetchingFrameSource() override;
  PrefetchingFrameSource(const PrefetchingFrameSource&) = delete;
  PrefetchingFrameSource& operator=(const PrefetchingFrameSource&) = delete;

  std::string kind() const override { return kind_; }
  std::string name() const override { return name_; }
  std::size_t frameCount() const override { return frame_count_; }
  std::vector<std::string> truthIds() const override { return truth_ids_; }
  /// The frame read ahead (waiting for it if it is not ready), and the read of the next begins.
  /// An exception of the wrapped source's next() is thrown here, for the frame it was reading.
  bool next(sensing::RgbdFrame& frame) override;
  /// Stops reading ahead, rewinds the wrapped source and starts again from its first frame.
  void rewind() override;
  const std::vector<std::string>& warnings() const override { return warnings_; }
  std::size_t skippedFrames() const override { return skipped_; }
  /// How long the wrapped source took to make the frame the last next() returned
  /// (milliseconds), on the reading thread: the stage's cost, whether or not it overlapped.
  double lastReadMs() const { return last_read_ms_; }

 private:
  struct Slot {
    sensing::RgbdFrame frame;
    bool more = false;
    std::vector<std::string> warnings;
    std::size_t skipped = 0;
    double read_ms = 0.0;
    std::exception_ptr error;
  };

  void start();
  void stop();
  void readAhead();

  std::unique_ptr<sensing::FrameSource> inner_;
  std::string kind_, name_;
  std::size_t frame_count_ = 0;
  std::vector<std::string> truth_ids_;

  std::mutex mutex_;
  std::condition_variable changed_;
  std::optional<Slot> slot_;  // the frame read ahead, taken by next()
  bool wanted_ = false;       // next() took the slot: read the next frame
  bool stopping_ = false;
  std::thread reader_;

  std::vector<std::string> warnings_;
  std::size_t skipped_ = 0;
  double last_read_ms_ = 0.0;
};

}  // namespace anchorlab::pipeline
