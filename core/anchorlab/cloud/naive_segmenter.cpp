#include <chrono>
#include <cmath>
#include <cstdlib>

#include <pcl/filters/extract_indices.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <anchorlab/cloud/naive_segmenter.hpp>
#include <anchorlab/common/stopwatch.hpp>

namespace anchorlab::cloud {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Clock = std::chrono::steady_clock;

}  // namespace

NaiveSegmenter::Params NaiveSegmenter::Params::like(
    const perception::SegmentationParams& organized) {
  Params params;
  params.workspace = organized.workspace;
  params.plane_distance_m = organized.plane_distance_threshold_m;
  params.cluster_tolerance_m = organized.cluster_tolerance_m;
  return params;
}

NaiveSegmenter::NaiveSegmenter() : NaiveSegmenter(Params{}) {}
NaiveSegmenter::NaiveSegmenter(Params params) : params_(std::move(params)) {}

perception::SegmentationResult NaiveSegmenter::segment(const sensing::RgbdFrame& frame) const {
  requireOrganizedFrame(frame, "voxel / RANSAC / k-d tree segmentation");
  perception::SegmentationResult result;
  const int width = frame.points.cols;

  Clock::time_point start = Clock::now();
  auto cloud = pcl::make_shared<Cloud>();
  std::vector<int> pixel_of_point;
  for (int v = 0; v < frame.points.rows; ++v) {
    const cv::Vec3f* row = frame.points.ptr<cv::Vec3f>(v);
    for (int u = 0; u < width; ++u) {
      const Eigen::Vector3d p(row[u][0], row[u][1], row[u][2]);
      if (std::isfinite(p.z()) && inWorkspace(params_.workspace, frame, p)) {
        cloud->push_back(pcl::PointXYZ(row[u][0], row[u][1], row[u][2]));
        pixel_of_point.push_back(v * width + u);
      }
    }
  }
  result.stage_ms.emplace_back("cloud", msSince(start));
  if (cloud->empty()) {
    result.warning = "no valid 3-D point inside the workspace";
    return result;
  }

  start = Clock::now();
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setInputCloud(cloud);
  const auto leaf = static_cast<float>(params_.leaf_size_m);
  grid.setLeafSize(leaf, leaf, leaf);
  grid.setSaveLeafLayout(true);  // to map every input point back to its voxel
  auto voxels = pcl::make_shared<Cloud>();
  grid.filter(*voxels);
  result.stage_ms.emplace_back("voxels", msSince(start));

  start = Clock::now();
  // Plane removal works on voxel indices so a voxel's cluster can be found afterwards.
  auto remaining = pcl::make_shared<pcl::Indices>(voxels->size());
  for (std::size_t i = 0; i < voxels->size(); ++i) {
    (*remaining)[i] = static_cast<int>(i);
  }
  std::srand(params_.seed);  // PCL's RANSAC samples with std::rand
  pcl::SACSegmentation<pcl::PointXYZ> ransac;
  ransac.setModelType(pcl::SACMODEL_PLANE);
  ransac.setMethodType(pcl::SAC_RANSAC);
  ransac.setDistanceThreshold(params_.plane_distance_m);
  ransac.setMaxIterations(params_.ransac_iterations);
  ransac.setOptimizeCoefficients(true);
  ransac.setInputCloud(voxels);
  for (int plane = 0; plane < params_.max_planes && remaining->size() > 3; ++plane) {
    pcl::PointIndices inliers;
    pcl::ModelCoefficients coefficients;
    ransac.setIndices(remaining);
    ransac.segment(inliers, coefficients);
    if (static_cast<double>(inliers.indices.size()) <
        params_.plane_min_fraction * static_cast<double>(remaining->size())) {
      break;
    }
    result.plane_inliers.push_back(static_cast<int>(inliers.indices.size()));
    std::vector<bool> is_inlier(voxels->size(), false);
    for (const int index : inliers.indices) {
      is_inlier[static_cast<std::size_t>(index)] = true;
    }
    auto rest = pcl::make_shared<pcl::Indices>();
    for (const int index : *remaining) {
      if (!is_inlier[static_cast<std::size_t>(index)]) {
        rest->push_back(index);
      }
    }
    remaining = rest;
  }
  result.stage_ms.emplace_back("planes", msSince(start));

  start = Clock::now();
  std::vector<pcl::PointIndices> clusters;
  if (!remaining->empty()) {
    auto tree = pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
    tree->setInputCloud(voxels, remaining);
    pcl::EuclideanClusterExtraction<pcl::PointXYZ> extraction;
    extraction.setClusterTolerance(params_.cluster_tolerance_m);
    extraction.setMinClusterSize(static_cast<pcl::uindex_t>(params_.cluster_min_voxels));
    extraction.setSearchMethod(tree);
    extraction.setInputCloud(voxels);
    extraction.setIndices(remaining);
    extraction.extract(clusters);
  }
  std::vector<int> cluster_of_voxel(voxels->size(), -1);
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    for (const int index : clusters[c].indices) {
      cluster_of_voxel[static_cast<std::size_t>(index)] = static_cast<int>(c);
    }
  }
  std::vector<std::vector<int>> lists(clusters.size());
  for (std::size_t i = 0; i < cloud->size(); ++i) {
    const int voxel = grid.getCentroidIndex((*cloud)[i]);
    if (voxel >= 0 && cluster_of_voxel[static_cast<std::size_t>(voxel)] >= 0) {
      lists[static_cast<std::size_t>(cluster_of_voxel[static_cast<std::size_t>(voxel)])].push_back(
          pixel_of_point[i]);
    }
  }
  result.segments = segmentsFromPixelLists(lists, width, frame.points.rows, 1);
  result.stage_ms.emplace_back("clusters", msSince(start));
  if (result.plane_inliers.empty()) {
    result.warning = "no plane found: objects are clustered without a supporting surface";
  }
  return result;
}

}  // namespace anchorlab::cloud
