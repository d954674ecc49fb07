#include <anchorlab/common/error.hpp>
#include <anchorlab/sim/generated_games_source.hpp>
#include <anchorlab/sim/shell_game_generator.hpp>

namespace anchorlab::sim {
namespace {

constexpr const char* kPrefix = "games:";
// The pause between two games, seconds: the frame period of 30 Hz.
constexpr double kGapS = 1.0 / 30;

}  // namespace

GeneratedGamesSource::GeneratedGamesSource(std::uint64_t first_seed)
    : first_seed_(first_seed), seed_(first_seed) {
  startGame();
}

void GeneratedGamesSource::startGame() {
  game_ = std::make_unique<ScenarioFrameSource>(shellGameScenario(randomShellGameSpec(seed_)),
                                                seed_);
}

bool GeneratedGamesSource::next(sensing::RgbdFrame& frame) {
  if (!game_->next(frame)) {
    // The next game starts where this one ended.
    offset_s_ = last_time_s_ + kGapS;
    ++seed_;
    startGame();
    if (!game_->next(frame)) {
      return false;  // a game without frames: not one the generator makes
    }
  }
  frame.time_s += offset_s_;
  last_time_s_ = frame.time_s;
  return true;
}

void GeneratedGamesSource::skip() {
  if (!game_->skip()) {
    sensing::RgbdFrame frame;
    next(frame);  // the first frame of the next game, rendered: its time sets the offset
  }
}

void GeneratedGamesSource::rewind() {
  seed_ = first_seed_;
  offset_s_ = 0.0;
  last_time_s_ = 0.0;
  startGame();
}

std::optional<std::uint64_t> generatedGamesSeed(const std::string& name) {
  if (name.rfind(kPrefix, 0) != 0) {
    return std::nullopt;
  }
  const std::string digits = name.substr(std::char_traits<char>::length(kPrefix));
  if (digits.empty() || digits.size() > 18 ||
      digits.find_first_not_of("0123456789") != std::string::npos) {
    throw InputError("--scenario " + name + ": expected games:SEED, SEED a whole number");
  }
  return std::stoull(digits);
}

}  // namespace anchorlab::sim
