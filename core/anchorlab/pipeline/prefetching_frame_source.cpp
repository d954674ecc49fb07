#include <chrono>

#include <anchorlab/common/stopwatch.hpp>
#include <anchorlab/pipeline/prefetching_frame_source.hpp>

namespace anchorlab::pipeline {

PrefetchingFrameSource::PrefetchingFrameSource(std::unique_ptr<sensing::FrameSource> inner)
    : inner_(std::move(inner)),
      kind_(inner_->kind()),
      name_(inner_->name()),
      frame_count_(inner_->frameCount()),
      truth_ids_(inner_->truthIds()) {
  start();
}

PrefetchingFrameSource::~PrefetchingFrameSource() {
  stop();
}

void PrefetchingFrameSource::start() {
  stopping_ = false;
  wanted_ = true;
  slot_.reset();
  reader_ = std::thread([this] { readAhead(); });
}

void PrefetchingFrameSource::stop() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  if (reader_.joinable()) {
    reader_.join();
  }
}

void PrefetchingFrameSource::readAhead() {
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [this] { return stopping_ || wanted_; });
      if (stopping_) {
        return;
      }
      wanted_ = false;
    }
    // The read itself runs unlocked: this is the work that overlaps the consumer's.
    Slot slot;
    const auto start = std::chrono::steady_clock::now();
    try {
      slot.more = inner_->next(slot.frame);
    } catch (...) {
      slot.error = std::current_exception();
    }
    slot.read_ms = msSince(start);
    slot.warnings = inner_->warnings();
    slot.skipped = inner_->skippedFrames();
    const bool more = slot.more && !slot.error;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      slot_ = std::move(slot);
    }
    changed_.notify_all();
    if (!more) {
      return;  // the end (or an error): nothing to read ahead until a rewind
    }
  }
}

bool PrefetchingFrameSource::next(sensing::RgbdFrame& frame) {
  Slot slot;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return slot_.has_value(); });
    slot = std::move(*slot_);
    if (slot.more && !slot.error) {
      slot_.reset();
      wanted_ = true;
    }
    // At the end the slot stays: every later next() is false too, as the wrapped source's.
  }
  changed_.notify_all();
  warnings_ = std::move(slot.warnings);
  skipped_ = slot.skipped;
  last_read_ms_ = slot.read_ms;
  if (slot.error) {
    std::rethrow_exception(slot.error);
  }
  if (slot.more) {
    frame = std::move(slot.frame);
  }
  return slot.more;
}

void PrefetchingFrameSource::rewind() {
  stop();
  inner_->rewind();
  start();
}

}  // namespace anchorlab::pipeline
