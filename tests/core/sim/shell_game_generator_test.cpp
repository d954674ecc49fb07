#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <anchorlab/anchoring/color_grounding.hpp>
#include <anchorlab/common/error.hpp>
#include <anchorlab/sim/oracle_segmenter.hpp>
#include <anchorlab/sim/renderer.hpp>
#include <anchorlab/sim/scenario_player.hpp>
#include <anchorlab/sim/shell_game_generator.hpp>

namespace anchorlab::sim {
namespace {

constexpr int kSeeds = 120;

std::string cupId(int i) {
  return std::string("cup-") + static_cast<char>('a' + i);
}

Eigen::Vector3d positionAt(const Scene& scene, const std::string& id) {
  for (const SceneObject& object : scene.objects) {
    if (object.id == id) {
      return object.pose.translation();
    }
  }
  throw std::invalid_argument("no " + id);
}

const Action& shuffleOf(const Scenario& scenario) {
  for (const Action& action : scenario.timeline) {
    if (action.kind == ActionKind::kShuffle) {
      return action;
    }
  }
  throw std::invalid_argument("no shuffle");
}

double shuffleEnd(const Action& shuffle) {
  return shuffle.at_s + shuffle.swaps * shuffle.swap_duration_s +
         (shuffle.swaps - 1) * shuffle.pause_s;
}

// For each swap of the game, the two places (0-based, nearest place to where each moving cup
// started the swap) it exchanged.
std::vector<std::pair<int, int>> swappedPlaces(const ShellGameSpec& spec) {
  const Scenario scenario = shellGameScenario(spec);
  const ScenarioPlayer player(scenario);
  const Action& shuffle = shuffleOf(scenario);
  std::vector<std::pair<int, int>> swaps;
  for (int k = 0; k < shuffle.swaps; ++k) {
    const double t0 = shuffle.at_s + k * (shuffle.swap_duration_s + shuffle.pause_s);
    const Scene before = player.sceneAt(t0);
    const Scene after = player.sceneAt(t0 + shuffle.swap_duration_s);
    std::vector<int> places;
    for (int i = 0; i < spec.cups; ++i) {
      const Eigen::Vector3d from = positionAt(before, cupId(i));
      if ((positionAt(after, cupId(i)) - from).norm() < 1e-6) {
        continue;
      }
      int nearest = 0;
      for (int p = 1; p < spec.cups; ++p) {
        if ((shellGamePlace(spec, p) - from).norm() <
            (shellGamePlace(spec, nearest) - from).norm()) {
          nearest = p;
        }
      }
      places.push_back(nearest);
    }
    EXPECT_EQ(places.size(), 2u) << "swap " << k;
    if (places.size() == 2) {
      swaps.emplace_back(std::min(places[0], places[1]), std::max(places[0], places[1]));
    }
  }
  return swaps;
}

TEST(ShellGameGenerator, SameSeedSameGameOtherSeedOtherGame) {
  EXPECT_EQ(shellGameJson(randomShellGameSpec(7)).dump(),
            shellGameJson(randomShellGameSpec(7)).dump());
  std::set<std::string> games;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    games.insert(shellGameJson(randomShellGameSpec(seed)).dump());
  }
  EXPECT_EQ(games.size(), 20u);
  // The scenario seed is the game's seed, so the same file always plays the same swaps.
  EXPECT_EQ(randomShellGameSpec(12345).seed, 12345u);
}

TEST(ShellGameGenerator, EveryFieldWithinItsRangeAndEveryValueDrawn) {
  const ShellGameRanges ranges;
  std::set<int> cups;
  std::set<int> swaps;
  std::set<bool> non_neighbour;
  std::set<CupLayout> layouts;
  std::set<std::string> colours;
  std::set<std::string> classes;
  double min_speed = 9.0;
  double max_speed = 0.0;
  for (std::uint64_t seed = 0; seed < 500; ++seed) {
    const ShellGameSpec spec = randomShellGameSpec(seed);
    SCOPED_TRACE(seed);
    EXPECT_NO_THROW(checkShellGameSpec(spec));
    EXPECT_GE(spec.cups, ranges.min_cups);
    EXPECT_LE(spec.cups, ranges.max_cups);
    EXPECT_GE(spec.swaps, ranges.min_swaps);
    EXPECT_LE(spec.swaps, ranges.max_swaps);
    EXPECT_GE(spec.speed, ranges.min_speed);
    EXPECT_LE(spec.speed, ranges.max_speed);
    EXPECT_NEAR(spec.speed * 20, std::round(spec.speed * 20), 1e-9);  // steps of 0.05
    const bool row = spec.layout == CupLayout::kRow;
    EXPECT_GE(spec.spacing_m, row ? ranges.min_row_spacing_m : ranges.min_arc_spacing_m - 1e-12);
    EXPECT_LE(spec.spacing_m, row ? ranges.max_row_spacing_m : ranges.max_arc_spacing_m + 1e-12);
    EXPECT_GE(spec.arc_radius_m, ranges.min_arc_radius_m - 1e-12);
    EXPECT_LE(spec.arc_radius_m, ranges.max_arc_radius_m + 1e-12);
    EXPECT_GE(spec.jitter_m, 0.0);
    EXPECT_LE(spec.jitter_m, ranges.max_jitter_m + 1e-12);
    ASSERT_EQ(spec.cup_colours.size(), 1u);  // identical twins by default
    EXPECT_NE(spec.hidden_colour, spec.cup_colours[0]);
    EXPECT_GE(spec.holder, 0);
    EXPECT_LT(spec.holder, spec.cups);
    cups.insert(spec.cups);
    swaps.insert(spec.swaps);
    non_neighbour.insert(spec.non_neighbour_swaps);
    layouts.insert(spec.layout);
    colours.insert(spec.cup_colours[0]);
    classes.insert(spec.hidden_class);
    min_speed = std::min(min_speed, spec.speed);
    max_speed = std::max(max_speed, spec.speed);
  }
  EXPECT_EQ(cups, (std::set<int>{3, 4, 5, 6}));
  EXPECT_EQ(swaps.size(), 8u);
  EXPECT_EQ(non_neighbour.size(), 2u);
  EXPECT_EQ(layouts.size(), 2u);
  EXPECT_EQ(colours.size(), shellGamePalette().size());
  EXPECT_EQ(classes, (std::set<std::string>{"ball", "block"}));
  EXPECT_LT(min_speed, 0.6);
  EXPECT_GT(max_speed, 1.9);

  ShellGameRanges distinct;
  distinct.distinct_colour_share = 1.0;
  const ShellGameSpec spec = randomShellGameSpec(3, distinct);
  ASSERT_EQ(spec.cup_colours.size(), std::size_t(spec.cups));
  EXPECT_EQ(std::set<std::string>(spec.cup_colours.begin(), spec.cup_colours.end()).size(),
            spec.cup_colours.size());
}

TEST(ShellGameGenerator, TheDocumentReadsBackAsTheSpecSays) {
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    SCOPED_TRACE(seed);
    const ShellGameSpec spec = randomShellGameSpec(seed);
    const Scenario scenario = shellGameScenario(spec);
    EXPECT_EQ(scenario.seed, seed);
    ASSERT_EQ(scenario.objects.size(), std::size_t(spec.cups + 1));
    for (int i = 0; i < spec.cups; ++i) {
      EXPECT_EQ(scenario.objects[i].id, cupId(i));
      EXPECT_EQ(scenario.objects[i].class_label, "cup");
      EXPECT_TRUE(scenario.objects[i].color_rgb.isApprox(*shellGameColour(spec.cup_colours[0])));
    }
    EXPECT_EQ(scenario.objects.back().class_label, spec.hidden_class);
    const Action& shuffle = shuffleOf(scenario);
    EXPECT_EQ(shuffle.swaps, spec.swaps);
    EXPECT_EQ(shuffle.cups.size(), std::size_t(spec.cups));
    EXPECT_EQ(shuffle.pairs, spec.non_neighbour_swaps ? SwapPairs::kAny : SwapPairs::kNeighbours);
    EXPECT_NO_THROW(ScenarioPlayer{scenario});
    // Every cup is lifted once, and the game ends after the last is down again.
    int lifts = 0;
    double last_end_s = 0.0;
    for (const Action& action : scenario.timeline) {
      lifts += action.kind == ActionKind::kUncover ? 1 : 0;
      last_end_s = std::max(last_end_s, action.at_s + action.duration_s);
    }
    EXPECT_EQ(lifts, spec.cups);
    EXPECT_NEAR(scenario.duration_s, last_end_s + 0.5, 1e-9);
  }
}

