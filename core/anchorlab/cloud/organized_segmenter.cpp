#include <chrono>
#include <cmath>
#include <limits>

#include <pcl/features/integral_image_normal.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/segmentation/euclidean_cluster_comparator.h>
#include <pcl/segmentation/organized_connected_component_segmentation.h>
#include <pcl/segmentation/organized_multi_plane_segmentation.h>
#include <pcl/segmentation/plane_refinement_comparator.h>

#include <anchorlab/cloud/organized_segmenter.hpp>

namespace anchorlab::cloud {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace

bool OrganizedSegmenter::liesInPlane(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                     const std::vector<int>& indices,
                                     const std::vector<pcl::ModelCoefficients>& planes) const {
  if (planes.empty() || indices.empty()) {
    return false;
  }
  std::size_t near = 0;
  for (const int index : indices) {
    const pcl::PointXYZ& p = cloud[static_cast<std::size_t>(index)];
    for (const pcl::ModelCoefficients& plane : planes) {
      const std::vector<float>& c = plane.values;
      if (std::fabs(c[0] * p.x + c[1] * p.y + c[2] * p.z + c[3]) <
          params_.plane_distance_threshold_m) {
        ++near;
        break;
      }
    }
  }
  return static_cast<double>(near) >=
         params_.cluster_max_plane_fraction * static_cast<double>(indices.size());
}

OrganizedSegmenter::OrganizedSegmenter() : OrganizedSegmenter(Params{}) {}
OrganizedSegmenter::OrganizedSegmenter(Params params) : params_(std::move(params)) {}

perception::SegmentationResult OrganizedSegmenter::segment(const sensing::RgbdFrame& frame) const {
  requireOrganizedFrame(frame, "organized segmentation");
  perception::SegmentationResult result;
  const double scale = params_.scale_counts ? countScale(frame) : 1.0;

  Clock::time_point start = Clock::now();
  // Everything below works on the workspace's window of the image; indices are the window's.
  const cv::Rect window = workspaceWindow(params_.workspace, frame);
  const int width = window.width;
  auto cloud = pcl::make_shared<Cloud>(static_cast<std::uint32_t>(window.width),
                                       static_cast<std::uint32_t>(window.height));
  std::size_t valid = 0;
  for (int v = 0; v < window.height; ++v) {
    const cv::Vec3f* row = frame.points.ptr<cv::Vec3f>(window.y + v) + window.x;
    for (int u = 0; u < window.width; ++u) {
      pcl::PointXYZ& p = cloud->at(u, v);
      p.x = row[u][0];
      p.y = row[u][1];
      p.z = row[u][2];
      valid += std::isfinite(p.z) ? 1 : 0;
    }
  }
  cloud->is_dense = false;
  result.stage_ms.emplace_back("cloud", msSince(start));
  if (valid == 0) {
    result.warning = window.empty() ? "no valid 3-D point inside the workspace"
                                    : "the frame has no valid 3-D points";
    return result;
  }

  start = Clock::now();
  auto normals = pcl::make_shared<pcl::PointCloud<pcl::Normal>>();
  pcl::IntegralImageNormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
  estimation.setNormalEstimationMethod(estimation.AVERAGE_3D_GRADIENT);
  estimation.setMaxDepthChangeFactor(params_.normal_max_depth_change_factor);
  estimation.setNormalSmoothingSize(params_.normal_smoothing_size);
  estimation.setInputCloud(cloud);
  estimation.compute(*normals);
  result.stage_ms.emplace_back("normals", msSince(start));

  start = Clock::now();
  pcl::OrganizedMultiPlaneSegmentation<pcl::PointXYZ, pcl::Normal, pcl::Label> planes;
  planes.setMinInliers(static_cast<unsigned>(std::max(1.0, params_.plane_min_inliers * scale)));
  planes.setAngularThreshold(params_.plane_angular_threshold_deg * M_PI / 180.0);
  planes.setDistanceThreshold(params_.plane_distance_threshold_m);
  planes.setMaximumCurvature(params_.plane_max_curvature);
  planes.setInputNormals(normals);
  planes.setInputCloud(cloud);
  auto refinement =
      pcl::make_shared<pcl::PlaneRefinementComparator<pcl::PointXYZ, pcl::Normal, pcl::Label>>();
  refinement->setDistanceThreshold(
      static_cast<float>(params_.plane_distance_threshold_m * params_.plane_refine_factor), false);
  planes.setRefinementComparator(refinement);
  std::vector<pcl::PlanarRegion<pcl::PointXYZ>,
              Eigen::aligned_allocator<pcl::PlanarRegion<pcl::PointXYZ>>>
      regions;
  std::vector<pcl::ModelCoefficients> coefficients;
  std::vector<pcl::PointIndices> inliers;
  auto plane_labels = pcl::make_shared<pcl::PointCloud<pcl::Label>>();
  std::vector<pcl::PointIndices> label_indices;
  std::vector<pcl::PointIndices> boundaries;
  planes.segmentAndRefine(regions, coefficients, inliers, plane_labels, label_indices, boundaries);
  std::vector<bool> on_plane(cloud->size(), false);
  for (const pcl::PointIndices& plane : inliers) {
    result.plane_inliers.push_back(static_cast<int>(plane.indices.size()));
    for (const int index : plane.indices) {
      on_plane[static_cast<std::size_t>(index)] = true;
    }
  }
  std::sort(result.plane_inliers.rbegin(), result.plane_inliers.rend());
  result.stage_ms.emplace_back("planes", msSince(start));

  start = Clock::now();
  // The candidates (valid, on no plane, inside the workspace) in an organized cloud of their
  // own, everything else NaN: PCL's connected components visit only finite points, so the
  // plane and background pixels cost nothing and cannot join a cluster.
  auto candidates = pcl::make_shared<Cloud>(*cloud);
  std::size_t candidate_count = 0;
  for (std::size_t i = 0; i < candidates->size(); ++i) {
    pcl::PointXYZ& p = (*candidates)[i];
    if (std::isfinite(p.z) && !on_plane[i] &&
        inWorkspace(params_.workspace, frame, p.getVector3fMap().cast<double>())) {
      ++candidate_count;
    } else {
      p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
    }
  }
  auto comparator = pcl::make_shared<pcl::EuclideanClusterComparator<pcl::PointXYZ, pcl::Label>>();
  comparator->setInputCloud(candidates);
  comparator->setDistanceThreshold(static_cast<float>(params_.cluster_tolerance_m), false);
  pcl::OrganizedConnectedComponentSegmentation<pcl::PointXYZ, pcl::Label> components(comparator);
  components.setInputCloud(candidates);
  pcl::PointCloud<pcl::Label> component_labels;
  std::vector<pcl::PointIndices> clusters;
  if (candidate_count > 0) {
    components.segment(component_labels, clusters);
  }
  std::vector<std::vector<int>> lists;
  for (pcl::PointIndices& cluster : clusters) {
    if (!cluster.indices.empty() && !liesInPlane(*cloud, cluster.indices, coefficients)) {
      for (int& index : cluster.indices) {  // window → frame pixel index
        index = (window.y + index / width) * frame.points.cols + window.x + index % width;
      }
      lists.push_back(std::move(cluster.indices));
    }
  }
  const auto min_points =
      static_cast<std::size_t>(std::max(1.0, std::round(params_.cluster_min_points * scale)));
  result.segments = segmentsFromPixelLists(lists, frame.points.cols, frame.points.rows, min_points);
  result.stage_ms.emplace_back("clusters", msSince(start));
  if (result.plane_inliers.empty()) {
    result.warning = "no plane found: objects are clustered without a supporting surface";
  } else if (candidate_count == 0) {
    result.warning = "every valid point is on a plane or outside the workspace";
  }
  return result;
}

}  // namespace anchorlab::cloud
