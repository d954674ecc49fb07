#pragma once

#include <string>

#include <Eigen/Core>

#include <anchorlab/perception/support_surface.hpp>

namespace anchorlab::perception {

/// A box in the target frame outside which nothing becomes a segment (the table and what is
/// on it, not the floor and walls around it).
struct Workspace {
  /// The box applies to frames whose `target_frame` is this ("world" for the simulator); other
  /// frames are not cropped, since a box in one frame means nothing in another.
  std::string frame = "world";
  Eigen::Vector3d min_m = Eigen::Vector3d::Constant(-1e9);
  Eigen::Vector3d max_m = Eigen::Vector3d::Constant(1e9);
};

/// Parameters of the organized segmentation (cloud::OrganizedSegmenter), with the original
/// system's values as defaults. Counts are for qHD (960 × 540); with `scale_counts` they scale
/// with the frame's pixels.
struct SegmentationParams {
  /// Integral-image normals: neighbours whose depth differs by more than this factor × depth
  /// are not smoothed over (keeps object borders sharp).
  float normal_max_depth_change_factor = 0.02f;
  /// Integral-image normals: smoothing window, pixels.
  float normal_smoothing_size = 10.0f;
  /// A plane needs at least this many inliers (qHD). The original system's 3000 also took the
  /// front of a milk carton (about 6000 px in VGA) in the real Kinect frame for a plane and cut
  /// it out of its object; supports (tables, floors, walls) are far larger.
  int plane_min_inliers = 10000;
  /// Neighbouring normals within this angle belong to one plane, degrees.
  double plane_angular_threshold_deg = 2.0;
  /// Neighbouring points within this distance of one plane equation belong to it, metres.
  double plane_distance_threshold_m = 0.016;
  /// Refinement grows each plane over neighbours within refine factor × the distance
  /// threshold of its model, so object bases are not split off but objects are not eaten.
  double plane_refine_factor = 0.89;
  /// A region more curved than this is not a plane (PCL's curvature of the fitted patch).
  double plane_max_curvature = 0.01;
  /// Normals and planes run on every n-th pixel of every n-th row (1: full resolution); a
  /// full-resolution point then joins a plane found near it when it lies within the
  /// refinement distance of that plane. Clusters always use every pixel.
  int plane_decimation = 2;
  /// A cluster needs at least this many points (qHD).
  int cluster_min_points = 150;
  /// Neighbouring points closer than this are in one cluster, metres.
  double cluster_tolerance_m = 0.015;
  /// A cluster of at most this many points (qHD)…
  int fragment_max_points = 600;
  /// …whose 3-D box is closer than this to a larger cluster's joins it (a thumb cut off from
  /// its palm); 0 joins nothing. Metres.
  double fragment_join_m = 0.01;
  /// Scale the two counts by width × height / (960 × 540).
  bool scale_counts = true;
  Workspace workspace;
  /// The workspace found from the data: the support plane's prism (README "The workspace").
  SupportParams support;
};

}  // namespace anchorlab::perception
