#include <anchorlab/common/error.hpp>
#include <anchorlab/config/segmentation_params_reader.hpp>

namespace anchorlab::config {
namespace {

void requirePositive(const Config& config, const std::string& key, double value) {
  if (!(value > 0.0)) {
    throw InputError(config.source() + ": perception.segmentation." + key + ": must be > 0");
  }
}

}  // namespace

void readSegmentationParams(const Config& config, perception::SegmentationParams& params) {
  SectionReader reader(config, "perception.segmentation");
  reader.read("normal_max_depth_change_factor", params.normal_max_depth_change_factor);
  reader.read("normal_smoothing_size", params.normal_smoothing_size);
  reader.read("plane_min_inliers", params.plane_min_inliers);
  reader.read("plane_angular_threshold_deg", params.plane_angular_threshold_deg);
  reader.read("plane_distance_threshold_m", params.plane_distance_threshold_m);
  reader.read("plane_refine_factor", params.plane_refine_factor);
  reader.read("plane_max_curvature", params.plane_max_curvature);
  reader.read("plane_decimation", params.plane_decimation);
  reader.read("cluster_min_points", params.cluster_min_points);
  reader.read("cluster_tolerance_m", params.cluster_tolerance_m);
  reader.read("fragment_max_points", params.fragment_max_points);
  reader.read("fragment_join_m", params.fragment_join_m);
  reader.read("scale_counts", params.scale_counts);
  reader.section("workspace");
  reader.finish();
  SectionReader workspace(config, "perception.segmentation.workspace");
  workspace.read("frame", params.workspace.frame);
  workspace.read("min_m", params.workspace.min_m);
  workspace.read("max_m", params.workspace.max_m);
  workspace.finish();

  requirePositive(config, "normal_max_depth_change_factor", params.normal_max_depth_change_factor);
  requirePositive(config, "normal_smoothing_size", params.normal_smoothing_size);
  requirePositive(config, "plane_min_inliers", params.plane_min_inliers);
  requirePositive(config, "plane_angular_threshold_deg", params.plane_angular_threshold_deg);
  requirePositive(config, "plane_distance_threshold_m", params.plane_distance_threshold_m);
  requirePositive(config, "plane_refine_factor", params.plane_refine_factor);
  requirePositive(config, "plane_max_curvature", params.plane_max_curvature);
  requirePositive(config, "plane_decimation", params.plane_decimation);
  requirePositive(config, "cluster_min_points", params.cluster_min_points);
  requirePositive(config, "cluster_tolerance_m", params.cluster_tolerance_m);
  if (params.fragment_max_points < 0 || params.fragment_join_m < 0.0) {
    throw InputError(config.source() + ": perception.segmentation.fragment_*: must be ≥ 0");
  }
  if (!(params.workspace.min_m.array() < params.workspace.max_m.array()).all()) {
    throw InputError(
        config.source() +
        ": perception.segmentation.workspace: min_m must be below max_m on every axis");
  }
}

}  // namespace anchorlab::config
