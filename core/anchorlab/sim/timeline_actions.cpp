// TimelineCompiler: one function per kind of action (the rules of resources/scenarios/README.md).
#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include <anchorlab/sim/ray_geometry.hpp>
#include <anchorlab/sim/timeline_compiler.hpp>

namespace anchorlab::sim {
namespace detail {

std::string seconds(double t_s) {
  std::ostringstream out;
  out << t_s << " s";
  return out.str();
}

std::string quoted(const std::string& id) {
  return "'" + id + "'";
}

}  // namespace detail

using detail::quoted;
using detail::seconds;

namespace {

constexpr double kOnTable_m = 1e-6;

std::string metres(double value_m) {
  std::ostringstream out;
  out.precision(3);
  out << value_m << " m";
  return out.str();
}

// Radius of the smallest upright cylinder about the object's axis that holds it, metres.
double footprintRadius(Shape shape, const Eigen::Vector3d& size_m) {
  switch (shape) {
    case Shape::kSphere:
      return size_m.x() / 2;
    case Shape::kCylinder:
    case Shape::kCup:
    case Shape::kEllipsoid:
      return std::max(size_m.x(), size_m.y()) / 2;
    case Shape::kBox:
    case Shape::kHand:
      return std::hypot(size_m.x(), size_m.y()) / 2;
  }
  return 0.0;
}

double heightOf(Shape shape, const Eigen::Vector3d& size_m) {
  return shape == Shape::kSphere ? size_m.x() : size_m.z();
}

std::uint64_t splitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// [-1, 1) from the engine's raw output, the same on every standard library (the distributions
// of <random> are not).
double symmetricUnit(std::mt19937_64& engine) {
  return 2.0 * static_cast<double>(engine() >> 11) * 0x1.0p-53 - 1.0;
}

}  // namespace

void TimelineCompiler::compileMove(std::size_t index) {
  const Action& a = scenario_.timeline[index];
  const bool carry = a.keyword == "carry";
  const std::string field = carry ? "hand" : "object";
  const std::size_t k = object(index, field, a.object);
  if (carry) {
    requireShape(index, field, k, Shape::kHand, "the hand of a carry");
  }
  const double t0 = a.at_s;
  const double t1 = a.at_s + a.duration_s;
  checkTimes(index, t0, t1, "duration");
  if (!a.to_m && !a.by_m) {
    fail(actionPath(index, "to"), "missing (or give by)");
  }
  requireFree(index, field, k, t0, t1);
  const Pose start = timeline_.poseAt(k, t0);
  const Pose to{a.to_m ? *a.to_m : Eigen::Vector3d(start.position_m + *a.by_m),
                a.yaw_deg.value_or(start.yaw_deg)};
  addMotion(k, index, t0, t1, to, a.easing, Eigen::Vector3d(0, 0, a.arc_height_m.value_or(0.0)));
}

void TimelineCompiler::compileCover(std::size_t index) {
  const Action& a = scenario_.timeline[index];
  const std::size_t c = object(index, "cup", a.cup);
  requireShape(index, "cup", c, Shape::kCup, "the cup of a cover");
  const std::size_t o = object(index, "object", a.object);
  requireMovable(index, "object", o);
  const double t0 = a.at_s;
  const double t1 = a.at_s + a.duration_s;
  checkTimes(index, t0, t1, "duration");
  requireFree(index, "cup", c, t0, t1);
  requireFree(index, "object", o, t0, t1);
  requireStill(index, "cup", c, t0, t1);
  requireStill(index, "object", o, t0, t1);
  const ScenarioObject& cup = scenario_.objects[c];
  const ScenarioObject& covered = scenario_.objects[o];
  const std::size_t inside = heldBy(c, t0);
  if (inside != ScenarioTimeline::kNone) {
    fail(actionPath(index, "cup"), "cup " + quoted(cup.id) + " already contains " +
                                       quoted(scenario_.objects[inside].id) + " at " + seconds(t0));
  }
  const Pose object_pose = timeline_.poseAt(o, t0);
  if (std::abs(object_pose.position_m.z()) > kOnTable_m) {
    fail(actionPath(index, "object"), quoted(covered.id) +
                                          " is at z = " + metres(object_pose.position_m.z()) +
                                          "; only an object on the table (z = 0) can be covered");
  }
  const Hollow cavity = hollowOf(Shape::kCup, cup.size_m);
  const double inner_radius_m = cavity.width_m / 2;
  const double inner_height_m = cavity.height_m;
  const double radius_m = footprintRadius(covered.shape, covered.size_m);
  const double height_m = heightOf(covered.shape, covered.size_m);
  if (radius_m > inner_radius_m || height_m > inner_height_m) {
    fail(actionPath(index, "object"),
         quoted(covered.id) + " (" + metres(2 * radius_m) + " wide, " + metres(height_m) +
             " high) does not fit under cup " + quoted(cup.id) + " (inside " +
             metres(2 * inner_radius_m) + " wide, " + metres(inner_height_m) + " high)");
  }
  const Pose cup_pose = timeline_.poseAt(c, t0);
  const Eigen::Vector3d target(object_pose.position_m.x(), object_pose.position_m.y(), 0.0);
  addMotion(c, index, t0, t1, Pose{target, cup_pose.yaw_deg}, a.easing,
            Eigen::Vector3d(0, 0, a.arc_height_m.value_or(cup.size_m.z())));
  exclusives_.push_back({c, t0, t1, index});
  exclusives_.push_back({o, t0, t1, index});
  timeline_.tracks_[o].holds.push_back(
      {c, t1, std::numeric_limits<double>::infinity(), object_pose.yaw_deg});
}

void TimelineCompiler::compileUncover(std::size_t index) {
  const Action& a = scenario_.timeline[index];
  const std::size_t c = object(index, "cup", a.cup);
  requireShape(index, "cup", c, Shape::kCup, "the cup of an " + a.keyword);
  const double t0 = a.at_s;
  const double t1 = a.at_s + a.duration_s;
  checkTimes(index, t0, t1, "duration");
  requireFree(index, "cup", c, t0, t1);
  const Pose cup_pose = timeline_.poseAt(c, t0);
  const std::size_t inside = heldBy(c, t0);
  if (inside != ScenarioTimeline::kNone) {
    // Released where it stands: on the table under the cup.
    for (ScenarioTimeline::Hold& hold : timeline_.tracks_[inside].holds) {
      if (hold.holder == c && hold.from_s <= t0 && t0 < hold.until_s) {
        hold.until_s = t0;
        const Eigen::Vector3d place(cup_pose.position_m.x(), cup_pose.position_m.y(), 0.0);
        addJump(inside, index, t0, Pose{place, hold.yaw_deg});
        break;
      }
    }
  }
  const Eigen::Vector3d target =
      a.to_m ? *a.to_m : Eigen::Vector3d(cup_pose.position_m + Eigen::Vector3d(0, 0, a.height_m));
  addMotion(c, index, t0, t1, Pose{target, cup_pose.yaw_deg}, a.easing,
            Eigen::Vector3d(0, 0, a.arc_height_m.value_or(0.0)));
}

void TimelineCompiler::compileGrasp(std::size_t index) {
  const Action& a = scenario_.timeline[index];
  const std::size_t h = object(index, "hand", a.hand);
  requireShape(index, "hand", h, Shape::kHand, "the hand of a grasp");
  const std::size_t o = object(index, "object", a.object);
  requireMovable(index, "object", o);
  const double t0 = a.at_s;
  const double t1 = a.at_s + a.duration_s;
  checkTimes(index, t0, t1, "duration");
  requireFree(index, "hand", h, t0, t1);
  requireFree(index, "object", o, t0, t1);
  requireStill(index, "hand", h, t0, t1);
  requireStill(index, "object", o, t0, t1);
  const ScenarioObject& hand = scenario_.objects[h];
  const ScenarioObject& taken = scenario_.objects[o];
  const std::size_t carried = heldBy(h, t0);
  if (carried != ScenarioTimeline::kNone) {
    fail(actionPath(index, "hand"), "hand " + quoted(hand.id) + " already carries " +
                                        quoted(scenario_.objects[carried].id) + " at " +
                                        seconds(t0));
  }
  const Hollow hollow = hollowOf(Shape::kHand, hand.size_m);
  const double hollow_width_m = hollow.width_m;
  const double hollow_length_m = hollow.length_m;
  const double hollow_height_m = hollow.height_m;
  const double width_m = 2 * footprintRadius(taken.shape, taken.size_m);
  const double height_m = heightOf(taken.shape, taken.size_m);
  if (width_m > std::min(hollow_width_m, hollow_length_m) || height_m > hollow_height_m) {
    fail(actionPath(index, "object"),
         quoted(taken.id) + " (" + metres(width_m) + " wide, " + metres(height_m) +
             " high) does not fit in the hollow of hand " + quoted(hand.id) + " (" +
             metres(hollow_width_m) + " × " + metres(hollow_length_m) + ", " +
             metres(hollow_height_m) + " high)");
  }
  const Pose object_pose = timeline_.poseAt(o, t0);
  const Pose hand_pose = timeline_.poseAt(h, t0);
  addMotion(h, index, t0, t1, Pose{object_pose.position_m, hand_pose.yaw_deg}, a.easing,
            Eigen::Vector3d(0, 0, a.arc_height_m.value_or(0.0)));
  exclusives_.push_back({h, t0, t1, index});
  exclusives_.push_back({o, t0, t1, index});
  timeline_.tracks_[o].holds.push_back(
      {h, t1, std::numeric_limits<double>::infinity(), object_pose.yaw_deg});
}

void TimelineCompiler::compileRelease(std::size_t index) {
  const Action& a = scenario_.timeline[index];
  const std::size_t h = object(index, "hand", a.hand);
  requireShape(index, "hand", h, Shape::kHand, "the hand of a release");
  const double t = a.at_s;
  checkTimes(index, t, t, "at");
  requireFree(index, "hand", h, t, t);
  const std::size_t carried = heldBy(h, t);
  if (carried == ScenarioTimeline::kNone) {
    fail(actionPath(index, "hand"),
         "hand " + quoted(scenario_.objects[h].id) + " carries nothing at " + seconds(t));
  }
  const Pose hand_pose = timeline_.poseAt(h, t);
  for (ScenarioTimeline::Hold& hold : timeline_.tracks_[carried].holds) {
    if (hold.holder == h && hold.from_s <= t && t < hold.until_s) {
      hold.until_s = t;
      const Eigen::Vector3d place =
          a.to_m ? *a.to_m
                 : Eigen::Vector3d(hand_pose.position_m.x(), hand_pose.position_m.y(), 0.0);
      addJump(carried, index, t, Pose{place, hold.yaw_deg});
      break;
    }
  }
}

void TimelineCompiler::compileReveal(std::size_t index) {
  const Action& a = scenario_.timeline[index];
  const std::size_t o = object(index, "object", a.object);
  const ScenarioObject& revealed = scenario_.objects[o];
  ScenarioTimeline::Track& track = timeline_.tracks_[o];
  if (!revealed.hidden_at_start) {
    fail(actionPath(index, "object"),
         quoted(revealed.id) + " is not hidden_at_start, so it cannot be revealed");
  }
  if (std::isfinite(track.reveal_s)) {
    fail(actionPath(index, "object"),
         quoted(revealed.id) + " is revealed already at " + seconds(track.reveal_s));
  }
  const double t = a.at_s;
  checkTimes(index, t, t, "at");
  Pose place = track.initial;
  if (a.to_m) {
    place.position_m = *a.to_m;
  } else if (!a.hand.empty()) {
    const std::size_t h = object(index, "hand", a.hand);
    requireShape(index, "hand", h, Shape::kHand, "the hand of a reveal");
    requireFree(index, "hand", h, t, t);
    const Eigen::Vector3d hand_m = timeline_.poseAt(h, t).position_m;
    place.position_m = Eigen::Vector3d(hand_m.x(), hand_m.y(), 0.0);
  }
  track.reveal_s = t;
  addJump(o, index, t, place);
}

void TimelineCompiler::compileShuffle(std::size_t index) {
  const Action& a = scenario_.timeline[index];
  if (a.cups.size() < 2) {
    fail(actionPath(index, "cups"), "a shuffle needs at least two cups");
  }
  if (a.swaps < 1) {
    fail(actionPath(index, "swaps"), "must be at least 1");
  }
  if (!(a.swap_duration_s > 0.0)) {
    fail(actionPath(index, "swap_duration"), "must be > 0");
  }
  if (a.pause_s < 0.0 || a.jitter_m < 0.0) {
    fail(actionPath(index, a.pause_s < 0.0 ? "pause" : "jitter"), "must not be negative");
  }
  const double t_end = a.at_s + a.swaps * a.swap_duration_s + (a.swaps - 1) * a.pause_s;
  checkTimes(index, a.at_s, t_end, "swaps");
  std::vector<std::size_t> cups;
  for (std::size_t j = 0; j < a.cups.size(); ++j) {
    const std::string field = "cups/" + std::to_string(j);
    const std::size_t c = object(index, field, a.cups[j]);
    requireShape(index, field, c, Shape::kCup, "a cup of a shuffle");
    if (std::find(cups.begin(), cups.end(), c) != cups.end()) {
      fail(actionPath(index, field), quoted(a.cups[j]) + " is listed twice");
    }
    requireFree(index, field, c, a.at_s, t_end);
    cups.push_back(c);
  }
  if (a.arc_side_max_m && !(*a.arc_side_max_m > 0.0)) {
    fail(actionPath(index, "arc_side_max"), "must be > 0");
  }
  // One generator per action, so a shuffle's draws do not depend on the other actions.
  std::mt19937_64 engine(splitMix64(scenario_.seed ^ splitMix64(index + 1)));
  // occupant[p]: the cup (index into `cups`) on place p; the places are where the cups stood
  // at the start, in listed order, so "neighbours" means next to each other in that order.
  std::vector<std::size_t> occupant(cups.size());
  for (std::size_t p = 0; p < cups.size(); ++p) {
    occupant[p] = p;
  }
  const bool neighbours = a.pairs == SwapPairs::kNeighbours;
  const std::uint64_t pairs = neighbours ? cups.size() - 1 : cups.size() * (cups.size() - 1) / 2;
  std::uint64_t previous = pairs;
  for (int k = 0; k < a.swaps; ++k) {
    const double t0 = a.at_s + k * (a.swap_duration_s + a.pause_s);
    const double t1 = t0 + a.swap_duration_s;
    // Never the same pair twice in a row (that would undo the swap), unless there is only one.
    std::uint64_t pair =
        previous == pairs || pairs == 1 ? engine() % pairs : engine() % (pairs - 1);
    if (previous != pairs && pairs > 1 && pair >= previous) {
      ++pair;
    }
    previous = pair;
    std::size_t first = 0;
    std::size_t second = 0;
    if (neighbours) {
      // Pair p is places p and p + 1, whichever cups stand there now.
      first = occupant[pair];
      second = occupant[pair + 1];
      std::swap(occupant[pair], occupant[pair + 1]);
    } else {
      while (pair >= cups.size() - 1 - first) {
        pair -= cups.size() - 1 - first;
        ++first;
      }
      second = first + 1 + pair;
    }
    const double side = (engine() & 1u) ? 1.0 : -1.0;
    const Eigen::Vector3d jitter_first(a.jitter_m * symmetricUnit(engine),
                                       a.jitter_m * symmetricUnit(engine), 0.0);
    const Eigen::Vector3d jitter_second(a.jitter_m * symmetricUnit(engine),
                                        a.jitter_m * symmetricUnit(engine), 0.0);
    const Pose from_first = timeline_.poseAt(cups[first], t0);
    const Pose from_second = timeline_.poseAt(cups[second], t0);
    Eigen::Vector3d delta = from_second.position_m - from_first.position_m;
    delta.z() = 0.0;
    Eigen::Vector3d arc = Eigen::Vector3d::Zero();
    if (a.path == SwapPath::kArc && delta.norm() > 1e-9) {
      // Sideways by half the distance at the middle: the cups are then a full distance apart.
      arc = side * Eigen::Vector3d(-delta.y(), delta.x(), 0.0) / 2.0;
      // A cap keeps long swaps (across a row of many cups) on the table and in view.
      if (a.arc_side_max_m && arc.norm() > *a.arc_side_max_m) {
        arc *= *a.arc_side_max_m / arc.norm();
      }
    }
    addMotion(cups[first], index, t0, t1,
              Pose{from_second.position_m + jitter_first, from_first.yaw_deg}, a.easing, arc);
    addMotion(cups[second], index, t0, t1,
              Pose{from_first.position_m + jitter_second, from_second.yaw_deg}, a.easing, -arc);
  }
}

}  // namespace anchorlab::sim
