#pragma once

#include <memory>
#include <string>

#include <anchorlab/sensing/frame_source.hpp>
#include <anchorlab/sim/builtin_scenarios.hpp>
#include <anchorlab/sim/scenario_frame_source.hpp>

namespace anchorlab::ros::test {

/// The first `count` frames of another source.
class FirstFrames : public sensing::FrameSource {
 public:
  FirstFrames(std::unique_ptr<sensing::FrameSource> frames, std::size_t count)
      : frames_(std::move(frames)), count_(count) {}
  std::string kind() const override { return frames_->kind(); }
  std::string name() const override { return frames_->name(); }
  std::size_t frameCount() const override { return count_; }
  bool next(sensing::RgbdFrame& frame) override {
    return given_ < count_ && frames_->next(frame) && ++given_ > 0;
  }
  void rewind() override {
    frames_->rewind();
    given_ = 0;
  }

 private:
  std::unique_ptr<sensing::FrameSource> frames_;
  std::size_t count_;
  std::size_t given_ = 0;
};

/// The first `count` frames of the shipped shell game as the simulator renders them.
inline std::unique_ptr<sensing::FrameSource> shellGameFrames(std::size_t count) {
  return std::make_unique<FirstFrames>(
      std::make_unique<sim::ScenarioFrameSource>(sim::resolveScenario("shell-game"), std::nullopt),
      count);
}

}  // namespace anchorlab::ros::test
