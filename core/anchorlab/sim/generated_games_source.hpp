#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <anchorlab/sensing/frame_source.hpp>
#include <anchorlab/sim/scenario_frame_source.hpp>

namespace anchorlab::sim {

/// Generated shell games one after another, seeds `first_seed`, `first_seed` + 1, … (each drawn
/// by randomShellGameSpec), as one endless stream: each game's frames follow the previous
/// game's, its stream time going on from there. For runs that must go on for hours (the soak,
/// README "Soak") and for demonstrations; `--scenario games:SEED` plays it. Like a live camera
/// it has no frame count (0) and no truth ids (each game has its own objects).
class GeneratedGamesSource : public sensing::FrameSource {
 public:
  explicit GeneratedGamesSource(std::uint64_t first_seed);

  std::string kind() const override { return "scenario"; }
  std::string name() const override { return "games:" + std::to_string(first_seed_); }
  std::size_t frameCount() const override { return 0; }
  bool next(sensing::RgbdFrame& frame) override;
  void rewind() override;
  /// Moves past the next frame without rendering it (a camera slower than the simulator's
  /// 30 Hz); the next game starts when this one has no frame left.
  void skip();

  /// The seed of the game now playing.
  std::uint64_t seed() const { return seed_; }

 private:
  void startGame();

  std::uint64_t first_seed_;
  std::uint64_t seed_;
  std::unique_ptr<ScenarioFrameSource> game_;
  /// Stream time where the current game starts, and the last frame's time.
  double offset_s_ = 0.0;
  double last_time_s_ = 0.0;
};

/// The first seed of a `games:SEED` input, or nullopt when `name` is not one. Throws InputError
/// for `games:` followed by anything but a whole number.
std::optional<std::uint64_t> generatedGamesSeed(const std::string& name);

}  // namespace anchorlab::sim