TEST(ShellGameGenerator, NonNeighbourSwapsOccurOnlyWhenAllowed) {
  int far = 0;
  int all = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    ShellGameSpec spec = randomShellGameSpec(seed);
    SCOPED_TRACE(seed);
    spec.non_neighbour_swaps = false;
    for (const auto& [a, b] : swappedPlaces(spec)) {
      EXPECT_EQ(b - a, 1);
    }
    spec.non_neighbour_swaps = true;
    for (const auto& [a, b] : swappedPlaces(spec)) {
      far += b - a > 1 ? 1 : 0;
      ++all;
    }
  }
  // A third of the pairs of three cups, two thirds of six, are not neighbours.
  EXPECT_GT(far, all / 4);
}

TEST(ShellGameGenerator, SpeedScalesTheShuffle) {
  ShellGameSpec spec = randomShellGameSpec(5);
  spec.speed = 1.0;
  const Action normal = shuffleOf(shellGameScenario(spec));
  spec.speed = 2.0;
  const Action fast = shuffleOf(shellGameScenario(spec));
  spec.speed = 0.5;
  const Action slow = shuffleOf(shellGameScenario(spec));
  EXPECT_NEAR(normal.swap_duration_s, kShellGameSwapDuration_s, 1e-9);
  EXPECT_NEAR(normal.pause_s, kShellGamePause_s, 1e-9);
  const double normal_s = shuffleEnd(normal) - normal.at_s;
  EXPECT_NEAR(shuffleEnd(fast) - fast.at_s, normal_s / 2, 1e-3);
  EXPECT_NEAR(shuffleEnd(slow) - slow.at_s, normal_s * 2, 1e-3);
  // The cups really stop when the shuffle says it ends, and not before.
  spec.speed = 2.0;
  const Scenario scenario = shellGameScenario(spec);
  const ScenarioPlayer player(scenario);
  const double end_s = shuffleEnd(shuffleOf(scenario));
  double moved_late_m = 0.0;
  double moved_before_m = 0.0;
  for (int i = 0; i < spec.cups; ++i) {
    moved_late_m += (positionAt(player.sceneAt(end_s), cupId(i)) -
                     positionAt(player.sceneAt(end_s + 0.7), cupId(i)))
                        .norm();
    moved_before_m += (positionAt(player.sceneAt(end_s - fast.swap_duration_s), cupId(i)) -
                       positionAt(player.sceneAt(end_s), cupId(i)))
                          .norm();
  }
  EXPECT_LT(moved_late_m, 1e-9);
  EXPECT_GT(moved_before_m, 0.1);
}

