#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <anchorlab/common/error.hpp>
#include <anchorlab/sim/builtin_scenarios.hpp>
#include <anchorlab/sim/scenario.hpp>
#include <anchorlab/sim/scenario_player.hpp>

namespace anchorlab::sim {
namespace {

using nlohmann::json;

// A small valid scenario: a cup, a ball, a hand and an apple, nothing happening.
json baseDocument() {
  return json::parse(R"({
    "name": "test", "duration": 10, "fps": 30,
    "objects": [
      {"id": "cup", "class": "cup", "shape": "cup", "size": [0.09, 0.09, 0.1],
       "color": [0.7, 0.1, 0.1], "position": [0, 0.2, 0]},
      {"id": "ball", "class": "ball", "shape": "sphere", "size": [0.06, 0.06, 0.06],
       "color": [0.1, 0.2, 0.7], "position": [-0.2, 0.1, 0]},
      {"id": "hand", "class": "hand", "shape": "hand", "size": [0.11, 0.19, 0.11],
       "color": [0.8, 0.56, 0.45], "position": [0.2, 0, 0.2]},
      {"id": "apple", "class": "apple", "shape": "ellipsoid", "size": [0.075, 0.075, 0.07],
       "color": [0.7, 0.1, 0.1], "position": [0.1, 0.3, 0]}
    ],
    "timeline": []
  })");
}

Scenario parse(const std::string& text) {
  std::istringstream in(text);
  return readScenario(in, "s.json");
}

std::string errorOfText(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string errorOf(const json& document) {
  return errorOfText(document.dump());
}

json withAction(json document, const json& action) {
  document["timeline"].push_back(action);
  return document;
}

TEST(ScenarioReader, ReadsEveryField) {
  const Scenario s = parse(R"({
    "name": "full", "description": "all of it", "seed": 18446744073709551615,
    "duration": 6.5, "fps": 15,
    "camera": {"preset": "sd", "position": [0.1, -1, 0.7], "look_at": [0, 0.2, 0], "up": [0, 0, 1]},
    "noise": {"depth_sigma_base_m": 0.002, "color_sigma": 0, "edge_dropout": 1},
    "room": {"table_size_m": [1.0, 0.6], "table_rgb": [0.5, 0.4, 0.3], "wall_distance_m": 0.9},
    "light": {"direction": [0, 0, 1], "ambient": 0.3, "diffuse": 0.6},
    "light_changes": [{"at": 2, "duration": 1, "ambient": 0.1, "easing": "linear"}],
    "objects": [
      {"id": "cup", "class": "cup", "shape": "cup", "size": [0.09, 0.09, 0.1],
       "color": [0.7, 0.1, 0.1], "position": [0, 0.2, 0], "yaw_deg": 30},
      {"id": "cup2", "class": "cup", "shape": "cup", "size": [0.09, 0.09, 0.1],
       "color": [0.7, 0.1, 0.1], "position": [0.2, 0.2, 0]},
      {"id": "cube", "class": "block", "shape": "box", "size": [0.04, 0.04, 0.04],
       "color": [0, 1, 0], "position": [0.1, 0.2, 0], "hidden_at_start": true, "comment": "x"}
    ],
    "timeline": [
      {"action": "reveal", "object": "cube", "at": 0.5},
      {"action": "move", "object": "cube", "at": 1, "duration": 2, "to": [0.2, 0.1, 0],
       "yaw_deg": 90, "easing": "linear", "arc_height": 0.05},
      {"action": "cover", "cup": "cup", "object": "cube", "at": 3.5},
      {"action": "shuffle", "cups": ["cup", "cup2"], "at": 5, "swaps": 1, "swap_duration": 0.5,
       "pause": 0.2, "path": "straight", "jitter": 0.01, "easing": "linear",
       "pairs": "neighbours", "arc_side_max": 0.2}
    ]
  })");
  EXPECT_EQ(s.name, "full");
  EXPECT_EQ(s.description, "all of it");
  EXPECT_EQ(s.source, "s.json");
  EXPECT_EQ(s.seed, 18446744073709551615ull);
  EXPECT_DOUBLE_EQ(s.duration_s, 6.5);
  EXPECT_DOUBLE_EQ(s.fps, 15.0);
  EXPECT_EQ(s.camera_preset, "sd");
  EXPECT_DOUBLE_EQ(s.camera.position_m.x(), 0.1);
  EXPECT_DOUBLE_EQ(s.camera.look_at_m.y(), 0.2);
  EXPECT_DOUBLE_EQ(s.noise.depth_sigma_base_m, 0.002);
  EXPECT_DOUBLE_EQ(s.noise.color_sigma, 0.0);
  EXPECT_DOUBLE_EQ(s.noise.edge_dropout, 1.0);
  EXPECT_DOUBLE_EQ(s.noise.flying_pixel_rate, NoiseModel{}.flying_pixel_rate);
  EXPECT_DOUBLE_EQ(s.room.table_size_m.y(), 0.6);
  EXPECT_DOUBLE_EQ(s.room.wall_distance_m, 0.9);
  EXPECT_DOUBLE_EQ(s.room.floor_depth_m, Room{}.floor_depth_m);
  EXPECT_DOUBLE_EQ(s.light.ambient, 0.3);
  ASSERT_EQ(s.light_changes.size(), 1u);
  EXPECT_DOUBLE_EQ(s.light_changes[0].ambient.value(), 0.1);
  EXPECT_FALSE(s.light_changes[0].diffuse.has_value());
  EXPECT_EQ(s.light_changes[0].easing, Easing::kLinear);
  ASSERT_EQ(s.objects.size(), 3u);
  EXPECT_EQ(s.objects[0].shape, Shape::kCup);
  EXPECT_DOUBLE_EQ(s.objects[0].yaw_deg, 30.0);
  EXPECT_FALSE(s.objects[0].hidden_at_start);
  EXPECT_EQ(s.objects[2].class_label, "block");
  EXPECT_TRUE(s.objects[2].hidden_at_start);
  EXPECT_DOUBLE_EQ(s.objects[2].color_rgb.y(), 1.0);
  ASSERT_EQ(s.timeline.size(), 4u);
  EXPECT_EQ(s.timeline[0].kind, ActionKind::kReveal);
  const Action& move = s.timeline[1];
  EXPECT_EQ(move.kind, ActionKind::kMove);
  EXPECT_EQ(move.object, "cube");
  EXPECT_DOUBLE_EQ(move.to_m->x(), 0.2);
  EXPECT_DOUBLE_EQ(move.yaw_deg.value(), 90.0);
  EXPECT_DOUBLE_EQ(move.arc_height_m.value(), 0.05);
  EXPECT_EQ(move.easing, Easing::kLinear);
  const Action& cover = s.timeline[2];
  EXPECT_EQ(cover.kind, ActionKind::kCover);
  EXPECT_DOUBLE_EQ(cover.duration_s, 1.0);  // the default
  EXPECT_EQ(cover.easing, Easing::kEaseInOut);
  const Action& shuffle = s.timeline[3];
  EXPECT_EQ(shuffle.cups, (std::vector<std::string>{"cup", "cup2"}));
  EXPECT_EQ(shuffle.path, SwapPath::kStraight);
  EXPECT_DOUBLE_EQ(shuffle.swap_duration_s, 0.5);
  EXPECT_DOUBLE_EQ(shuffle.jitter_m, 0.01);
  EXPECT_EQ(shuffle.pairs, SwapPairs::kNeighbours);
  EXPECT_DOUBLE_EQ(shuffle.arc_side_max_m.value(), 0.2);
}

TEST(ScenarioReader, DefaultsForOptionalFields) {
  const Scenario s = parse(baseDocument().dump());
  EXPECT_EQ(s.seed, 0u);
  EXPECT_EQ(s.description, "");
  EXPECT_EQ(s.camera_preset, "qhd");
  EXPECT_DOUBLE_EQ(s.camera.position_m.z(), CameraPose{}.position_m.z());
  EXPECT_DOUBLE_EQ(s.light.diffuse, Light{}.diffuse);
  EXPECT_TRUE(s.light_changes.empty());
  EXPECT_DOUBLE_EQ(s.objects[1].yaw_deg, 0.0);
}

TEST(ScenarioReader, InvalidJsonNamesLineAndColumn) {
  const std::string message = errorOfText("{\n  \"name\": \"x\",\n  \"fps\": ,\n}");
  EXPECT_EQ(message.rfind("s.json: invalid JSON at line 3, column 10: ", 0), 0u) << message;
  EXPECT_EQ(errorOfText("").rfind("s.json: invalid JSON at line 1, column 1: ", 0), 0u);
  // A number no double holds (found by the fuzz target) is a clear error too.
  EXPECT_EQ(errorOfText("{\"seed\": 88E880}").rfind("s.json: invalid JSON: number overflow", 0),
            0u)
      << errorOfText("{\"seed\": 88E880}");
}

TEST(ScenarioReader, StructuralErrorsNamePathAndProblem) {
  json d = baseDocument();
  d["colour"] = 1;
  EXPECT_EQ(errorOf(d), "s.json: /colour: unknown field");
  d = baseDocument();
  d["a/b~"] = 1;
  EXPECT_EQ(errorOf(d), "s.json: /a~1b~0: unknown field");
  d = baseDocument();
  d["objects"][0].erase("size");
  EXPECT_EQ(errorOf(d), "s.json: /objects/0/size: missing");
  d = baseDocument();
  d.erase("duration");
  EXPECT_EQ(errorOf(d), "s.json: /duration: missing");
  d = baseDocument();
  d["fps"] = "30";
  EXPECT_EQ(errorOf(d), "s.json: /fps: expected a number");
  d["fps"] = 0;
  EXPECT_EQ(errorOf(d), "s.json: /fps: must be > 0");
  d = baseDocument();
  d["objects"][2]["size"][2] = -0.1;
  EXPECT_EQ(errorOf(d), "s.json: /objects/2/size/2: must be > 0");
  d["objects"][2]["size"] = {0.1, 0.2};
  EXPECT_EQ(errorOf(d), "s.json: /objects/2/size: expected a list of 3 numbers");
  d = baseDocument();
  d["objects"][1]["color"][1] = 1.5;
  EXPECT_EQ(errorOf(d), "s.json: /objects/1/color/1: must be in [0, 1]");
  d = baseDocument();
  d["objects"][1]["shape"] = "pyramid";
  EXPECT_EQ(errorOf(d),
            "s.json: /objects/1/shape: unknown shape 'pyramid' (expected box, sphere, cylinder, "
            "cup, ellipsoid or hand)");
  d = baseDocument();
  d["objects"][1]["hidden_at_start"] = 1;
  EXPECT_EQ(errorOf(d), "s.json: /objects/1/hidden_at_start: expected true or false");
  d = baseDocument();
  d["objects"][3]["id"] = "ball";
  EXPECT_EQ(errorOf(d), "s.json: /objects/3/id: object 'ball' is defined twice");
  d = baseDocument();
  d["seed"] = -1;
  EXPECT_EQ(errorOf(d), "s.json: /seed: expected a whole number ≥ 0");
  d = baseDocument();
  d["camera"] = {{"preset", "hd"}};
  EXPECT_EQ(errorOf(d), "s.json: /camera/preset: unknown preset 'hd' (expected sd or qhd)");
  d = baseDocument();
  d["timeline"] = json::object();
  EXPECT_EQ(errorOf(d), "s.json: /timeline: expected a list");
  EXPECT_EQ(errorOfText("[1, 2]"), "s.json: /: expected an object");
}

TEST(ScenarioReader, ActionErrorsNamePathAndProblem) {
  const json d = baseDocument();
  EXPECT_EQ(errorOf(withAction(
                d, {{"action", "move"}, {"object", "cup-z"}, {"at", 1}, {"to", {0, 0, 0}}})),
            "s.json: /timeline/0/object: unknown object 'cup-z'");
  EXPECT_EQ(errorOf(withAction(d, {{"action", "jump"}, {"at", 1}})),
            "s.json: /timeline/0/action: unknown action 'jump' (expected move, carry, cover, "
            "uncover, lift, grasp, release, reveal or shuffle)");
  EXPECT_EQ(errorOf(withAction(d, {{"action", "move"}, {"object", "ball"}, {"at", 1}})),
            "s.json: /timeline/0/to: missing (or give by)");
  EXPECT_EQ(
      errorOf(withAction(
          d, {{"action", "move"}, {"object", "ball"}, {"at", 1}, {"to", {0, 0, 0}}, {"speed", 2}})),
      "s.json: /timeline/0/speed: unknown field");
  EXPECT_EQ(errorOf(withAction(d, {{"action", "move"},
                                   {"object", "ball"},
                                   {"at", 1},
                                   {"to", {0, 0, 0}},
                                   {"easing", "bounce"}})),
            "s.json: /timeline/0/easing: unknown easing 'bounce' (expected linear or ease-in-out)");
  EXPECT_EQ(errorOf(withAction(
                d, {{"action", "cover"}, {"cup", "ball"}, {"object", "apple"}, {"at", 1}})),
            "s.json: /timeline/0/cup: 'ball' is a sphere, but the cup of a cover must be a cup");
  EXPECT_EQ(errorOf(withAction(
                d, {{"action", "move"}, {"object", "ball"}, {"at", 12}, {"to", {0, 0, 0}}})),
            "s.json: /timeline/0/at: 12 s is outside the scenario [0, 10 s]");
  EXPECT_EQ(
      errorOf(withAction(
          d,
          {{"action", "move"}, {"object", "ball"}, {"at", 8}, {"duration", 5}, {"to", {0, 0, 0}}})),
      "s.json: /timeline/0/duration: the action ends at 13 s, after the end of the scenario "
      "(10 s)");
  EXPECT_EQ(errorOf(withAction(d, {{"action", "release"}, {"hand", "hand"}, {"at", 1}})),
            "s.json: /timeline/0/hand: hand 'hand' carries nothing at 1 s");
  EXPECT_EQ(errorOf(withAction(d, {{"action", "reveal"}, {"object", "ball"}, {"at", 1}})),
            "s.json: /timeline/0/object: 'ball' is not hidden_at_start, so it cannot be revealed");
  EXPECT_EQ(
      errorOf(withAction(d, {{"action", "shuffle"}, {"cups", {"cup"}}, {"at", 1}, {"swaps", 2}})),
      "s.json: /timeline/0/cups: a shuffle needs at least two cups");
  EXPECT_EQ(errorOf(withAction(
                d, {{"action", "shuffle"}, {"cups", {"cup", "ball"}}, {"at", 1}, {"swaps", 2}})),
            "s.json: /timeline/0/cups/1: 'ball' is a sphere, but a cup of a shuffle must be a cup");
  EXPECT_EQ(errorOf(withAction(
                d, {{"action", "shuffle"}, {"cups", {"cup", "cup"}}, {"at", 1}, {"swaps", 2.5}})),
            "s.json: /timeline/0/swaps: expected a whole number from 1 to 100000");
  EXPECT_EQ(errorOf(withAction(d, {{"action", "shuffle"},
                                   {"cups", {"cup", "cup"}},
                                   {"at", 1},
                                   {"swaps", 2},
                                   {"pairs", "far"}})),
            "s.json: /timeline/0/pairs: unknown pairs 'far' (expected any or neighbours)");
  EXPECT_EQ(errorOf(withAction(d, {{"action", "shuffle"},
                                   {"cups", {"cup", "cup"}},
                                   {"at", 1},
                                   {"swaps", 2},
                                   {"arc_side_max", 0}})),
            "s.json: /timeline/0/arc_side_max: must be > 0");
  EXPECT_EQ(errorOf(withAction(d, {{"action", "reveal"},
                                   {"object", "ball"},
                                   {"at", 1},
                                   {"to", {0, 0, 0}},
                                   {"hand", "hand"}})),
            "s.json: /timeline/0/hand: give either to or hand, not both");
  EXPECT_EQ(
      errorOf(withAction(d, {{"action", "grasp"}, {"hand", "hand"}, {"object", "cup"}, {"at", 1}})),
      "s.json: /timeline/0/object: 'cup' is a cup; cups and hands cannot be grasped");
}

TEST(ScenarioReader, TimelineStateErrors) {
  json d = baseDocument();
  d = withAction(d, {{"action", "cover"}, {"cup", "cup"}, {"object", "ball"}, {"at", 1}});
  EXPECT_EQ(errorOf(withAction(
                d, {{"action", "move"}, {"object", "ball"}, {"at", 3}, {"to", {0, 0, 0}}})),
            "s.json: /timeline/1/object: 'ball' is inside cup 'cup' at 3 s (move the cup, or "
            "uncover it first)");
  EXPECT_EQ(errorOf(withAction(
                d, {{"action", "move"}, {"object", "cup"}, {"at", 1.5}, {"to", {0, 0, 0}}})),
            "s.json: /timeline/1/object: 'cup' is busy with the cover of /timeline/0 from 1 s to "
            "2 s");
  EXPECT_EQ(
      errorOf(withAction(d, {{"action", "cover"}, {"cup", "cup"}, {"object", "apple"}, {"at", 4}})),
      "s.json: /timeline/1/cup: cup 'cup' already contains 'ball' at 4 s");
  // The hand of the brief's size is too small for the apple (its hollow is 0.072 × 0.056 m).
  json small = baseDocument();
  small["objects"][2]["size"] = {0.10, 0.18, 0.08};
  EXPECT_EQ(errorOf(withAction(
                small, {{"action", "grasp"}, {"hand", "hand"}, {"object", "apple"}, {"at", 1}})),
            "s.json: /timeline/0/object: 'apple' (0.075 m wide, 0.07 m high) does not fit in the "
            "hollow of hand 'hand' (0.072 m × 0.152 m, 0.056 m high)");
  json hidden = baseDocument();
  hidden["objects"][1]["hidden_at_start"] = true;
  EXPECT_EQ(errorOf(withAction(
                hidden, {{"action", "move"}, {"object", "ball"}, {"at", 1}, {"to", {0, 0, 0}}})),
            "s.json: /timeline/0/object: 'ball' is hidden at 1 s (hidden_at_start and not "
            "revealed before)");
  json lifted = baseDocument();
  lifted["objects"][1]["position"] = {-0.2, 0.1, 0.05};
  EXPECT_EQ(errorOf(withAction(
                lifted, {{"action", "cover"}, {"cup", "cup"}, {"object", "ball"}, {"at", 1}})),
            "s.json: /timeline/0/object: 'ball' is at z = 0.05 m; only an object on the table "
            "(z = 0) can be covered");
  json light = baseDocument();
  light["light_changes"] = {{{"at", 9}, {"duration", 2}, {"ambient", 0.2}}};
  EXPECT_EQ(errorOf(light),
            "s.json: /light_changes/0/duration: the change ends at 11 s, after the end of the "
            "scenario (10 s)");
  light["light_changes"] = {{{"at", 1}}};
  EXPECT_EQ(errorOf(light),
            "s.json: /light_changes/0: a light change needs at least one of ambient, diffuse and "
            "direction");
}

TEST(ScenarioReader, ProgrammaticScenariosAreCheckedByThePlayer) {
  Scenario s = parse(baseDocument().dump());
  s.source = "";
  Action cover;
  cover.kind = ActionKind::kCover;
  cover.keyword = "cover";
  cover.cup = "hand";
  cover.object = "ball";
  s.timeline.push_back(cover);
  try {
    ScenarioPlayer player(s);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "test: /timeline/0/cup: 'hand' is a hand, but the cup of a cover must be a cup");
  }
}

TEST(ScenarioReader, WithSeedReplacesOnlyTheSeed) {
  const Scenario s = builtinScenario("shell-game");
  const Scenario t = withSeed(s, 77);
  EXPECT_EQ(t.seed, 77u);
  EXPECT_EQ(t.name, s.name);
  EXPECT_EQ(t.timeline.size(), s.timeline.size());
}

}  // namespace
}  // namespace anchorlab::sim
