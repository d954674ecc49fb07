#include <algorithm>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include <anchorlab/common/error.hpp>
#include <anchorlab/sim/scenario.hpp>
#include <anchorlab/sim/scenario_fields.hpp>
#include <anchorlab/sim/scenario_timeline.hpp>

namespace anchorlab::sim {
namespace {

using detail::failField;
using detail::pointer;
using detail::ScenarioFields;
using nlohmann::json;

constexpr double kHuge = std::numeric_limits<double>::max();

void readCamera(const json& value, Scenario& scenario) {
  const ScenarioFields fields(value, "/camera", {}, {"preset", "position", "look_at", "up"});
  scenario.camera_preset = fields.text("preset", scenario.camera_preset);
  CameraPose& pose = scenario.camera;
  pose.position_m = fields.vector3("position", pose.position_m);
  pose.look_at_m = fields.vector3("look_at", pose.look_at_m);
  pose.up = fields.vector3("up", pose.up);
}

void readNoise(const json& value, NoiseModel& noise) {
  const ScenarioFields fields(
      value, "/noise", {},
      {"depth_sigma_base_m", "depth_sigma_per_m2", "grazing_angle_deg", "grazing_dropout",
       "edge_jump_m", "edge_dropout", "flying_pixel_rate", "color_sigma"});
  noise.depth_sigma_base_m =
      fields.numberIn("depth_sigma_base_m", noise.depth_sigma_base_m, 0, kHuge);
  noise.depth_sigma_per_m2 =
      fields.numberIn("depth_sigma_per_m2", noise.depth_sigma_per_m2, 0, kHuge);
  noise.grazing_angle_deg = fields.numberIn("grazing_angle_deg", noise.grazing_angle_deg, 0, 90);
  noise.grazing_dropout = fields.numberIn("grazing_dropout", noise.grazing_dropout, 0, 1);
  noise.edge_jump_m = fields.numberIn("edge_jump_m", noise.edge_jump_m, 0, kHuge);
  noise.edge_dropout = fields.numberIn("edge_dropout", noise.edge_dropout, 0, 1);
  noise.flying_pixel_rate = fields.numberIn("flying_pixel_rate", noise.flying_pixel_rate, 0, 1);
  noise.color_sigma = fields.numberIn("color_sigma", noise.color_sigma, 0, kHuge);
}

void readRoom(const json& value, Room& room) {
  const ScenarioFields fields(
      value, "/room", {},
      {"table_size_m", "table_rgb", "floor_depth_m", "floor_rgb", "wall_distance_m", "wall_rgb"});
  if (fields.has("table_size_m")) {
    const json& size = fields.at("table_size_m");
    if (!size.is_array() || size.size() != 2) {
      failField(fields.path("table_size_m"), "expected a list of 2 numbers");
    }
    for (int i = 0; i < 2; ++i) {
      room.table_size_m[i] = detail::numberAt(size[i], pointer(fields.path("table_size_m"), i));
      if (!(room.table_size_m[i] > 0.0)) {
        failField(pointer(fields.path("table_size_m"), i), "must be > 0");
      }
    }
  }
  room.table_rgb = fields.rgb("table_rgb", room.table_rgb);
  room.floor_depth_m = fields.numberIn("floor_depth_m", room.floor_depth_m, 0, kHuge, true);
  room.floor_rgb = fields.rgb("floor_rgb", room.floor_rgb);
  room.wall_distance_m = fields.numberIn("wall_distance_m", room.wall_distance_m, 0, kHuge, true);
  room.wall_rgb = fields.rgb("wall_rgb", room.wall_rgb);
}

Eigen::Vector3d direction(const ScenarioFields& fields, const Eigen::Vector3d& fallback) {
  const Eigen::Vector3d result = fields.vector3("direction", fallback);
  if (result.norm() < 1e-9) {
    failField(fields.path("direction"), "must not be the zero vector");
  }
  return result;
}

void readLight(const json& value, Light& light) {
  const ScenarioFields fields(value, "/light", {}, {"direction", "ambient", "diffuse"});
  light.direction = direction(fields, light.direction);
  light.ambient = fields.numberIn("ambient", light.ambient, 0, 1);
  light.diffuse = fields.numberIn("diffuse", light.diffuse, 0, 1);
}

LightChange readLightChange(const json& value, const std::string& path) {
  const ScenarioFields fields(value, path, {"at"},
                              {"duration", "easing", "ambient", "diffuse", "direction", "comment"});
  LightChange change;
  change.at_s = fields.number("at");
  change.duration_s = fields.numberIn("duration", 0.0, 0, kHuge);
  change.easing = fields.easing();
  if (fields.has("ambient")) {
    change.ambient = fields.numberIn("ambient", 0, 0, 1);
  }
  if (fields.has("diffuse")) {
    change.diffuse = fields.numberIn("diffuse", 0, 0, 1);
  }
  if (fields.has("direction")) {
    change.direction = direction(fields, Eigen::Vector3d::UnitZ());
  }
  if (!change.ambient && !change.diffuse && !change.direction) {
    failField(path, "a light change needs at least one of ambient, diffuse and direction");
  }
  return change;
}

ScenarioObject readObject(const json& value, const std::string& path) {
  const ScenarioFields fields(value, path, {"id", "class", "shape", "size", "color", "position"},
                              {"yaw_deg", "hidden_at_start", "comment"});
  ScenarioObject object;
  object.id = fields.text("id");
  object.class_label = fields.text("class");
  const std::string shape = fields.text("shape");
  try {
    object.shape = shapeFromName(shape);
  } catch (const std::invalid_argument& e) {
    failField(fields.path("shape"), e.what());
  }
  object.size_m = fields.vector3("size");
  for (int i = 0; i < 3; ++i) {
    if (!(object.size_m[i] > 0.0)) {
      failField(pointer(fields.path("size"), i), "must be > 0");
    }
  }
  object.color_rgb = fields.rgb("color", object.color_rgb);
  object.position_m = fields.vector3("position");
  object.yaw_deg = fields.number("yaw_deg", 0.0);
  object.hidden_at_start = fields.boolean("hidden_at_start", false);
  return object;
}

Scenario readDocument(const json& document) {
  const ScenarioFields fields(
      document, "", {"name", "duration", "fps", "objects", "timeline"},
      {"$schema", "description", "seed", "camera", "noise", "room", "light", "light_changes"});
  Scenario scenario;
  scenario.name = fields.text("name");
  scenario.description = fields.anyText("description");
  scenario.seed = fields.unsignedInteger("seed", 0);
  scenario.duration_s = fields.numberIn("duration", 0, 0, kHuge, true);
  scenario.fps = fields.numberIn("fps", 0, 0, 1000, true);
  if (fields.has("camera")) {
    readCamera(fields.at("camera"), scenario);
  }
  if (fields.has("noise")) {
    readNoise(fields.at("noise"), scenario.noise);
  }
  if (fields.has("room")) {
    readRoom(fields.at("room"), scenario.room);
  }
  if (fields.has("light")) {
    readLight(fields.at("light"), scenario.light);
  }
  if (fields.has("light_changes")) {
    const json& changes = fields.array("light_changes");
    for (std::size_t i = 0; i < changes.size(); ++i) {
      scenario.light_changes.push_back(readLightChange(changes[i], pointer("/light_changes", i)));
    }
  }
  const json& objects = fields.array("objects");
  for (std::size_t i = 0; i < objects.size(); ++i) {
    scenario.objects.push_back(readObject(objects[i], pointer("/objects", i)));
  }
  const json& timeline = fields.array("timeline");
  for (std::size_t i = 0; i < timeline.size(); ++i) {
    scenario.timeline.push_back(detail::parseAction(timeline[i], pointer("/timeline", i)));
  }
  return scenario;
}

// "line L, column C" of the byte at `offset` (both from 1; columns count bytes).
std::string lineAndColumn(const std::string& text, std::size_t offset) {
  std::size_t line = 1;
  std::size_t column = 1;
  for (std::size_t i = 0; i < std::min(offset, text.size()); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

}  // namespace

const char* easingName(Easing easing) {
  return easing == Easing::kLinear ? "linear" : "ease-in-out";
}

Easing easingFromName(const std::string& name) {
  if (name == "linear") {
    return Easing::kLinear;
  }
  if (name == "ease-in-out") {
    return Easing::kEaseInOut;
  }
  throw std::invalid_argument("unknown easing '" + name + "' (expected linear or ease-in-out)");
}

Scenario readScenario(std::istream& in, const std::string& source) {
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  json document;
  try {
    document = json::parse(text);
  } catch (const json::parse_error& e) {
    // nlohmann's message: "[json.exception.parse_error.101] parse error at line L, column C:
    // syntax error while parsing value - PROBLEM"; keep only the problem.
    std::string problem = e.what();
    const std::size_t dash = problem.find(" - ");
    problem = dash == std::string::npos ? problem.substr(problem.find(']') + 2)
                                        : problem.substr(dash + 3);
    const std::size_t offset = e.byte == 0 ? 0 : e.byte - 1;
    throw InputError(source + ": invalid JSON at " + lineAndColumn(text, offset) + ": " + problem);
  } catch (const json::exception& e) {
    // A number too large for a double is out_of_range, not a parse error (found by fuzzing).
    const std::string message = e.what();
    throw InputError(source + ": invalid JSON: " + message.substr(message.find(']') + 2));
  }
  Scenario scenario;
  try {
    scenario = readDocument(document);
  } catch (const detail::FieldError& e) {
    throw InputError(source + ": " + e.path + ": " + e.problem);
  }
  scenario.source = source;
  // The timeline's checks (references, shapes, times, states) are the player's, run here so a
  // bad file is rejected when it is read.
  ScenarioTimeline check(scenario);
  return scenario;
}

Scenario readScenarioFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path + ": cannot open scenario file");
  }
  return readScenario(in, path);
}

Scenario withSeed(Scenario scenario, std::uint64_t seed) {
  scenario.seed = seed;
  return scenario;
}

}  // namespace anchorlab::sim