TEST(ShellGameGenerator, TheHolderIsKnownThroughTheShuffleAndRevealsTheObject) {
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    SCOPED_TRACE(seed);
    const ShellGameSpec spec = randomShellGameSpec(seed);
    const Scenario scenario = shellGameScenario(spec);
    const ScenarioPlayer player(scenario);
    const std::string holder = cupId(spec.holder);
    const std::string& hidden = spec.hidden_class;
    EXPECT_EQ(player.containerOf(hidden, 0.5), "");
    const double end_s = shuffleEnd(shuffleOf(scenario));
    for (double t = 2.6; t <= end_s + 0.5; t += 0.25) {
      EXPECT_EQ(player.containerOf(hidden, t), holder);
    }
    const Scene end = player.sceneAt(end_s);
    const Eigen::Vector3d under = positionAt(end, hidden);
    EXPECT_NEAR((under - positionAt(end, holder)).head<2>().norm(), 0.0, 1e-9);
    // It is uncovered exactly while its cup is up, on the table where the cup left it.
    double lift_s = -1.0;
    for (const Action& action : scenario.timeline) {
      if (action.kind == ActionKind::kUncover && action.cup == holder) {
        lift_s = action.at_s;
      }
    }
    ASSERT_GT(lift_s, end_s);
    EXPECT_EQ(player.containerOf(hidden, lift_s + 1.0), "");
    EXPECT_NEAR((positionAt(player.sceneAt(lift_s + 1.0), hidden) - under).norm(), 0.0, 1e-9);
    EXPECT_EQ(player.containerOf(hidden, scenario.duration_s), holder);
  }
}

TEST(ShellGameGenerator, CupsNeverOverlapAndStayOnTheTableAndInView) {
  const CameraIntrinsics camera = kinect2Preset("qhd");
  double closest_start_m = 1.0;
  double closest_m = 1.0;
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    SCOPED_TRACE(seed);
    const ShellGameSpec spec = randomShellGameSpec(seed);
    const Scenario scenario = shellGameScenario(spec);
    const ScenarioPlayer player(scenario);
    const Eigen::Isometry3d to_camera = scenario.camera.worldToCamera();
    for (std::size_t frame = 0; frame < player.frameCount(); ++frame) {
      const Scene scene = player.sceneAt(player.frameTime(frame));
      std::vector<Eigen::Vector3d> cups;
      for (int i = 0; i < spec.cups; ++i) {
        cups.push_back(positionAt(scene, cupId(i)));
      }
      for (int i = 0; i < spec.cups; ++i) {
        for (int j = i + 1; j < spec.cups; ++j) {
          const double d = (cups[i] - cups[j]).head<2>().norm();
          closest_m = std::min(closest_m, d);
          if (frame == 0) {
            closest_start_m = std::min(closest_start_m, d);
          }
        }
        // On the table (1.2 m × 0.8 m), and every point of the cup's rim, top and bottom, in
        // the image.
        EXPECT_LE(std::abs(cups[i].x()) + kShellGameCupDiameter_m / 2, 0.6);
        EXPECT_LE(std::abs(cups[i].y()) + kShellGameCupDiameter_m / 2, 0.4);
        for (int k = 0; k < 8; ++k) {
          const double a = k * M_PI / 4;
          for (double z : {0.0, kShellGameCupHeight_m}) {
            const Eigen::Vector3d rim =
                cups[i] + Eigen::Vector3d(0.045 * std::cos(a), 0.045 * std::sin(a), z);
            const Eigen::Vector3d c = to_camera * rim;
            const double u = camera.fx * c.x() / c.z() + camera.cx;
            const double v = camera.fy * c.y() / c.z() + camera.cy;
            ASSERT_TRUE(u >= 0 && u < camera.width && v >= 0 && v < camera.height)
                << cupId(i) << " out of view at frame " << frame;
          }
        }
      }
    }
  }
  // At rest the cups are at least 0.14 m apart (0.05 m between 0.09 m cups); passing in a swap
  // they never come closer than their diameter.
  EXPECT_GE(closest_start_m, 0.14 - 1e-9);
  EXPECT_GE(closest_m, kShellGameCupDiameter_m);
}

