// The timeline entries of a scenario file: one set of fields per kind of action. Only the form
// is checked here; references, shapes, times and states are TimelineCompiler's.
#include <limits>

#include <anchorlab/sim/scenario_fields.hpp>

namespace anchorlab::sim::detail {
namespace {

using nlohmann::json;

constexpr double kHuge = std::numeric_limits<double>::max();

// The fields every motion (move, carry, cover, uncover, grasp) may have.
void readMotion(const ScenarioFields& fields, Action& action) {
  action.duration_s = fields.numberIn("duration", 1.0, 0.0, kHuge);
  action.easing = fields.easing();
  if (fields.has("arc_height")) {
    action.arc_height_m = fields.number("arc_height");
  }
}

Action readMove(const json& value, const std::string& path, bool carry) {
  Action action;
  action.kind = ActionKind::kMove;
  const char* mover = carry ? "hand" : "object";
  const ScenarioFields fields(
      value, path, {"action", "at", mover},
      {"comment", "to", "by", "duration", "easing", "yaw_deg", "arc_height"});
  action.object = fields.text(mover);
  if (fields.has("to") == fields.has("by")) {
    failField(fields.path(fields.has("to") ? "by" : "to"),
              fields.has("to") ? "give either to or by, not both" : "missing (or give by)");
  }
  if (fields.has("to")) {
    action.to_m = fields.vector3("to");
  } else {
    action.by_m = fields.vector3("by");
  }
  if (fields.has("yaw_deg")) {
    action.yaw_deg = fields.number("yaw_deg");
  }
  readMotion(fields, action);
  return action;
}

Action readCover(const json& value, const std::string& path) {
  Action action;
  action.kind = ActionKind::kCover;
  const ScenarioFields fields(value, path, {"action", "at", "cup", "object"},
                              {"comment", "duration", "easing", "arc_height"});
  action.cup = fields.text("cup");
  action.object = fields.text("object");
  readMotion(fields, action);
  return action;
}

Action readUncover(const json& value, const std::string& path) {
  Action action;
  action.kind = ActionKind::kUncover;
  const ScenarioFields fields(value, path, {"action", "at", "cup"},
                              {"comment", "duration", "easing", "arc_height", "to", "height"});
  action.cup = fields.text("cup");
  if (fields.has("to") && fields.has("height")) {
    failField(fields.path("height"), "give either to or height, not both");
  }
  if (fields.has("to")) {
    action.to_m = fields.vector3("to");
  }
  action.height_m = fields.numberIn("height", action.height_m, 0.0, kHuge, true);
  readMotion(fields, action);
  return action;
}

Action readGrasp(const json& value, const std::string& path) {
  Action action;
  action.kind = ActionKind::kGrasp;
  const ScenarioFields fields(value, path, {"action", "at", "hand", "object"},
                              {"comment", "duration", "easing", "arc_height"});
  action.hand = fields.text("hand");
  action.object = fields.text("object");
  readMotion(fields, action);
  return action;
}

Action readRelease(const json& value, const std::string& path) {
  Action action;
  action.kind = ActionKind::kRelease;
  action.duration_s = 0.0;
  const ScenarioFields fields(value, path, {"action", "at", "hand"}, {"comment", "to"});
  action.hand = fields.text("hand");
  if (fields.has("to")) {
    action.to_m = fields.vector3("to");
  }
  return action;
}

Action readReveal(const json& value, const std::string& path) {
  Action action;
  action.kind = ActionKind::kReveal;
  action.duration_s = 0.0;
  const ScenarioFields fields(value, path, {"action", "at", "object"}, {"comment", "to", "hand"});
  action.object = fields.text("object");
  if (fields.has("to") && fields.has("hand")) {
    failField(fields.path("hand"), "give either to or hand, not both");
  }
  if (fields.has("to")) {
    action.to_m = fields.vector3("to");
  }
  action.hand = fields.text("hand", "");
  return action;
}

Action readShuffle(const json& value, const std::string& path) {
  Action action;
  action.kind = ActionKind::kShuffle;
  const ScenarioFields fields(
      value, path, {"action", "at", "cups", "swaps"},
      {"comment", "swap_duration", "pause", "path", "jitter", "easing", "pairs", "arc_side_max"});
  const json& cups = fields.array("cups");
  for (std::size_t i = 0; i < cups.size(); ++i) {
    action.cups.push_back(textAt(cups[i], pointer(fields.path("cups"), i)));
  }
  action.swaps = static_cast<int>(wholeNumberAt(fields.at("swaps"), fields.path("swaps"), 1, 100000,
                                                "expected a whole number from 1 to 100000"));
  action.swap_duration_s = fields.numberIn("swap_duration", 1.0, 0.0, kHuge, true);
  action.pause_s = fields.numberIn("pause", 0.0, 0.0, kHuge);
  action.jitter_m = fields.numberIn("jitter", 0.0, 0.0, kHuge);
  action.easing = fields.easing();
  const std::string swap_path = fields.text("path", "arc");
  if (swap_path != "arc" && swap_path != "straight") {
    failField(fields.path("path"), "unknown path '" + swap_path + "' (expected arc or straight)");
  }
  action.path = swap_path == "arc" ? SwapPath::kArc : SwapPath::kStraight;
  const std::string pairs = fields.text("pairs", "any");
  if (pairs != "any" && pairs != "neighbours") {
    failField(fields.path("pairs"), "unknown pairs '" + pairs + "' (expected any or neighbours)");
  }
  action.pairs = pairs == "any" ? SwapPairs::kAny : SwapPairs::kNeighbours;
  if (fields.has("arc_side_max")) {
    action.arc_side_max_m = fields.numberIn("arc_side_max", 0.0, 0.0, kHuge, true);
  }
  return action;
}

}  // namespace

Action parseAction(const json& value, const std::string& path) {
  if (!value.is_object()) {
    failField(path, "expected an object");
  }
  if (!value.contains("action")) {
    failField(pointer(path, "action"), "missing");
  }
  const std::string keyword = textAt(value.at("action"), pointer(path, "action"));
  Action action;
  if (keyword == "move" || keyword == "carry") {
    action = readMove(value, path, keyword == "carry");
  } else if (keyword == "cover") {
    action = readCover(value, path);
  } else if (keyword == "uncover" || keyword == "lift") {
    action = readUncover(value, path);
  } else if (keyword == "grasp") {
    action = readGrasp(value, path);
  } else if (keyword == "release") {
    action = readRelease(value, path);
  } else if (keyword == "reveal") {
    action = readReveal(value, path);
  } else if (keyword == "shuffle") {
    action = readShuffle(value, path);
  } else {
    failField(pointer(path, "action"),
              "unknown action '" + keyword +
                  "' (expected move, carry, cover, uncover, lift, grasp, release, reveal or "
                  "shuffle)");
  }
  action.keyword = keyword;
  action.at_s = numberAt(value.at("at"), pointer(path, "at"));
  return action;
}

}  // namespace anchorlab::sim::detail
