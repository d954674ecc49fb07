#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <anchorlab/sim/scenario.hpp>

#include <Eigen/Core>

namespace anchorlab::sim {

/// How the cups stand when the game starts.
enum class CupLayout {
  kRow,  ///< "row": along x, evenly spaced, at y = kShellGameRowY_m
  kArc,  ///< "arc": on a circle arc whose ends come towards the camera, evenly spaced
};

/// "row", "arc"; and back (throws std::invalid_argument for another name).
const char* cupLayoutName(CupLayout layout);
CupLayout cupLayoutFromName(const std::string& name);

/// A colour the generator can give a cup or the hidden object: its colour word (what
/// anchoring::colorWord grounds it to when rendered under the default light) and its albedo.
struct NamedColour {
  std::string name;
  /// Linear RGB, each in [0, 1].
  Eigen::Vector3d rgb;
};

/// The generator's palette, one colour per chromatic word of the colour grounding: red, orange,
/// yellow, green, cyan, blue, purple, pink (red, green and blue are the shipped scenarios').
const std::vector<NamedColour>& shellGamePalette();

/// The albedo of palette colour `name`, or nothing for a name not in the palette.
std::optional<Eigen::Vector3d> shellGameColour(const std::string& name);

/// Depth of the row (and of the middle of an arc), metres: the cups stand at y = 0.05, so a
/// swap that goes kShellGameArcSideMax_m to either side stays on the table and in view.
inline constexpr double kShellGameRowY_m = 0.05;
/// The most a cup goes to the side in a swap (the shuffle's `arc_side_max`), metres.
inline constexpr double kShellGameArcSideMax_m = 0.25;
/// Cups are the shipped ones: 0.09 m wide, 0.10 m high.
inline constexpr double kShellGameCupDiameter_m = 0.09;
inline constexpr double kShellGameCupHeight_m = 0.10;
/// Seconds of one swap and of the pause after it at speed 1 (the shipped game's).
inline constexpr double kShellGameSwapDuration_s = 1.2;
inline constexpr double kShellGamePause_s = 0.3;

/// One shell game: cups on the table, one of them put over a hidden object, a shuffle, then
/// every cup lifted and put back in turn. Every field has hard limits (checkShellGameSpec);
/// randomShellGameSpec draws them from ShellGameRanges.
struct ShellGameSpec {
  /// Number of cups, 3 … 6. Their ids are cup-a, cup-b, … in place order (left to right).
  int cups = 3;
  /// Palette names: one (every cup that colour, identical twins) or one per cup.
  std::vector<std::string> cup_colours{"red"};
  /// What the cup covers: "block" (a 0.04 m cube) or "ball" (0.06 m across); also its id.
  std::string hidden_class = "block";
  /// Palette name of the hidden object.
  std::string hidden_colour = "green";
  /// The cup (0-based place index) that covers the hidden object; it holds it to the end.
  int holder = 1;
  /// Swaps of the shuffle, 1 … 20.
  int swaps = 6;
  /// Speed of the shuffle, 0.5 … 2: a swap takes kShellGameSwapDuration_s / speed seconds and
  /// the pause after it kShellGamePause_s / speed.
  double speed = 1.0;
  /// Whether any two cups may swap (true) or only cups on neighbouring places (false).
  bool non_neighbour_swaps = true;
  CupLayout layout = CupLayout::kRow;
  /// Distance between the centres of neighbouring places, metres: 0.14 … 0.17 in a row,
  /// 0.15 … 0.17 on an arc (the chord).
  double spacing_m = 0.15;
  /// Radius of the arc, metres, 2.5 … 4 (only for CupLayout::kArc).
  double arc_radius_m = 3.0;
  /// The shuffle's jitter: each cup ends a swap up to this far off the other's place, metres,
  /// 0 … 0.004.
  double jitter_m = 0.002;
  /// The scenario's seed: the shuffle's swaps and the sensor noise.
  std::uint64_t seed = 0;
};

/// Where randomShellGameSpec draws each field from (uniformly; whole numbers inclusive). The
/// defaults are the generator's documented ranges; every range must lie within the hard
/// limits of ShellGameSpec.
struct ShellGameRanges {
  int min_cups = 3;
  int max_cups = 6;
  int min_swaps = 3;
  int max_swaps = 10;
  /// Drawn in steps of 0.05.
  double min_speed = 0.5;
  double max_speed = 2.0;
  /// Probability that a game allows non-neighbour swaps.
  double non_neighbour_share = 0.5;
  /// Probability that the cups stand on an arc instead of in a row.
  double arc_share = 0.5;
  /// Probability that every cup gets its own colour (by default never: identical twins are
  /// the hard case).
  double distinct_colour_share = 0.0;
  /// Palette names the cups may take; empty: the whole palette.
  std::vector<std::string> cup_colours;
  /// Classes the hidden object may be ("block", "ball").
  std::vector<std::string> hidden_classes{"block", "ball"};
  /// Metres, drawn in steps of 0.005 (row, arc chord) and 0.1 (arc radius).
  double min_row_spacing_m = 0.14;
  double max_row_spacing_m = 0.17;
  double min_arc_spacing_m = 0.15;
  double max_arc_spacing_m = 0.17;
  double min_arc_radius_m = 2.5;
  double max_arc_radius_m = 4.0;
  /// Metres, drawn in steps of 0.001 from [0, max_jitter_m].
  double max_jitter_m = 0.004;
};

/// Throws InputError "FIELD: problem" (e.g. "cups: expected 3 to 6, got 7") for the first field
/// of `spec` outside its limits, an unknown colour or class, or a holder that is not a cup.
void checkShellGameSpec(const ShellGameSpec& spec);

/// Game `seed`: every field drawn from `ranges` by a generator seeded with `seed`, in the
/// order cups, swaps, speed, non-neighbour swaps, layout, spacing, arc radius, jitter, cup
/// colours, hidden class, hidden colour (never a cup's), holder; the scenario seed is `seed`.
/// The same seed and ranges give the same game on every platform. Throws InputError when a
/// range is empty, outside the hard limits, or names an unknown colour or class.
ShellGameSpec randomShellGameSpec(std::uint64_t seed, const ShellGameRanges& ranges = {});

/// The scenario document of `spec` (resources/schemas/scenario.schema.json), its keys in the
/// order a person would write them: the cups on
/// their places, the holder 0.12 m behind its place and the hidden object on that place; the
/// holder covers it (1 s – 2.5 s); the shuffle starts at 3.5 s; 0.8 s after it ends the cups
/// are lifted 0.15 m in id order, 2.5 s apart, each put back 1.3 s after its lift (the holder
/// straight back over the hidden object); the game ends 0.5 s after the last cup is down.
/// Throws InputError as checkShellGameSpec.
nlohmann::ordered_json shellGameJson(const ShellGameSpec& spec);

/// shellGameJson(spec) as the text `anchorlab generate shell-game` writes: keys in the order
/// above, two-space indents, lists of numbers and small objects on one line, a final newline.
std::string shellGameText(const ShellGameSpec& spec);

/// readScenario of shellGameJson(spec), its source "generated:shell-game/seed=S": exactly the
/// scenario a user gets from the file `anchorlab generate shell-game` writes.
Scenario shellGameScenario(const ShellGameSpec& spec);

/// Where place `index` (0 … spec.cups − 1) of `spec` is on the table, metres (z = 0).
Eigen::Vector3d shellGamePlace(const ShellGameSpec& spec, int index);

}  // namespace anchorlab::sim
