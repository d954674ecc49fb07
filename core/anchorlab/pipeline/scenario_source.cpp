#include <algorithm>
#include <chrono>
#include <set>

#include <anchorlab/common/stopwatch.hpp>
#include <anchorlab/pipeline/scenario_source.hpp>
#include <anchorlab/sim/scenario_frame_source.hpp>

namespace anchorlab::pipeline {

ScenarioSource::ScenarioSource(sim::Scenario scenario, std::optional<std::uint64_t> seed,
                               sim::OracleSegmenter::Params oracle)
    : player_(std::move(scenario), seed),
      renderer_(sim::kinect2Preset(player_.scenario().camera_preset), player_.scenario().camera,
                player_.scenario().noise),
      oracle_(oracle) {
  std::set<std::string> classes;
  for (const sim::ScenarioObject& object : player_.scenario().objects) {
    truth_ids_.push_back(object.id);
    classes.insert(object.class_label);
  }
  std::sort(truth_ids_.begin(), truth_ids_.end());
  class_labels_.assign(classes.begin(), classes.end());
}

bool ScenarioSource::next(PerceptFrame& frame) {
  if (next_ >= player_.frameCount()) {
    return false;
  }
  const double time_s = player_.frameTime(next_);
  const sim::Scene scene = player_.sceneAt(time_s);
  auto start = std::chrono::steady_clock::now();
  last_render_ = renderer_.render(scene, player_.seed(), next_);
  frame.stage_ms = {{"render", msSince(start)}};
  start = std::chrono::steady_clock::now();
  frame.time_s = time_s;
  frame.percepts =
      oracle_.segment(*last_render_, scene, time_s, player_.seed(), next_, class_labels_);
  frame.stage_ms.emplace_back("oracle", msSince(start));
  frame.truth_holders = sim::truthHolders(player_, time_s);
  frame.truth_visibility.clear();
  std::vector<std::string> object_ids;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    frame.truth_visibility[scene.objects[i].id] =
        i < last_render_->visible_fraction.size() ? last_render_->visible_fraction[i] : 0.0;
    object_ids.push_back(scene.objects[i].id);
  }
  frame.truth_regions.clear();
  if (truth_detail_) {
    frame.truth_regions = truthRegions(last_render_->instance, last_render_->points,
                                       last_render_->world_to_camera.inverse(), object_ids);
  }
  frame.view.reset();
  if (frame_views_) {
    auto view =
        std::make_shared<FrameView>(makeFrameView(sim::toRgbdFrame(*last_render_, scene, time_s)));
    // The oracle's segment of a percept is its object's visible pixels.
    for (const anchoring::Percept& percept : frame.percepts) {
      cv::Mat mask;
      for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        if (percept.truth_id && scene.objects[i].id == *percept.truth_id) {
          mask = last_render_->instance == static_cast<int>(i + 1);
        }
      }
      addOutline(*view, percept.id, mask);
    }
    frame.view = std::move(view);
  }
  ++next_;
  return true;
}

}  // namespace anchorlab::pipeline
