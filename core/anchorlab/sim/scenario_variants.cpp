#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include <anchorlab/sim/noise_source.hpp>
#include <anchorlab/sim/scenario_variants.hpp>

namespace anchorlab::sim {

Scenario scenarioVariant(const Scenario& scenario, std::uint64_t index,
                         const VariantSpread& spread) {
  if (index == 0) {
    return scenario;
  }
  Scenario variant = scenario;
  NoiseSource rng(scenario.seed * 0x9E3779B97F4A7C15ull + index);
  auto symmetric = [&rng](double half_width) { return (2.0 * rng.uniform() - 1.0) * half_width; };
  // One scale per distinct colour, so identical objects stay identical.
  std::map<std::array<double, 3>, Eigen::Vector3d> scale_of_colour;
  for (ScenarioObject& object : variant.objects) {
    const std::array<double, 3> key{object.color_rgb.x(), object.color_rgb.y(),
                                    object.color_rgb.z()};
    auto found = scale_of_colour.find(key);
    if (found == scale_of_colour.end()) {
      const Eigen::Vector3d scale(1.0 + symmetric(spread.color_scale),
                                  1.0 + symmetric(spread.color_scale),
                                  1.0 + symmetric(spread.color_scale));
      found = scale_of_colour.emplace(key, scale).first;
    }
    object.color_rgb = object.color_rgb.cwiseProduct(found->second).cwiseMax(0.0).cwiseMin(1.0);
    object.position_m.x() += symmetric(spread.position_m);
    object.position_m.y() += symmetric(spread.position_m);
    object.yaw_deg += symmetric(spread.yaw_deg);
  }
  variant.light.ambient =
      std::clamp(variant.light.ambient * (1.0 + symmetric(spread.light_scale)), 0.0, 1.0);
  variant.light.diffuse =
      std::clamp(variant.light.diffuse * (1.0 + symmetric(spread.light_scale)), 0.0, 1.0);
  const double turn = symmetric(spread.light_turn_deg) * M_PI / 180.0;
  variant.light.direction =
      Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()) * variant.light.direction;
  variant.seed = scenario.seed + 1000003ull * index;
  variant.name += "#" + std::to_string(index);
  variant.source += "#" + std::to_string(index);
  return variant;
}

Scenario withShuffleSwaps(const Scenario& scenario, int swaps) {
  if (swaps < 1) {
    throw std::invalid_argument("a shuffle needs at least one swap");
  }
  Scenario result = scenario;
  const auto shuffle = std::find_if(result.timeline.begin(), result.timeline.end(),
                                    [](const Action& a) { return a.kind == ActionKind::kShuffle; });
  if (shuffle == result.timeline.end()) {
    throw std::invalid_argument(scenario.name + " has no shuffle");
  }
  const double per_swap_s = shuffle->swap_duration_s + shuffle->pause_s;
  const double old_end_s = shuffle->at_s + shuffle->swaps * per_swap_s;
  const double shift_s = (swaps - shuffle->swaps) * per_swap_s;
  shuffle->swaps = swaps;
  for (Action& action : result.timeline) {
    if (&action != &*shuffle && action.at_s >= old_end_s - 1e-9) {
      action.at_s += shift_s;
    }
  }
  for (LightChange& change : result.light_changes) {
    if (change.at_s >= old_end_s - 1e-9) {
      change.at_s += shift_s;
    }
  }
  result.duration_s += shift_s;
  result.name += "/swaps=" + std::to_string(swaps);
  return result;
}

}  // namespace anchorlab::sim
