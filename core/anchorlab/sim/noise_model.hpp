#pragma once

namespace anchorlab::sim {

/// Kinect2-like sensor noise. All effects are drawn from a seeded generator, so a frame is
/// the same for the same seed and frame index.
struct NoiseModel {
  /// Depth noise σ(z) = depth_sigma_base_m + depth_sigma_per_m2 · z², metres.
  double depth_sigma_base_m = 0.0015;
  double depth_sigma_per_m2 = 0.0015;
  /// A return is missing when the surface is seen at more than this angle from its normal
  /// (degrees); between 70 % of it and it, with a probability rising linearly from 0 to
  /// `grazing_dropout`.
  double grazing_angle_deg = 80.0;
  double grazing_dropout = 0.5;
  /// At depth discontinuities larger than this (metres), pixels on the far side are dropped
  /// with probability `edge_dropout` and become flying pixels (depth between the two sides)
  /// with probability `flying_pixel_rate`.
  double edge_jump_m = 0.03;
  double edge_dropout = 0.3;
  double flying_pixel_rate = 0.15;
  /// Colour noise: Gaussian σ per channel on the 0–255 scale.
  double color_sigma = 3.0;
};

}  // namespace anchorlab::sim
