#pragma once

#include <cstdint>

#include <anchorlab/sim/scenario.hpp>

namespace anchorlab::sim {

/// How far a variant may stray from its scenario.
struct VariantSpread {
  /// Each colour channel is scaled by a factor in [1 − c, 1 + c]; objects of one colour stay
  /// one colour (twins remain twins).
  double color_scale = 0.15;
  /// Initial positions move by up to this in x and y (metres), yaws by up to this (degrees).
  double position_m = 0.02;
  double yaw_deg = 20.0;
  /// Ambient and diffuse light scale by a factor in [1 − l, 1 + l]; the light direction turns
  /// by up to `light_turn_deg` about the vertical.
  double light_scale = 0.25;
  double light_turn_deg = 40.0;
};

/// Variant `index` of `scenario`: colours, initial poses, light and seed redrawn within
/// `spread`, deterministically from (scenario seed, index). Variant 0 is the scenario itself.
/// The name and source get "#index" appended.
Scenario scenarioVariant(const Scenario& scenario, std::uint64_t index,
                         const VariantSpread& spread = {});

/// `scenario` with its first shuffle making `swaps` swaps (≥ 1) instead of its own count;
/// every action that starts after the shuffle, and the duration, move by the time the swaps
/// added (or took away), so the rest of the timeline plays as written. The name gets
/// "/swaps=N" appended. Throws std::invalid_argument for a scenario without a shuffle.
Scenario withShuffleSwaps(const Scenario& scenario, int swaps);

}  // namespace anchorlab::sim