TEST(ShellGameGenerator, SixCupsAndTheObjectAreSeenWhole) {
  ShellGameSpec spec;
  spec.cups = 6;
  spec.holder = 5;
  spec.spacing_m = 0.17;
  for (CupLayout layout : {CupLayout::kRow, CupLayout::kArc}) {
    spec.layout = layout;
    const Scenario scenario = shellGameScenario(spec);
    const ScenarioPlayer player(scenario);
    const Renderer renderer(kinect2Preset(scenario.camera_preset), scenario.camera, scenario.noise);
    const Scene scene = player.sceneAt(0.0);
    const RenderedFrame frame = renderer.renderNoiseless(scene);
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
      SCOPED_TRACE(scene.objects[i].id);
      // The holder stands behind the object, which hides a little of it.
      EXPECT_GE(frame.visible_fraction[i], scene.objects[i].id == "cup-f" ? 0.8 : 0.97);
    }
  }
}

TEST(ShellGameGenerator, PaletteColoursGroundToTheirNames) {
  for (const NamedColour& colour : shellGamePalette()) {
    SCOPED_TRACE(colour.name);
    ShellGameSpec spec;
    spec.cup_colours = {colour.name};
    spec.hidden_colour = colour.name;
    const Scenario scenario = shellGameScenario(spec);
    const Scene scene = ScenarioPlayer(scenario).sceneAt(0.0);
    const Renderer renderer(kinect2Preset(scenario.camera_preset), scenario.camera, scenario.noise);
    const RenderedFrame frame = renderer.render(scene, 1, 0);
    const std::vector<anchoring::Percept> percepts =
        OracleSegmenter().segment(frame, scene, 0.0, 1, 0);
    ASSERT_EQ(percepts.size(), scene.objects.size());
    for (const anchoring::Percept& percept : percepts) {
      EXPECT_EQ(anchoring::colorWord(percept.color_histogram), colour.name) << *percept.truth_id;
    }
  }
}

std::string errorOf(const ShellGameSpec& spec) {
  try {
    shellGameJson(spec);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ShellGameGenerator, BadSpecsNameTheField) {
  ShellGameSpec spec;
  spec.cups = 7;
  EXPECT_EQ(errorOf(spec), "cups: expected 3 to 6, got 7");
  spec = {};
  spec.holder = 3;
  EXPECT_EQ(errorOf(spec), "holder: expected 0 to 2, got 3");
  spec = {};
  spec.speed = 2.5;
  EXPECT_EQ(errorOf(spec), "speed: expected 0.5 to 2, got 2.5");
  spec = {};
  spec.cup_colours = {"mauve"};
  EXPECT_EQ(errorOf(spec),
            "cup_colours/0: unknown colour 'mauve' (expected one of red, orange, yellow, green, "
            "cyan, blue, purple, pink)");
  spec = {};
  spec.cup_colours = {"red", "blue"};
  EXPECT_EQ(errorOf(spec), "cup_colours: expected 1 or 3 colours, got 2");
  spec = {};
  spec.hidden_class = "apple";
  EXPECT_EQ(errorOf(spec), "hidden_class: unknown class 'apple' (expected block or ball)");
  spec = {};
  spec.spacing_m = 0.1;
  EXPECT_EQ(errorOf(spec), "spacing_m: expected 0.14 to 0.17, got 0.1");
  ShellGameRanges ranges;
  ranges.min_cups = 5;
  ranges.max_cups = 4;
  EXPECT_THROW(randomShellGameSpec(1, ranges), InputError);
  ranges = {};
  ranges.max_swaps = 40;
  EXPECT_THROW(randomShellGameSpec(1, ranges), InputError);
}

}  // namespace
}  // namespace anchorlab::sim
