#pragma once

#include <cstdint>
#include <map>
#include <optional>

#include <anchorlab/sensing/frame_source.hpp>
#include <anchorlab/sim/renderer.hpp>
#include <anchorlab/sim/scenario_player.hpp>

namespace anchorlab::sim {

/// The simulator as a frame source: each frame of a scenario rendered with the Kinect2 model,
/// the camera pose as `camera_to_target` (target frame "world") and the ground truth filled in.
class ScenarioFrameSource : public sensing::FrameSource {
 public:
  /// `seed` overrides the scenario's (shuffles, jitter, sensor noise). Throws InputError for an
  /// inconsistent timeline.
  ScenarioFrameSource(Scenario scenario, std::optional<std::uint64_t> seed);

  std::string kind() const override { return "scenario"; }
  std::string name() const override { return player_.scenario().source; }
  std::size_t frameCount() const override { return player_.frameCount(); }
  std::vector<std::string> truthIds() const override;
  bool next(sensing::RgbdFrame& frame) override;
  void rewind() override { next_ = 0; }
  /// Moves past the next frame without rendering it; false at the end.
  bool skip() { return next_ < player_.frameCount() ? (++next_, true) : false; }

  const ScenarioPlayer& player() const { return player_; }
  const Renderer& renderer() const { return renderer_; }
  /// The index the next call to next() renders.
  std::size_t nextIndex() const { return next_; }

  /// Renders frame `index` into `frame` (no side effect on the play position).
  void renderFrame(std::size_t index, sensing::RgbdFrame& frame) const;

 private:
  ScenarioPlayer player_;
  Renderer renderer_;
  std::size_t next_ = 0;
};

/// The frame fields of a rendered frame (images shared, not copied) with the truth of `scene`.
sensing::RgbdFrame toRgbdFrame(const RenderedFrame& rendered, const Scene& scene, double time_s);

/// The scenario's truth at `time_s` of which objects are inside a cup or carried in a hand:
/// object id → the cup's or hand's id.
std::map<std::string, std::string> truthHolders(const ScenarioPlayer& player, double time_s);

}  // namespace anchorlab::sim
