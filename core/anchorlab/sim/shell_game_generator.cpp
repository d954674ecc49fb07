#include <algorithm>
#include <cmath>
#include <sstream>

#include <anchorlab/common/error.hpp>
#include <anchorlab/common/json_text.hpp>
#include <anchorlab/sim/noise_source.hpp>
#include <anchorlab/sim/shell_game_generator.hpp>

namespace anchorlab::sim {
namespace {

using json = nlohmann::ordered_json;

// Hard limits. The spacings and the arc radius are where every swap, with the sideways cap
// kShellGameArcSideMax_m, keeps the cups from passing through one another and on the table
// (tests/core/sim/shell_game_generator_test.cpp checks every frame of many games).
constexpr int kMinCups = 3;
constexpr int kMaxCups = 6;
constexpr int kMinSwaps = 1;
constexpr int kMaxSwaps = 20;
constexpr double kMinSpeed = 0.5;
constexpr double kMaxSpeed = 2.0;
constexpr double kMinRowSpacing_m = 0.14;
constexpr double kMinArcSpacing_m = 0.15;
constexpr double kMaxSpacing_m = 0.17;
constexpr double kMinArcRadius_m = 2.5;
constexpr double kMaxArcRadius_m = 4.0;
constexpr double kMaxJitter_m = 0.004;

// The holder starts this far behind its place, so the hidden object is seen before the cover.
constexpr double kHolderBehind_m = 0.12;
constexpr double kShuffleStart_s = 3.5;
constexpr double kLift_m = 0.15;
constexpr double kLiftDuration_s = 0.8;
constexpr double kDownAfter_s = 1.3;
constexpr double kLiftEvery_s = 2.5;

std::string formatNumber(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

[[noreturn]] void fail(const std::string& field, const std::string& problem) {
  throw InputError(field + ": " + problem);
}

void requireWithin(const std::string& field, double value, double low, double high) {
  if (!(value >= low - 1e-12 && value <= high + 1e-12)) {
    fail(field, "expected " + formatNumber(low) + " to " + formatNumber(high) + ", got " +
                    formatNumber(value));
  }
}

void requireColour(const std::string& field, const std::string& name) {
  if (!shellGameColour(name)) {
    std::string names;
    for (const NamedColour& colour : shellGamePalette()) {
      names += (names.empty() ? "" : ", ") + colour.name;
    }
    fail(field, "unknown colour '" + name + "' (expected one of " + names + ")");
  }
}

void requireHiddenClass(const std::string& field, const std::string& name) {
  if (name != "block" && name != "ball") {
    fail(field, "unknown class '" + name + "' (expected block or ball)");
  }
}

// `value` to `decimals` places. Dividing by an exact power of ten gives the double nearest
// the decimal, so 0.55 is written as 0.55, not 0.55000000000000004.
double rounded(double value, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::round(value * scale) / scale + 0.0;  // + 0.0: never -0
}

// Uniform in [low, high] in steps of `step` (both ends reachable).
double drawStepped(NoiseSource& rng, double low, double high, double step) {
  const auto steps = static_cast<std::uint64_t>(std::floor((high - low) / step + 1e-9));
  return rounded(low + step * static_cast<double>(rng.bits() % (steps + 1)), 9);
}

int drawWhole(NoiseSource& rng, int low, int high) {
  return low + static_cast<int>(rng.bits() % static_cast<std::uint64_t>(high - low + 1));
}

std::string cupId(int index) {
  return std::string("cup-") + static_cast<char>('a' + index);
}

json vector3(const Eigen::Vector3d& v) {
  // Rounded to 0.1 mm so the files read well; the generator's draws are coarser than that.
  return json::array({rounded(v.x(), 4), rounded(v.y(), 4), rounded(v.z(), 4)});
}

json rgbJson(const std::string& colour) {
  return vector3(*shellGameColour(colour));
}

std::string describe(const ShellGameSpec& spec) {
  const std::string cups =
      spec.cup_colours.size() == 1 ? spec.cup_colours[0] + " cups" : "cups of different colours";
  std::ostringstream out;
  out << "A generated shell game (anchorlab generate shell-game, seed " << spec.seed
      << "): " << spec.cups << " " << cups << " "
      << (spec.layout == CupLayout::kRow ? "in a row" : "on an arc") << " "
      << formatNumber(spec.spacing_m) << " m apart; a " << spec.hidden_colour << " "
      << spec.hidden_class << " is covered by " << cupId(spec.holder) << "; " << spec.swaps
      << " swaps of " << (spec.non_neighbour_swaps ? "any two cups" : "neighbours only") << " at "
      << formatNumber(spec.speed) << "x speed; then each cup is lifted and put back in turn.";
  return out.str();
}

}  // namespace

const char* cupLayoutName(CupLayout layout) {
  return layout == CupLayout::kRow ? "row" : "arc";
}

CupLayout cupLayoutFromName(const std::string& name) {
  if (name == "row") {
    return CupLayout::kRow;
  }
  if (name == "arc") {
    return CupLayout::kArc;
  }
  throw std::invalid_argument("unknown layout '" + name + "' (expected row or arc)");
}

const std::vector<NamedColour>& shellGamePalette() {
  // Saturated enough (≥ 0.6) and bright enough that each grounds to its own word under the
  // default light; hues mid-bin (red 0°, orange 24°, yellow 51°, green 128°, cyan 185°,
  // blue 229°, purple 277°, pink 336°).
  static const std::vector<NamedColour> palette = {
      {"red", {0.70, 0.12, 0.10}},    {"orange", {0.80, 0.35, 0.05}},
      {"yellow", {0.85, 0.72, 0.10}}, {"green", {0.10, 0.60, 0.15}},
      {"cyan", {0.10, 0.60, 0.65}},   {"blue", {0.08, 0.20, 0.75}},
      {"purple", {0.45, 0.12, 0.65}}, {"pink", {0.85, 0.30, 0.55}},
  };
  return palette;
}

std::optional<Eigen::Vector3d> shellGameColour(const std::string& name) {
  for (const NamedColour& colour : shellGamePalette()) {
    if (colour.name == name) {
      return colour.rgb;
    }
  }
  return std::nullopt;
}

void checkShellGameSpec(const ShellGameSpec& spec) {
  requireWithin("cups", spec.cups, kMinCups, kMaxCups);
  if (spec.cup_colours.size() != 1 && spec.cup_colours.size() != std::size_t(spec.cups)) {
    fail("cup_colours", "expected 1 or " + std::to_string(spec.cups) + " colours, got " +
                            std::to_string(spec.cup_colours.size()));
  }
  for (std::size_t i = 0; i < spec.cup_colours.size(); ++i) {
    requireColour("cup_colours/" + std::to_string(i), spec.cup_colours[i]);
  }
  requireHiddenClass("hidden_class", spec.hidden_class);
  requireColour("hidden_colour", spec.hidden_colour);
  requireWithin("holder", spec.holder, 0, spec.cups - 1);
  requireWithin("swaps", spec.swaps, kMinSwaps, kMaxSwaps);
  requireWithin("speed", spec.speed, kMinSpeed, kMaxSpeed);
  requireWithin("spacing_m", spec.spacing_m,
                spec.layout == CupLayout::kRow ? kMinRowSpacing_m : kMinArcSpacing_m,
                kMaxSpacing_m);
  if (spec.layout == CupLayout::kArc) {
    requireWithin("arc_radius_m", spec.arc_radius_m, kMinArcRadius_m, kMaxArcRadius_m);
  }
  requireWithin("jitter_m", spec.jitter_m, 0.0, kMaxJitter_m);
}

ShellGameSpec randomShellGameSpec(std::uint64_t seed, const ShellGameRanges& ranges) {
  auto range = [](const std::string& name, double low, double high, double hard_low,
                  double hard_high) {
    if (low > high) {
      fail("ranges." + name,
           "the minimum " + formatNumber(low) + " is above the maximum " + formatNumber(high));
    }
    requireWithin("ranges.min_" + name, low, hard_low, hard_high);
    requireWithin("ranges.max_" + name, high, hard_low, hard_high);
  };
  range("cups", ranges.min_cups, ranges.max_cups, kMinCups, kMaxCups);
  range("swaps", ranges.min_swaps, ranges.max_swaps, kMinSwaps, kMaxSwaps);
  range("speed", ranges.min_speed, ranges.max_speed, kMinSpeed, kMaxSpeed);
  range("row_spacing_m", ranges.min_row_spacing_m, ranges.max_row_spacing_m, kMinRowSpacing_m,
        kMaxSpacing_m);
  range("arc_spacing_m", ranges.min_arc_spacing_m, ranges.max_arc_spacing_m, kMinArcSpacing_m,
        kMaxSpacing_m);
  range("arc_radius_m", ranges.min_arc_radius_m, ranges.max_arc_radius_m, kMinArcRadius_m,
        kMaxArcRadius_m);
  requireWithin("ranges.max_jitter_m", ranges.max_jitter_m, 0.0, kMaxJitter_m);
  requireWithin("ranges.non_neighbour_share", ranges.non_neighbour_share, 0.0, 1.0);
  requireWithin("ranges.arc_share", ranges.arc_share, 0.0, 1.0);
  requireWithin("ranges.distinct_colour_share", ranges.distinct_colour_share, 0.0, 1.0);
  std::vector<std::string> colours = ranges.cup_colours;
  if (colours.empty()) {
    for (const NamedColour& colour : shellGamePalette()) {
      colours.push_back(colour.name);
    }
  }
  for (std::size_t i = 0; i < colours.size(); ++i) {
    requireColour("ranges.cup_colours/" + std::to_string(i), colours[i]);
  }
  if (ranges.hidden_classes.empty()) {
    fail("ranges.hidden_classes", "expected at least one class");
  }
  for (std::size_t i = 0; i < ranges.hidden_classes.size(); ++i) {
    requireHiddenClass("ranges.hidden_classes/" + std::to_string(i), ranges.hidden_classes[i]);
  }

  // The game's draws come from their own stream, so the scenario seed (the shuffle's swaps and
  // the noise) and the game's fields are not the same numbers.
  NoiseSource rng(seed ^ 0x5348454C4C47414Dull);
  ShellGameSpec spec;
  spec.seed = seed;
  spec.cups = drawWhole(rng, ranges.min_cups, ranges.max_cups);
  spec.swaps = drawWhole(rng, ranges.min_swaps, ranges.max_swaps);
  spec.speed = drawStepped(rng, ranges.min_speed, ranges.max_speed, 0.05);
  spec.non_neighbour_swaps = rng.uniform() < ranges.non_neighbour_share;
  spec.layout = rng.uniform() < ranges.arc_share ? CupLayout::kArc : CupLayout::kRow;
  spec.spacing_m =
      spec.layout == CupLayout::kRow
          ? drawStepped(rng, ranges.min_row_spacing_m, ranges.max_row_spacing_m, 0.005)
          : drawStepped(rng, ranges.min_arc_spacing_m, ranges.max_arc_spacing_m, 0.005);
  spec.arc_radius_m = drawStepped(rng, ranges.min_arc_radius_m, ranges.max_arc_radius_m, 0.1);
  spec.jitter_m = drawStepped(rng, 0.0, ranges.max_jitter_m, 0.001);
  const bool distinct =
      rng.uniform() < ranges.distinct_colour_share && colours.size() >= std::size_t(spec.cups);
  spec.cup_colours.clear();
  if (distinct) {
    // A partial Fisher–Yates shuffle of the allowed colours.
    for (int i = 0; i < spec.cups; ++i) {
      const std::size_t j = i + rng.bits() % (colours.size() - i);
      std::swap(colours[i], colours[j]);
      spec.cup_colours.push_back(colours[i]);
    }
  } else {
    spec.cup_colours.push_back(colours[rng.bits() % colours.size()]);
  }
  spec.hidden_class = ranges.hidden_classes[rng.bits() % ranges.hidden_classes.size()];
  // Never a cup's colour, so a revealed object is not mistaken for a cup by its colour alone.
  std::vector<std::string> hidden_colours;
  for (const NamedColour& colour : shellGamePalette()) {
    if (std::find(spec.cup_colours.begin(), spec.cup_colours.end(), colour.name) ==
        spec.cup_colours.end()) {
      hidden_colours.push_back(colour.name);
    }
  }
  spec.hidden_colour = hidden_colours[rng.bits() % hidden_colours.size()];
  spec.holder = drawWhole(rng, 0, spec.cups - 1);
  return spec;
}

Eigen::Vector3d shellGamePlace(const ShellGameSpec& spec, int index) {
  const double centred = index - (spec.cups - 1) / 2.0;
  if (spec.layout == CupLayout::kRow) {
    return {centred * spec.spacing_m, kShellGameRowY_m, 0.0};
  }
  // Neighbours a chord of spacing_m apart; the arc's middle and its ends straddle the row's
  // depth, the ends nearer the camera.
  const double step = 2.0 * std::asin(spec.spacing_m / (2.0 * spec.arc_radius_m));
  const double end_angle = (spec.cups - 1) / 2.0 * step;
  const double sagitta_m = spec.arc_radius_m * (1.0 - std::cos(end_angle));
  const double angle = centred * step;
  return {spec.arc_radius_m * std::sin(angle),
          kShellGameRowY_m + sagitta_m / 2.0 - spec.arc_radius_m * (1.0 - std::cos(angle)), 0.0};
}

json shellGameJson(const ShellGameSpec& spec) {
  checkShellGameSpec(spec);
  json objects = json::array();
  json cup_ids = json::array();
  for (int i = 0; i < spec.cups; ++i) {
    Eigen::Vector3d position = shellGamePlace(spec, i);
    if (i == spec.holder) {
      position.y() += kHolderBehind_m;
    }
    const std::string& colour = spec.cup_colours[spec.cup_colours.size() == 1 ? 0 : i];
    objects.push_back(
        {{"id", cupId(i)},
         {"class", "cup"},
         {"shape", "cup"},
         {"size", {kShellGameCupDiameter_m, kShellGameCupDiameter_m, kShellGameCupHeight_m}},
         {"color", rgbJson(colour)},
         {"position", vector3(position)}});
    cup_ids.push_back(cupId(i));
  }
  const bool block = spec.hidden_class == "block";
  const double hidden_size_m = block ? 0.04 : 0.06;
  objects.push_back({{"id", spec.hidden_class},
                     {"class", spec.hidden_class},
                     {"shape", block ? "box" : "sphere"},
                     {"size", {hidden_size_m, hidden_size_m, hidden_size_m}},
                     {"color", rgbJson(spec.hidden_colour)},
                     {"position", vector3(shellGamePlace(spec, spec.holder))}});

  const std::string holder = cupId(spec.holder);
  const double swap_s = rounded(kShellGameSwapDuration_s / spec.speed, 3);
  const double pause_s = rounded(kShellGamePause_s / spec.speed, 3);
  const double shuffle_end_s = kShuffleStart_s + spec.swaps * swap_s + (spec.swaps - 1) * pause_s;
  json timeline = json::array();
  timeline.push_back({{"action", "cover"},
                      {"cup", holder},
                      {"object", spec.hidden_class},
                      {"at", 1.0},
                      {"duration", 1.5},
                      {"arc_height", 0.15},
                      {"comment", "the " + spec.hidden_class + " is inside " + holder +
                                      " from 2.5 s on, to the end"}});
  timeline.push_back({{"action", "shuffle"},
                      {"cups", cup_ids},
                      {"at", kShuffleStart_s},
                      {"swaps", spec.swaps},
                      {"swap_duration", swap_s},
                      {"pause", pause_s},
                      {"path", "arc"},
                      {"jitter", spec.jitter_m},
                      {"pairs", spec.non_neighbour_swaps ? "any" : "neighbours"},
                      {"arc_side_max", kShellGameArcSideMax_m},
                      {"comment", "ends at " + formatNumber(rounded(shuffle_end_s, 3)) + " s"}});
  double lift_s = rounded(shuffle_end_s + kLiftDuration_s, 3);
  for (int i = 0; i < spec.cups; ++i) {
    const std::string cup = cupId(i);
    timeline.push_back({{"action", "lift"},
                        {"cup", cup},
                        {"at", lift_s},
                        {"duration", kLiftDuration_s},
                        {"height", kLift_m}});
    const double down_s = rounded(lift_s + kDownAfter_s, 3);
    if (i == spec.holder) {
      timeline.push_back({{"action", "cover"},
                          {"cup", cup},
                          {"object", spec.hidden_class},
                          {"at", down_s},
                          {"duration", kLiftDuration_s},
                          {"arc_height", 0.0},
                          {"comment", "straight back down over the " + spec.hidden_class}});
    } else {
      timeline.push_back({{"action", "move"},
                          {"object", cup},
                          {"at", down_s},
                          {"duration", kLiftDuration_s},
                          {"by", {0.0, 0.0, -kLift_m}}});
    }
    lift_s = rounded(lift_s + kLiftEvery_s, 3);
  }
  const double duration_s =
      rounded(lift_s - kLiftEvery_s + kDownAfter_s + kLiftDuration_s + 0.5, 3);
  return {
      {"name", "shell-game-" + std::to_string(spec.seed)},
      {"description", describe(spec)},
      {"seed", spec.seed},
      {"duration", duration_s},
      {"fps", 30},
      {"camera", {{"preset", "qhd"}, {"position", {0.0, -0.9, 0.6}}, {"look_at", {0.0, 0.1, 0.0}}}},
      {"objects", objects},
      {"timeline", timeline}};
}

std::string shellGameText(const ShellGameSpec& spec) {
  return compactJsonText(shellGameJson(spec)) + "\n";
}

Scenario shellGameScenario(const ShellGameSpec& spec) {
  std::istringstream in(shellGameText(spec));
  return readScenario(in, "generated:shell-game/seed=" + std::to_string(spec.seed));
}

}  // namespace anchorlab::sim
