#include <algorithm>

#include <anchorlab/sim/scenario_frame_source.hpp>

namespace anchorlab::sim {

ScenarioFrameSource::ScenarioFrameSource(Scenario scenario, std::optional<std::uint64_t> seed)
    : player_(std::move(scenario), seed),
      renderer_(kinect2Preset(player_.scenario().camera_preset), player_.scenario().camera,
                player_.scenario().noise) {}

std::vector<std::string> ScenarioFrameSource::truthIds() const {
  std::vector<std::string> ids;
  for (const ScenarioObject& object : player_.scenario().objects) {
    ids.push_back(object.id);
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

bool ScenarioFrameSource::next(sensing::RgbdFrame& frame) {
  if (next_ >= player_.frameCount()) {
    return false;
  }
  renderFrame(next_, frame);
  ++next_;
  return true;
}

void ScenarioFrameSource::renderFrame(std::size_t index, sensing::RgbdFrame& frame) const {
  const double time_s = player_.frameTime(index);
  const Scene scene = player_.sceneAt(time_s);
  frame = toRgbdFrame(renderer_.render(scene, player_.seed(), index), scene, time_s);
  frame.truth.holders = truthHolders(player_, time_s);
}

std::map<std::string, std::string> truthHolders(const ScenarioPlayer& player, double time_s) {
  std::map<std::string, std::string> holders;
  for (const ScenarioObject& object : player.scenario().objects) {
    std::string holder = player.containerOf(object.id, time_s);
    if (holder.empty()) {
      holder = player.carrierOf(object.id, time_s);
    }
    if (!holder.empty()) {
      holders[object.id] = holder;
    }
  }
  return holders;
}

sensing::RgbdFrame toRgbdFrame(const RenderedFrame& rendered, const Scene& scene, double time_s) {
  sensing::RgbdFrame frame;
  frame.time_s = time_s;
  frame.intrinsics = rendered.intrinsics;
  frame.camera_to_target = rendered.world_to_camera.inverse();
  frame.target_frame = "world";
  frame.bgr = rendered.bgr;
  frame.depth_mm = rendered.depth_mm;
  frame.points = rendered.points;
  frame.truth.instance = rendered.instance;
  frame.truth.visible_fraction = rendered.visible_fraction;
  const Eigen::Vector2d half = scene.room.table_size_m / 2.0;
  frame.truth.table_xy = {
      {-half.x(), -half.y()}, {half.x(), -half.y()}, {half.x(), half.y()}, {-half.x(), half.y()}};
  for (const SceneObject& object : scene.objects) {
    frame.truth.object_ids.push_back(object.id);
    frame.truth.class_labels.push_back(object.class_label);
  }
  return frame;
}

}  // namespace anchorlab::sim
