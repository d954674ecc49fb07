#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <anchorlab/sim/builtin_scenarios.hpp>
#include <anchorlab/sim/scenario.hpp>
#include <anchorlab/sim/scenario_player.hpp>

namespace anchorlab::sim {
namespace {

using nlohmann::json;

constexpr double kTol = 1e-9;

json object(const std::string& id, const std::string& shape, const std::vector<double>& size,
            const std::vector<double>& position) {
  return {{"id", id},     {"class", shape},           {"shape", shape},
          {"size", size}, {"color", {0.7, 0.1, 0.1}}, {"position", position}};
}

// A cup, a ball, a hand, a hidden apple, three cups in a row and two blocks in front of the
// outer two; `timeline` is added.
ScenarioPlayer play(const json& timeline, std::optional<std::uint64_t> seed = std::nullopt) {
  json apple = object("apple", "ellipsoid", {0.075, 0.075, 0.07}, {0.1, 0.3, 0});
  apple["hidden_at_start"] = true;
  const json d = {{"name", "test"},
                  {"duration", 20},
                  {"fps", 30},
                  {"seed", 1},
                  {"objects",
                   {object("cup", "cup", {0.09, 0.09, 0.1}, {0, 0.2, 0}),
                    object("ball", "sphere", {0.06, 0.06, 0.06}, {-0.2, 0.1, 0}),
                    object("hand", "hand", {0.11, 0.19, 0.11}, {0.2, 0, 0.2}), apple,
                    object("c1", "cup", {0.09, 0.09, 0.1}, {-0.15, -0.1, 0}),
                    object("c2", "cup", {0.09, 0.09, 0.1}, {0, -0.25, 0}),
                    object("c3", "cup", {0.09, 0.09, 0.1}, {0.15, -0.1, 0}),
                    object("b1", "box", {0.04, 0.04, 0.04}, {-0.15, -0.25, 0}),
                    object("b3", "box", {0.04, 0.04, 0.04}, {0.15, -0.25, 0})}},
                  {"timeline", timeline}};
  std::istringstream in(d.dump());
  return ScenarioPlayer(readScenario(in, "t.json"), seed);
}

const SceneObject& objectIn(const Scene& scene, const std::string& id) {
  for (const SceneObject& object : scene.objects) {
    if (object.id == id) {
      return object;
    }
  }
  throw std::invalid_argument("no " + id);
}

Eigen::Vector3d positionOf(const ScenarioPlayer& player, const std::string& id, double t_s) {
  return objectIn(player.sceneAt(t_s), id).pose.translation();
}

double yawOf(const ScenarioPlayer& player, const std::string& id, double t_s) {
  const Eigen::Matrix3d r = objectIn(player.sceneAt(t_s), id).pose.rotation();
  return std::atan2(r(1, 0), r(0, 0)) * 180.0 / M_PI;
}

void expectNear(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected, double tol = kTol) {
  EXPECT_NEAR((actual - expected).norm(), 0.0, tol)
      << "actual " << actual.transpose() << ", expected " << expected.transpose();
}

TEST(ScenarioEasing, LinearAndSmoothstep) {
  EXPECT_DOUBLE_EQ(ease(Easing::kLinear, 0.25), 0.25);
  EXPECT_DOUBLE_EQ(ease(Easing::kLinear, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(ease(Easing::kEaseInOut, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(ease(Easing::kEaseInOut, 0.25), 0.15625);
  EXPECT_DOUBLE_EQ(ease(Easing::kEaseInOut, 0.5), 0.5);
  EXPECT_DOUBLE_EQ(ease(Easing::kEaseInOut, 0.75), 0.84375);
  EXPECT_DOUBLE_EQ(ease(Easing::kEaseInOut, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(ease(Easing::kEaseInOut, -3.0), 0.0);
  EXPECT_DOUBLE_EQ(ease(Easing::kLinear, 7.0), 1.0);
  EXPECT_EQ(easingFromName(easingName(Easing::kEaseInOut)), Easing::kEaseInOut);
}

TEST(ScenarioPlayer, FramesCoverTheDurationInclusive) {
  const ScenarioPlayer player = play(json::array());
  EXPECT_EQ(player.frameCount(), 601u);
  EXPECT_DOUBLE_EQ(player.frameTime(0), 0.0);
  EXPECT_DOUBLE_EQ(player.frameTime(600), 20.0);
  EXPECT_DOUBLE_EQ(player.frameTime(3), 0.1);
}

TEST(ScenarioPlayer, MoveInterpolatesAtStartMiddleAndEnd) {
  const ScenarioPlayer linear = play({{{"action", "move"},
                                       {"object", "ball"},
                                       {"at", 1},
                                       {"duration", 2},
                                       {"to", {0.2, 0.3, 0}},
                                       {"easing", "linear"},
                                       {"yaw_deg", 90}}});
  expectNear(positionOf(linear, "ball", 0.0), {-0.2, 0.1, 0});
  expectNear(positionOf(linear, "ball", 1.0), {-0.2, 0.1, 0});
  expectNear(positionOf(linear, "ball", 1.5), {-0.1, 0.15, 0});
  expectNear(positionOf(linear, "ball", 2.0), {0.0, 0.2, 0});
  expectNear(positionOf(linear, "ball", 3.0), {0.2, 0.3, 0});
  expectNear(positionOf(linear, "ball", 15.0), {0.2, 0.3, 0});
  EXPECT_NEAR(yawOf(linear, "ball", 2.0), 45.0, 1e-9);
  EXPECT_NEAR(yawOf(linear, "ball", 4.0), 90.0, 1e-9);

  const ScenarioPlayer eased = play({{{"action", "move"},
                                      {"object", "ball"},
                                      {"at", 1},
                                      {"duration", 2},
                                      {"to", {0.2, 0.1, 0}}}});
  expectNear(positionOf(eased, "ball", 1.5), {-0.2 + 0.4 * 0.15625, 0.1, 0});
  expectNear(positionOf(eased, "ball", 2.0), {0.0, 0.1, 0});
}

TEST(ScenarioPlayer, MoveArcsTurnsTheShortWayAndMovesBy) {
  const ScenarioPlayer player = play({{{"action", "move"},
                                       {"object", "ball"},
                                       {"at", 0},
                                       {"duration", 2},
                                       {"to", {0, 0.1, 0}},
                                       {"arc_height", 0.05},
                                       {"yaw_deg", 170}},
                                      {{"action", "move"},
                                       {"object", "ball"},
                                       {"at", 3},
                                       {"duration", 2},
                                       {"yaw_deg", -170},
                                       {"by", {0.1, 0, 0}},
                                       {"easing", "linear"}}});
  expectNear(positionOf(player, "ball", 1.0), {-0.1, 0.1, 0.05});
  expectNear(positionOf(player, "ball", 5.0), {0.1, 0.1, 0});
  // 170° → −170° turns through 180°, not back through 0°.
  EXPECT_NEAR(std::abs(yawOf(player, "ball", 4.0)), 180.0, 1e-9);
}

TEST(ScenarioPlayer, LaterListedMoveWinsWhileBothRun) {
  const ScenarioPlayer player = play({{{"action", "move"},
                                       {"object", "ball"},
                                       {"at", 0},
                                       {"duration", 4},
                                       {"to", {0.2, 0.1, 0}},
                                       {"easing", "linear"}},
                                      {{"action", "move"},
                                       {"object", "ball"},
                                       {"at", 1},
                                       {"duration", 1},
                                       {"to", {-0.1, 0.3, 0}},
                                       {"easing", "linear"}}});
  expectNear(positionOf(player, "ball", 1.5), {-0.1, 0.2, 0});  // from (−0.1, 0.1)
  expectNear(positionOf(player, "ball", 3.0), {0.1, 0.1, 0});   // the first again
  expectNear(positionOf(player, "ball", 9.0), {0.2, 0.1, 0});
}

TEST(ScenarioPlayer, CoveredObjectIsContainedAndFollowsTheCup) {
  const ScenarioPlayer player =
      play({{{"action", "cover"}, {"cup", "cup"}, {"object", "ball"}, {"at", 1}, {"duration", 1}},
            {{"action", "move"},
             {"object", "cup"},
             {"at", 3},
             {"duration", 2},
             {"to", {0.3, 0.35, 0}}}});
  EXPECT_EQ(player.containerOf("ball", 1.5), "");
  expectNear(positionOf(player, "cup", 1.5), {-0.1, 0.15, 0.1});  // half-way, at the arc's top
  expectNear(positionOf(player, "cup", 2.0), {-0.2, 0.1, 0});
  EXPECT_EQ(player.containerOf("ball", 2.0), "cup");
  EXPECT_EQ(player.carrierOf("ball", 2.0), "");
  for (double t : {2.0, 3.5, 4.0, 4.5, 5.0, 12.0}) {
    SCOPED_TRACE(t);
    EXPECT_EQ(player.containerOf("ball", t), "cup");
    expectNear(positionOf(player, "ball", t), positionOf(player, "cup", t));
    EXPECT_TRUE(objectIn(player.sceneAt(t), "ball").present);
  }
  expectNear(positionOf(player, "ball", 6.0), {0.3, 0.35, 0});
}

TEST(ScenarioPlayer, UncoverLeavesTheObjectOnTheTable) {
  const ScenarioPlayer player = play(
      {{{"action", "cover"}, {"cup", "cup"}, {"object", "ball"}, {"at", 1}, {"duration", 1}},
       {{"action", "move"}, {"object", "cup"}, {"at", 3}, {"duration", 1}, {"to", {0.1, 0.1, 0}}},
       {{"action", "uncover"}, {"cup", "cup"}, {"at", 5}, {"duration", 1}},
       {{"action", "lift"}, {"cup", "cup"}, {"at", 7}, {"duration", 1}, {"to", {0.3, 0.3, 0.1}}}});
  EXPECT_EQ(player.containerOf("ball", 4.9), "cup");
  EXPECT_EQ(player.containerOf("ball", 5.0), "");
  expectNear(positionOf(player, "cup", 6.0), {0.1, 0.1, 0.15});
  for (double t : {5.0, 5.5, 6.0, 7.5, 10.0}) {
    expectNear(positionOf(player, "ball", t), {0.1, 0.1, 0});
  }
  expectNear(positionOf(player, "cup", 8.0), {0.3, 0.3, 0.1});
}

TEST(ScenarioPlayer, GraspCarryRelease) {
  const ScenarioPlayer player = play(
      {{{"action", "grasp"}, {"hand", "hand"}, {"object", "ball"}, {"at", 1}, {"duration", 1}},
       {{"action", "carry"},
        {"hand", "hand"},
        {"at", 3},
        {"duration", 2},
        {"to", {0.1, 0.3, 0.05}}},
       {{"action", "release"}, {"hand", "hand"}, {"at", 6}},
       {{"action", "carry"}, {"hand", "hand"}, {"at", 7}, {"duration", 1}, {"to", {0.3, 0, 0.2}}},
       {{"action", "grasp"}, {"hand", "hand"}, {"object", "ball"}, {"at", 9}, {"duration", 1}},
       {{"action", "release"}, {"hand", "hand"}, {"at", 11}, {"to", {0, 0.35, 0}}}});
  EXPECT_EQ(player.carrierOf("ball", 1.5), "");
  expectNear(positionOf(player, "hand", 2.0), {-0.2, 0.1, 0});  // its bottom at the ball's
  for (double t : {2.0, 3.0, 4.0, 5.0, 5.9}) {
    SCOPED_TRACE(t);
    EXPECT_EQ(player.carrierOf("ball", t), "hand");
    EXPECT_EQ(player.containerOf("ball", t), "");
    expectNear(positionOf(player, "ball", t), positionOf(player, "hand", t));
  }
  EXPECT_EQ(player.carrierOf("ball", 6.0), "");
  // Released from 5 cm up: it lands on the table under the hand and stays there.
  expectNear(positionOf(player, "ball", 6.0), {0.1, 0.3, 0});
  expectNear(positionOf(player, "ball", 8.5), {0.1, 0.3, 0});
  EXPECT_EQ(player.carrierOf("ball", 10.0), "hand");
  expectNear(positionOf(player, "ball", 12.0), {0, 0.35, 0});
}

TEST(ScenarioPlayer, RevealBringsAHiddenObjectIn) {
  const ScenarioPlayer at_pose = play({{{"action", "reveal"}, {"object", "apple"}, {"at", 2}}});
  EXPECT_FALSE(at_pose.isPresent("apple", 1.99));
  EXPECT_FALSE(objectIn(at_pose.sceneAt(0.0), "apple").present);
  EXPECT_TRUE(at_pose.isPresent("apple", 2.0));
  EXPECT_TRUE(objectIn(at_pose.sceneAt(2.0), "apple").present);
  expectNear(positionOf(at_pose, "apple", 3.0), {0.1, 0.3, 0});

  const ScenarioPlayer from_hand =
      play({{{"action", "reveal"}, {"object", "apple"}, {"at", 2}, {"hand", "hand"}}});
  expectNear(positionOf(from_hand, "apple", 2.0), {0.2, 0, 0});
  const ScenarioPlayer placed =
      play({{{"action", "reveal"}, {"object", "apple"}, {"at", 2}, {"to", {0, 0.4, 0}}}});
  expectNear(positionOf(placed, "apple", 2.5), {0, 0.4, 0});
}

TEST(ScenarioPlayer, LightChangesBlendFromTheCurrentLight) {
  json d = json::parse(R"({"name": "l", "duration": 10, "fps": 10,
    "light": {"ambient": 0.4, "diffuse": 0.6, "direction": [0, 0, 1]},
    "light_changes": [
      {"at": 2, "duration": 2, "ambient": 0.2, "easing": "linear"},
      {"at": 6, "duration": 0, "diffuse": 0.3, "direction": [1, 0, 0]}],
    "objects": [], "timeline": []})");
  std::istringstream in(d.dump());
  const ScenarioPlayer player(readScenario(in, "l.json"));
  EXPECT_DOUBLE_EQ(player.sceneAt(1.0).light.ambient, 0.4);
  EXPECT_NEAR(player.sceneAt(3.0).light.ambient, 0.3, 1e-12);
  EXPECT_NEAR(player.sceneAt(5.0).light.ambient, 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(player.sceneAt(5.9).light.diffuse, 0.6);
  EXPECT_DOUBLE_EQ(player.sceneAt(6.0).light.diffuse, 0.3);
  expectNear(player.sceneAt(7.0).light.direction, {1, 0, 0});
}

// Cup positions at the end of every swap of a 6-swap shuffle of c1, c2, c3 (b1 under c1).
std::vector<Eigen::Vector3d> shuffleTrace(std::optional<std::uint64_t> seed, double jitter = 0) {
  const ScenarioPlayer player =
      play({{{"action", "cover"}, {"cup", "c1"}, {"object", "b1"}, {"at", 0}, {"duration", 1}},
            {{"action", "shuffle"},
             {"cups", {"c1", "c2", "c3"}},
             {"at", 2},
             {"swaps", 6},
             {"swap_duration", 1},
             {"pause", 0.5},
             {"jitter", jitter}}},
           seed);
  std::vector<Eigen::Vector3d> trace;
  for (int k = 0; k < 6; ++k) {
    for (const char* cup : {"c1", "c2", "c3"}) {
      trace.push_back(positionOf(player, cup, 3.0 + 1.5 * k));
    }
  }
  return trace;
}

TEST(ScenarioShuffle, SameSeedSameSwapsOtherSeedOthers) {
  EXPECT_EQ(shuffleTrace(std::nullopt), shuffleTrace(std::nullopt));
  EXPECT_EQ(shuffleTrace(std::nullopt, 0.01), shuffleTrace(std::nullopt, 0.01));
  EXPECT_EQ(shuffleTrace(1), shuffleTrace(std::nullopt));  // the scenario's own seed is 1
  EXPECT_NE(shuffleTrace(2), shuffleTrace(1));
  EXPECT_NE(shuffleTrace(1, 0.01), shuffleTrace(1));
  // Over a few seeds the final arrangement of the cups differs.
  std::set<std::vector<double>> finals;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const std::vector<Eigen::Vector3d> trace = shuffleTrace(seed);
    finals.insert({trace[15].x(), trace[16].x(), trace[17].x()});
  }
  EXPECT_GE(finals.size(), 3u);
}

TEST(ScenarioShuffle, CupsTradePlacesAndKeepWhatTheyContain) {
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    SCOPED_TRACE(seed);
    const ScenarioPlayer player =
        play({{{"action", "cover"}, {"cup", "c1"}, {"object", "b1"}, {"at", 0}, {"duration", 1}},
              {{"action", "cover"}, {"cup", "c3"}, {"object", "b3"}, {"at", 0}, {"duration", 1}},
              {{"action", "shuffle"},
               {"cups", {"c1", "c2", "c3"}},
               {"at", 2},
               {"swaps", 6},
               {"swap_duration", 1},
               {"pause", 0.5}}},
             seed);
    double closest_m = 1.0;
    for (double t = 1.0; t <= 12.0; t += 1.0 / 30) {
      EXPECT_EQ(player.containerOf("b1", t), "c1");
      EXPECT_EQ(player.containerOf("b3", t), "c3");
      expectNear(positionOf(player, "b1", t), positionOf(player, "c1", t));
      expectNear(positionOf(player, "b3", t), positionOf(player, "c3", t));
      const Scene scene = player.sceneAt(t);
      const Eigen::Vector3d p1 = objectIn(scene, "c1").pose.translation();
      const Eigen::Vector3d p2 = objectIn(scene, "c2").pose.translation();
      const Eigen::Vector3d p3 = objectIn(scene, "c3").pose.translation();
      closest_m = std::min({closest_m, (p1 - p2).norm(), (p2 - p3).norm(), (p1 - p3).norm()});
    }
    // For cups in a row the arcs keep them (0.09 m wide) apart all the time.
    EXPECT_GE(closest_m, 0.09);
    // After the shuffle the cups stand on the three original places, in some order.
    std::vector<double> xs;
    for (const char* cup : {"c1", "c2", "c3"}) {
      const Eigen::Vector3d p = positionOf(player, cup, 12.0);
      EXPECT_NEAR(p.y(), -0.25, 1e-9);
      EXPECT_NEAR(p.z(), 0.0, 1e-9);
      xs.push_back(std::round(p.x() * 100) / 100);
    }
    std::sort(xs.begin(), xs.end());
    EXPECT_EQ(xs, (std::vector<double>{-0.15, 0.0, 0.15}));
  }
}

// Five cups in a row along x (0.15 m apart, at y = 0.1), shuffled 12 times with `pairs` and,
// when given, `arc_side_max`.
ScenarioPlayer rowShuffle(const std::string& pairs, std::optional<double> arc_side_max,
                          std::uint64_t seed) {
  json cups = json::array();
  json names = json::array();
  for (int i = 0; i < 5; ++i) {
    const std::string id = "r" + std::to_string(i);
    cups.push_back(object(id, "cup", {0.09, 0.09, 0.1}, {-0.3 + 0.15 * i, 0.1, 0}));
    names.push_back(id);
  }
  json shuffle = {{"action", "shuffle"}, {"cups", names}, {"at", 0},       {"swaps", 12},
                  {"swap_duration", 1},  {"pause", 0},    {"pairs", pairs}};
  if (arc_side_max) {
    shuffle["arc_side_max"] = *arc_side_max;
  }
  const json d = {{"name", "row"}, {"duration", 12},  {"fps", 30},
                  {"seed", seed},  {"objects", cups}, {"timeline", {shuffle}}};
  std::istringstream in(d.dump());
  return ScenarioPlayer(readScenario(in, "row.json"));
}

// The places (0 … 4, left to right) the two cups that moved in swap k (k-th second) left.
std::vector<int> swappedPlaces(const ScenarioPlayer& player, int k) {
  std::vector<int> places;
  for (int i = 0; i < 5; ++i) {
    const std::string id = "r" + std::to_string(i);
    const Eigen::Vector3d before = positionOf(player, id, k);
    if ((positionOf(player, id, k + 1.0) - before).norm() > 1e-6) {
      places.push_back(static_cast<int>(std::lround((before.x() + 0.3) / 0.15)));
    }
  }
  return places;
}

TEST(ScenarioShuffle, NeighboursSwapOnlyAdjacentPlacesAnySwapsFarOnesToo) {
  int far_swaps = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const ScenarioPlayer neighbours = rowShuffle("neighbours", std::nullopt, seed);
    const ScenarioPlayer any = rowShuffle("any", std::nullopt, seed);
    for (int k = 0; k < 12; ++k) {
      const std::vector<int> near = swappedPlaces(neighbours, k);
      ASSERT_EQ(near.size(), 2u);
      EXPECT_EQ(std::abs(near[0] - near[1]), 1) << "seed " << seed << ", swap " << k;
      const std::vector<int> places = swappedPlaces(any, k);
      ASSERT_EQ(places.size(), 2u);
      far_swaps += std::abs(places[0] - places[1]) > 1 ? 1 : 0;
    }
  }
  // With five cups 6 of the 10 pairs are not neighbours: about 43 of 72 swaps.
  EXPECT_GT(far_swaps, 25);
}

TEST(ScenarioShuffle, ArcSideMaxCapsHowFarCupsGoSideways) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const ScenarioPlayer free = rowShuffle("any", std::nullopt, seed);
    const ScenarioPlayer capped = rowShuffle("any", 0.12, seed);
    double free_side_m = 0.0;
    double capped_side_m = 0.0;
    for (double t = 0.0; t <= 12.0; t += 1.0 / 30) {
      for (int i = 0; i < 5; ++i) {
        const std::string id = "r" + std::to_string(i);
        free_side_m = std::max(free_side_m, std::abs(positionOf(free, id, t).y() - 0.1));
        capped_side_m = std::max(capped_side_m, std::abs(positionOf(capped, id, t).y() - 0.1));
      }
      // The cap changes the paths, not the swaps.
      if (std::fmod(t + 1e-9, 1.0) < 1e-6) {
        expectNear(positionOf(capped, "r0", t), positionOf(free, "r0", t));
      }
    }
    EXPECT_LE(capped_side_m, 0.12 + 1e-9);
    EXPECT_GT(free_side_m, 0.12);
  }
}

TEST(ScenarioPlayer, SceneAtIsPure) {
  const ScenarioPlayer player(builtinScenario("shell-game"));
  std::vector<double> times;
  for (std::size_t i = 0; i < player.frameCount(); i += 7) {
    times.push_back(player.frameTime(i));
  }
  std::vector<Scene> forward;
  for (double t : times) {
    forward.push_back(player.sceneAt(t));
  }
  for (std::size_t k = times.size(); k-- > 0;) {
    const Scene again = player.sceneAt(times[k]);
    ASSERT_EQ(again.objects.size(), forward[k].objects.size());
    for (std::size_t i = 0; i < again.objects.size(); ++i) {
      EXPECT_TRUE(again.objects[i].pose.isApprox(forward[k].objects[i].pose, 0.0));
      EXPECT_EQ(again.objects[i].present, forward[k].objects[i].present);
    }
    EXPECT_EQ(again.light.ambient, forward[k].light.ambient);
  }
}

TEST(ScenarioPlayer, SeedOverride) {
  const Scenario s = builtinScenario("shell-game");
  EXPECT_EQ(ScenarioPlayer(s).seed(), s.seed);
  EXPECT_EQ(ScenarioPlayer(s, 99).seed(), 99u);
  const ScenarioPlayer a(s, 99);
  const ScenarioPlayer b(withSeed(s, 99));
  EXPECT_TRUE(a.sceneAt(12.5).objects[0].pose.isApprox(b.sceneAt(12.5).objects[0].pose, 0.0));
  EXPECT_THROW(a.containerOf("nothing", 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace anchorlab::sim
