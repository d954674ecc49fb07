#pragma once

#include <cstdint>
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include <anchorlab/sim/camera.hpp>
#include <anchorlab/sim/noise_model.hpp>
#include <anchorlab/sim/scene.hpp>

#include <Eigen/Core>

namespace anchorlab::sim {

/// How a timed change runs from its start (s = 0) to its end (s = 1).
enum class Easing {
  kLinear,     ///< "linear": e(s) = s, constant speed
  kEaseInOut,  ///< "ease-in-out": smoothstep e(s) = 3s² − 2s³, starts and ends at rest
};

/// e(s) with s clamped to [0, 1] first.
double ease(Easing easing, double s);
/// "linear", "ease-in-out"; and back (throws std::invalid_argument for another name).
const char* easingName(Easing easing);
Easing easingFromName(const std::string& name);

/// The paths of a shuffle's swaps.
enum class SwapPath {
  kArc,       ///< "arc": the two cups pass each other on opposite sides of the line between them
  kStraight,  ///< "straight": along the line between them (they pass through each other)
};

/// Which two cups a shuffle's swap may take.
enum class SwapPairs {
  kAny,         ///< "any": any two of the cups
  kNeighbours,  ///< "neighbours": the cups on two places next to each other in the list's order
};

/// What an action does; the rules are in resources/scenarios/README.md.
enum class ActionKind {
  kMove,     ///< "move" (any free object) or "carry" (a hand): to a position over the duration
  kCover,    ///< "cover": a cup is put over an object, which is then contained in the cup
  kUncover,  ///< "uncover" or "lift": a cup goes up; what it contained stays on the table
  kGrasp,    ///< "grasp": a hand goes to an object and takes it; the object is then carried
  kRelease,  ///< "release": the hand puts down what it carries (instant)
  kReveal,   ///< "reveal": an object hidden from the start appears (instant)
  kShuffle,  ///< "shuffle": random swaps of the positions of a list of cups
};

/// One object of a scenario as it is at t = 0.
struct ScenarioObject {
  /// Ground-truth id, unique in the scenario, e.g. "cup-a".
  std::string id;
  /// Class label the classifier should give, e.g. "cup".
  std::string class_label;
  Shape shape = Shape::kBox;
  /// Metres; meaning per shape in Shape.
  Eigen::Vector3d size_m = Eigen::Vector3d(0.05, 0.05, 0.05);
  /// Albedo, linear RGB, each in [0, 1].
  Eigen::Vector3d color_rgb = Eigen::Vector3d(0.5, 0.5, 0.5);
  /// Origin of the object frame (centre of its bottom), world frame, metres; z = 0 stands on
  /// the table.
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  /// Rotation about the world z axis, degrees, counter-clockwise seen from above.
  double yaw_deg = 0.0;
  /// Not in the scene until a `reveal` action brings it in.
  bool hidden_at_start = false;
};

/// A change of the light starting at `at_s`: each given value goes from what it is then to the
/// target over `duration_s`; values not given stay as they are.
struct LightChange {
  /// Start, seconds from the start of the scenario.
  double at_s = 0.0;
  /// Seconds; 0 is a step.
  double duration_s = 0.0;
  Easing easing = Easing::kEaseInOut;
  /// Targets, as in Light (ambient and diffuse factors ≥ 0; direction towards the light).
  std::optional<double> ambient;
  std::optional<double> diffuse;
  std::optional<Eigen::Vector3d> direction;
};

/// One timeline entry. Which fields an action uses is listed per field; the others keep their
/// defaults.
struct Action {
  ActionKind kind = ActionKind::kMove;
  /// The keyword as written ("lift" for an uncover, "carry" for a move of a hand), for messages.
  std::string keyword = "move";
  /// Start, seconds from the start of the scenario.
  double at_s = 0.0;
  /// Seconds the motion takes (move, carry, cover, uncover, grasp); 0 = instant.
  double duration_s = 1.0;
  Easing easing = Easing::kEaseInOut;
  /// move: the object moved; cover: the object covered; grasp: the object taken; reveal: the
  /// object that appears. A carry stores its hand here.
  std::string object;
  /// cover, uncover: the cup.
  std::string cup;
  /// grasp, release: the hand; reveal: optional, the object appears under this hand.
  std::string hand;
  /// move, carry: target of the object frame origin (world, metres). uncover: target of the cup
  /// (instead of `height_m`). release: where the object is put (default: on the table under the
  /// hand). reveal: where the object appears (default: its initial position, or under `hand`).
  std::optional<Eigen::Vector3d> to_m;
  /// move, carry: instead of `to_m`, the displacement from where the object is at `at_s`
  /// (metres), for objects whose place is drawn at random (a cup after a shuffle).
  std::optional<Eigen::Vector3d> by_m;
  /// move, carry: target yaw, degrees (turns the short way); unset keeps the yaw.
  std::optional<double> yaw_deg;
  /// move, carry, cover, uncover, grasp: the path rises by this much in its middle (metres,
  /// sin-shaped); unset: 0, except for a cover where it is the cup's height.
  std::optional<double> arc_height_m;
  /// uncover: how far the cup goes straight up when `to_m` is unset, metres.
  double height_m = 0.15;
  /// shuffle: the cups (at least two, distinct).
  std::vector<std::string> cups;
  /// shuffle: number of swaps (≥ 1).
  int swaps = 1;
  /// shuffle: seconds per swap (> 0) and seconds of rest between two swaps (≥ 0).
  double swap_duration_s = 1.0;
  double pause_s = 0.0;
  SwapPath path = SwapPath::kArc;
  /// shuffle: which pairs may swap. The places are where the listed cups stand when the shuffle
  /// starts, in the order of `cups`; place i neighbours places i − 1 and i + 1.
  SwapPairs pairs = SwapPairs::kAny;
  /// shuffle, path arc: the most the cups go to the side at the middle of a swap, metres (> 0);
  /// unset: half the distance between the two cups, however far apart they are.
  std::optional<double> arc_side_max_m;
  /// shuffle: each cup ends its swap up to this far (metres, uniform in x and y) from the other
  /// cup's place; drawn from the seed.
  double jitter_m = 0.0;
};

/// A scripted tabletop scenario: the room, camera, sensor noise, objects and timeline. Read from
/// JSON (resources/schemas/scenario.schema.json; guide in resources/scenarios/README.md).
struct Scenario {
  /// Short name, e.g. "shell-game".
  std::string name;
  /// One or two sentences for people.
  std::string description;
  /// Where it was read from (a path, or "builtin:NAME"); prefixes every message about it.
  std::string source;
  /// Seeds every random part: shuffles, jitter, sensor noise.
  std::uint64_t seed = 0;
  /// Seconds; frames run from 0 to duration_s inclusive.
  double duration_s = 10.0;
  /// Frames per second (> 0).
  double fps = 30.0;
  /// Kinect2 stream of kinect2Preset(): "sd" or "qhd".
  std::string camera_preset = "qhd";
  CameraPose camera;
  NoiseModel noise;
  Room room;
  /// The light at t = 0, and its changes over time (in any order).
  Light light;
  std::vector<LightChange> light_changes;
  std::vector<ScenarioObject> objects;
  /// The actions, in the order written; when two of them move the same object at the same
  /// time, the later-listed one wins.
  std::vector<Action> timeline;
};

/// Parses a scenario in JSON and checks its timeline (the same checks as ScenarioPlayer).
/// Throws InputError with one line "SOURCE: /json/pointer: problem", e.g.
/// "shell.json: /timeline/3/object: unknown object 'cup-z'", or "SOURCE: invalid JSON at line
/// L, column C: problem".
Scenario readScenario(std::istream& in, const std::string& source);

/// Reads the file at `path` (its path is the source); InputError also when it cannot be read.
Scenario readScenarioFile(const std::string& path);

/// The same scenario with another seed: every random part (shuffles, jitter, noise) is redrawn.
Scenario withSeed(Scenario scenario, std::uint64_t seed);

}  // namespace anchorlab::sim
