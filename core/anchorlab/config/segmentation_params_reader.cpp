#include <anchorlab/common/error.hpp>
#include <anchorlab/config/segmentation_params_reader.hpp>

namespace anchorlab::config {
namespace {

void requirePositive(const Config& config, const std::string& key, double value) {
  if (!(value > 0.0)) {
    throw InputError(config.source() + ": perception.segmentation." + key + ": must be > 0");
  }
}

void readSupportParams(const Config& config, perception::SupportParams& params) {
  SectionReader reader(config, "perception.segmentation.support");
  reader.read("mode", params.mode);
  reader.read("max_tilt_deg", params.max_tilt_deg);
  reader.read("max_camera_pitch_deg", params.max_camera_pitch_deg);
  reader.read("min_area_m2", params.min_area_m2);
  reader.read("max_distance_m", params.max_distance_m);
  reader.read("min_height_m", params.min_height_m);
  reader.read("max_height_m", params.max_height_m);
  reader.read("hull_margin_m", params.hull_margin_m);
  reader.read("reestimate_s", params.reestimate_s);
  reader.read("moved_angle_deg", params.moved_angle_deg);
  reader.read("moved_offset_m", params.moved_offset_m);
  reader.read("moved_confirmations", params.moved_confirmations);
  reader.read("decimation", params.decimation);
  reader.read("angular_threshold_deg", params.angular_threshold_deg);
  reader.finish();
  const std::string where = config.source() + ": perception.segmentation.support.";
  if (params.mode != "auto" && params.mode != "always" && params.mode != "never") {
    throw InputError(where + "mode: \"" + params.mode + "\" is not auto, always or never");
  }
  for (const auto& [key, value] :
       {std::pair<const char*, double>{"max_tilt_deg", params.max_tilt_deg},
        {"max_camera_pitch_deg", params.max_camera_pitch_deg},
        {"max_distance_m", params.max_distance_m},
        {"max_height_m", params.max_height_m},
        {"reestimate_s", params.reestimate_s},
        {"angular_threshold_deg", params.angular_threshold_deg}}) {
    if (!(value > 0.0)) {
      throw InputError(where + key + ": must be > 0");
    }
  }
  if (params.max_tilt_deg >= 90.0 || params.max_camera_pitch_deg >= 90.0) {
    throw InputError(where + "max_tilt_deg and max_camera_pitch_deg: must be < 90");
  }
  if (params.min_area_m2 < 0.0 || params.min_height_m < 0.0 || params.hull_margin_m < 0.0 ||
      params.moved_angle_deg < 0.0 || params.moved_offset_m < 0.0 || params.decimation < 0 ||
      params.moved_confirmations < 1) {
    throw InputError(where +
                     "min_area_m2, min_height_m, hull_margin_m, moved_angle_deg, moved_offset_m "
                     "and decimation: must be ≥ 0; moved_confirmations ≥ 1");
  }
  if (params.min_height_m >= params.max_height_m) {
    throw InputError(where + "min_height_m: must be below max_height_m");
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
  reader.section("support");
  reader.finish();
  SectionReader workspace(config, "perception.segmentation.workspace");
  workspace.read("frame", params.workspace.frame);
  workspace.read("min_m", params.workspace.min_m);
  workspace.read("max_m", params.workspace.max_m);
  workspace.finish();
  readSupportParams(config, params.support);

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
