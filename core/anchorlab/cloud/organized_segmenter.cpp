#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>

#include <pcl/segmentation/euclidean_cluster_comparator.h>
#include <pcl/segmentation/organized_connected_component_segmentation.h>
#include <pcl/segmentation/organized_multi_plane_segmentation.h>
#include <pcl/segmentation/plane_refinement_comparator.h>

#include <anchorlab/cloud/organized_segmenter.hpp>
#include <anchorlab/cloud/surface_normals.hpp>
#include <anchorlab/common/stopwatch.hpp>

namespace anchorlab::cloud {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Clock = std::chrono::steady_clock;

// An enclosed cluster joins a cluster of at least this many times its points.
constexpr std::size_t kEnclosedRatio = 6;

double planeDistance(const pcl::ModelCoefficients& plane, const pcl::PointXYZ& p) {
  const std::vector<float>& c = plane.values;
  return std::fabs(c[0] * p.x + c[1] * p.y + c[2] * p.z + c[3]);
}

// Every `step`-th pixel of every `step`-th row: the organized cloud the plane stage sees.
Cloud::Ptr decimate(const Cloud& cloud, int step) {
  const auto width = static_cast<std::uint32_t>((cloud.width + step - 1) / step);
  const auto height = static_cast<std::uint32_t>((cloud.height + step - 1) / step);
  auto coarse = pcl::make_shared<Cloud>(width, height);
  for (std::uint32_t v = 0; v < height; ++v) {
    for (std::uint32_t u = 0; u < width; ++u) {
      coarse->at(u, v) = cloud.at(u * step, v * step);
    }
  }
  coarse->is_dense = false;
  return coarse;
}

// The support as this frame sees it, z = a·x + b·y + c in the support frame: a least-squares
// plane through a sample of the points near the support (twice, the second time closer). A
// camera shaken by a few millimetres or tenths of a degree moves the far table by a centimetre,
// so cutting at the stored plane would leave strips of it above the cut; heights are measured
// from this plane instead, while positions stay in the support's frame and do not jitter.
// (0, 0, 0) when too few points are near.
Eigen::Vector3f localSupportPlane(const sensing::RgbdFrame& frame, const cv::Rect& window,
                                  const perception::SupportSurface& support) {
  constexpr int kStep = 4;
  constexpr std::size_t kMinPoints = 50;
  const Eigen::Matrix3f rotation = support.optical_to_support.linear().cast<float>();
  const Eigen::Vector3f translation = support.optical_to_support.translation().cast<float>();
  std::vector<Eigen::Vector3f> near;
  for (int v = 0; v < window.height; v += kStep) {
    const cv::Vec3f* row = frame.points.ptr<cv::Vec3f>(window.y + v) + window.x;
    for (int u = 0; u < window.width; u += kStep) {
      const Eigen::Vector3f q(row[u][0], row[u][1], row[u][2]);
      if (!std::isfinite(q.z())) {
        continue;
      }
      const Eigen::Vector3f s = rotation * q + translation;
      if (std::fabs(s.z()) < 0.03f && support.insideHull(s.x(), s.y())) {
        near.push_back(s);
      }
    }
  }
  Eigen::Vector3f plane = Eigen::Vector3f::Zero();
  for (const float band : {0.03f, 0.01f}) {
    Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
    Eigen::Vector3d right = Eigen::Vector3d::Zero();
    std::size_t count = 0;
    for (const Eigen::Vector3f& s : near) {
      if (std::fabs(s.z() - plane.dot(Eigen::Vector3f(s.x(), s.y(), 1.0f))) >= band) {
        continue;
      }
      const Eigen::Vector3d a(s.x(), s.y(), 1.0);
      normal += a * a.transpose();
      right += a * s.z();
      ++count;
    }
    if (count < kMinPoints) {
      return Eigen::Vector3f::Zero();
    }
    plane = normal.ldlt().solve(right).cast<float>();
  }
  return plane.allFinite() ? plane : Eigen::Vector3f::Zero();
}

// The image rectangle of the valid points within sqrt(`reach2`) of the camera (empty: none).
cv::Rect reachWindow(const sensing::RgbdFrame& frame, float reach2) {
  // NaN compares false: invalid points are never within reach.
  return windowOf(frame, [reach2](const cv::Vec3f& p) { return p.dot(p) <= reach2; });
}

}  // namespace

OrganizedSegmenter::OrganizedSegmenter() : OrganizedSegmenter(Params{}) {}
OrganizedSegmenter::OrganizedSegmenter(Params params) : params_(std::move(params)) {}

perception::SegmentationResult OrganizedSegmenter::segment(const sensing::RgbdFrame& frame) const {
  return run(frame, nullptr);
}

perception::SegmentationResult OrganizedSegmenter::segmentWithin(
    const sensing::RgbdFrame& frame, const perception::SupportSurface& support) const {
  return support.hasPlane() ? segmentAboveSupport(frame, support) : run(frame, &support);
}

perception::SegmentationResult OrganizedSegmenter::segmentAboveSupport(
    const sensing::RgbdFrame& frame, const perception::SupportSurface& support) const {
  requireOrganizedFrame(frame, "organized segmentation");
  perception::SegmentationResult result;
  const Clock::time_point start = Clock::now();
  const cv::Rect window = workspaceWindow(params_.workspace, frame);
  const bool box_applies = frame.target_frame == params_.workspace.frame;
  auto candidates = pcl::make_shared<Cloud>(static_cast<std::uint32_t>(window.width),
                                            static_cast<std::uint32_t>(window.height));
  // The support frame's z row and the squared reach decide most points cheaply; only points in
  // the height band are tested against the hull.
  const Eigen::Matrix3f rotation = support.optical_to_support.linear().cast<float>();
  const Eigen::Vector3f translation = support.optical_to_support.translation().cast<float>();
  const float low = static_cast<float>(support.min_height_m);
  const float high = static_cast<float>(support.max_height_m);
  const float reach2 = static_cast<float>(support.max_distance_m * support.max_distance_m);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const bool has_other_planes = !support.other_planes.empty();
  const Eigen::Vector3f local = localSupportPlane(frame, window, support);
  std::size_t valid = 0;
  std::size_t inside = 0;
  for (int v = 0; v < window.height; ++v) {
    const cv::Vec3f* row = frame.points.ptr<cv::Vec3f>(window.y + v) + window.x;
    for (int u = 0; u < window.width; ++u) {
      pcl::PointXYZ& p = candidates->at(static_cast<std::uint32_t>(u), static_cast<std::uint32_t>(v));
      p.x = p.y = p.z = nan;
      const Eigen::Vector3f q(row[u][0], row[u][1], row[u][2]);
      if (!std::isfinite(q.z())) {
        continue;
      }
      ++valid;
      if (q.squaredNorm() > reach2) {
        continue;
      }
      const Eigen::Vector3f s = rotation * q + translation;
      const float height = s.z() - local.dot(Eigen::Vector3f(s.x(), s.y(), 1.0f));
      if (height < low || height > high || !support.insideHull(s.x(), s.y())) {
        continue;
      }
      const Eigen::Vector3d point = q.cast<double>();
      if ((has_other_planes && support.onOtherPlane(point)) ||
          (box_applies && !inWorkspace(params_.workspace, frame, point))) {
        continue;
      }
      p.x = q.x();
      p.y = q.y();
      p.z = q.z();
      ++inside;
    }
  }
  candidates->is_dense = false;
  result.stage_ms.emplace_back("prism", msSince(start));
  const Clock::time_point cluster_start = Clock::now();
  const double scale = params_.scale_counts ? countScale(frame) : 1.0;
  const auto min_points =
      static_cast<std::size_t>(std::max(1.0, std::round(params_.cluster_min_points * scale)));
  if (inside > 0) {
    result.segments = components(frame, window, candidates, min_points, true);
  }
  result.stage_ms.emplace_back("clusters", msSince(cluster_start));
  if (valid == 0) {
    result.warning = "the frame has no valid 3-D points";
  }
  return result;
}

perception::SegmentationResult OrganizedSegmenter::run(
    const sensing::RgbdFrame& frame, const perception::SupportSurface* support) const {
  requireOrganizedFrame(frame, "organized segmentation");
  perception::SegmentationResult result;
  const double scale = params_.scale_counts ? countScale(frame) : 1.0;

  Clock::time_point start = Clock::now();
  // Everything below works on the workspace's window of the image; indices are the window's.
  // Within a distance bound (a support search that found no plane), only the points within
  // reach count, and the window shrinks to them: the room beyond costs nothing.
  const float reach2 = support != nullptr ? static_cast<float>(support->max_distance_m *
                                                               support->max_distance_m)
                                          : std::numeric_limits<float>::infinity();
  const cv::Rect window = workspaceWindow(params_.workspace, frame) &
                          (support != nullptr ? reachWindow(frame, reach2) : cv::Rect(
                              0, 0, frame.points.cols, frame.points.rows));
  auto cloud = pcl::make_shared<Cloud>(static_cast<std::uint32_t>(window.width),
                                       static_cast<std::uint32_t>(window.height));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::size_t valid = 0;
  for (int v = 0; v < window.height; ++v) {
    const cv::Vec3f* row = frame.points.ptr<cv::Vec3f>(window.y + v) + window.x;
    for (int u = 0; u < window.width; ++u) {
      pcl::PointXYZ& p = cloud->at(u, v);
      const bool near = row[u].dot(row[u]) <= reach2;  // false for NaN
      p.x = near ? row[u][0] : nan;
      p.y = near ? row[u][1] : nan;
      p.z = near ? row[u][2] : nan;
      valid += std::isfinite(p.z) ? 1 : 0;
    }
  }
  cloud->is_dense = false;
  result.stage_ms.emplace_back("cloud", msSince(start));
  if (valid == 0) {
    result.warning = support != nullptr  ? "no valid 3-D point within reach"
                     : window.empty()    ? "no valid 3-D point inside the workspace"
                                         : "the frame has no valid 3-D points";
    return result;
  }

  const int step = std::max(1, params_.plane_decimation);
  const Cloud::Ptr coarse = step > 1 ? decimate(*cloud, step) : cloud;
  start = Clock::now();
  const pcl::PointCloud<pcl::Normal>::Ptr normals = estimateNormals(coarse, params_);
  result.stage_ms.emplace_back("normals", msSince(start));

  start = Clock::now();
  std::vector<pcl::ModelCoefficients> planes;
  const std::vector<bool> coarse_on_plane =
      findPlanes(coarse, normals, scale / (step * step), planes);
  const std::vector<bool> on_plane =
      planeMembership(*cloud, coarse_on_plane, coarse->width, planes, result.plane_inliers);
  result.stage_ms.emplace_back("planes", msSince(start));

  start = Clock::now();
  const auto min_points =
      static_cast<std::size_t>(std::max(1.0, std::round(params_.cluster_min_points * scale)));
  result.segments = clusterCandidates(frame, window, *cloud, on_plane, min_points, support);
  result.stage_ms.emplace_back("clusters", msSince(start));
  if (result.plane_inliers.empty()) {
    result.warning = "no plane found: objects are clustered without a supporting surface";
  } else if (result.segments.empty() && valid > 0 &&
             std::all_of(on_plane.begin(), on_plane.end(), [](bool b) { return b; })) {
    result.warning = "every valid point is on a plane";
  }
  return result;
}

std::vector<bool> OrganizedSegmenter::findPlanes(
    const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud,
    const pcl::PointCloud<pcl::Normal>::Ptr& normals, double count_scale,
    std::vector<pcl::ModelCoefficients>& planes) const {
  pcl::OrganizedMultiPlaneSegmentation<pcl::PointXYZ, pcl::Normal, pcl::Label> segmentation;
  segmentation.setMinInliers(
      static_cast<unsigned>(std::max(1.0, params_.plane_min_inliers * count_scale)));
  segmentation.setAngularThreshold(params_.plane_angular_threshold_deg * M_PI / 180.0);
  segmentation.setDistanceThreshold(params_.plane_distance_threshold_m);
  segmentation.setMaximumCurvature(params_.plane_max_curvature);
  segmentation.setInputNormals(normals);
  segmentation.setInputCloud(cloud);
  auto refinement =
      pcl::make_shared<pcl::PlaneRefinementComparator<pcl::PointXYZ, pcl::Normal, pcl::Label>>();
  refinement->setDistanceThreshold(
      static_cast<float>(params_.plane_distance_threshold_m * params_.plane_refine_factor), false);
  segmentation.setRefinementComparator(refinement);
  std::vector<Eigen::Vector4f, Eigen::aligned_allocator<Eigen::Vector4f>> centroids;
  std::vector<Eigen::Matrix3f, Eigen::aligned_allocator<Eigen::Matrix3f>> covariances;
  std::vector<pcl::PointIndices> inliers;
  auto labels = pcl::make_shared<pcl::PointCloud<pcl::Label>>();
  std::vector<pcl::PointIndices> label_indices;
  // segmentAndRefine's segment and refine steps, without the contour it then traces around each
  // plane: nothing here uses the contour, and PCL 1.13's tracer
  // (OrganizedConnectedComponentSegmentation::findLabeledRegionBoundary) never ends on some
  // label images, growing its index list until memory runs out (a generated shell game,
  // seed 100004, reached 10.7 GB).
  segmentation.segment(planes, inliers, centroids, covariances, *labels, label_indices);
  segmentation.refine(planes, inliers, labels, label_indices);

  std::vector<bool> on_plane(cloud->size(), false);
  for (const pcl::PointIndices& plane : inliers) {
    for (const int index : plane.indices) {
      on_plane[static_cast<std::size_t>(index)] = true;
    }
  }
  return on_plane;
}

std::vector<bool> OrganizedSegmenter::planeMembership(
    const pcl::PointCloud<pcl::PointXYZ>& cloud, const std::vector<bool>& coarse_on_plane,
    std::uint32_t coarse_width, const std::vector<pcl::ModelCoefficients>& planes,
    std::vector<int>& inlier_counts) const {
  // A full-resolution point is on a plane when its coarse pixel is and it lies within the
  // plane distance of a plane model, or, anywhere, when it lies within the refinement distance
  // of one. PCL's refinement grows a plane only from its own region, which left table points
  // cut off behind an object's border (smoothing seams, flying pixels) to join the object.
  const int step = std::max(1, params_.plane_decimation);
  const double refine = params_.plane_distance_threshold_m * params_.plane_refine_factor;
  std::vector<bool> on_plane(cloud.size(), false);
  std::vector<int> counts(planes.size(), 0);
  for (std::uint32_t v = 0; v < cloud.height; ++v) {
    for (std::uint32_t u = 0; u < cloud.width; ++u) {
      const pcl::PointXYZ& p = cloud.at(u, v);
      if (!std::isfinite(p.z)) {
        continue;
      }
      const bool coarse = coarse_on_plane[(v / step) * coarse_width + u / step];
      const double limit = coarse ? params_.plane_distance_threshold_m : refine;
      for (std::size_t k = 0; k < planes.size(); ++k) {
        if (planeDistance(planes[k], p) < limit) {
          on_plane[v * cloud.width + u] = true;
          ++counts[k];  // the first plane that holds it
          break;
        }
      }
    }
  }
  inlier_counts = counts;
  std::sort(inlier_counts.rbegin(), inlier_counts.rend());
  return on_plane;
}

std::vector<perception::Segment> OrganizedSegmenter::clusterCandidates(
    const sensing::RgbdFrame& frame, const cv::Rect& window,
    const pcl::PointCloud<pcl::PointXYZ>& cloud, const std::vector<bool>& on_plane,
    std::size_t min_points, const perception::SupportSurface* support) const {
  // The candidates (valid, on no plane, inside the workspace) in an organized cloud of their
  // own, everything else NaN: PCL's connected components visit only finite points, so the
  // plane and background pixels cost nothing and cannot join a cluster.
  auto candidates = pcl::make_shared<Cloud>(cloud);
  std::size_t candidate_count = 0;
  for (std::size_t i = 0; i < candidates->size(); ++i) {
    pcl::PointXYZ& p = (*candidates)[i];
    if (std::isfinite(p.z) && !on_plane[i] &&
        inWorkspace(params_.workspace, frame, p.getVector3fMap().cast<double>()) &&
        (support == nullptr || support->contains(p.getVector3fMap().cast<double>()))) {
      ++candidate_count;
    } else {
      p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
    }
  }
  if (candidate_count == 0) {
    return {};
  }
  return components(frame, window, candidates, min_points, false);
}

std::vector<perception::Segment> OrganizedSegmenter::components(
    const sensing::RgbdFrame& frame, const cv::Rect& window,
    const pcl::PointCloud<pcl::PointXYZ>::Ptr& candidates, std::size_t min_points,
    bool join_enclosed) const {
  auto comparator = pcl::make_shared<pcl::EuclideanClusterComparator<pcl::PointXYZ, pcl::Label>>();
  comparator->setInputCloud(candidates);
  comparator->setDistanceThreshold(static_cast<float>(params_.cluster_tolerance_m), false);
  pcl::OrganizedConnectedComponentSegmentation<pcl::PointXYZ, pcl::Label> components(comparator);
  components.setInputCloud(candidates);
  pcl::PointCloud<pcl::Label> component_labels;
  std::vector<pcl::PointIndices> clusters;
  components.segment(component_labels, clusters);

  std::vector<std::vector<int>> kept;
  for (pcl::PointIndices& cluster : clusters) {
    if (cluster.indices.size() >= min_points) {
      kept.push_back(std::move(cluster.indices));
    }
  }
  const double scale = params_.scale_counts ? countScale(frame) : 1.0;
  joinFragments(*candidates, kept,
                static_cast<std::size_t>(std::round(params_.fragment_max_points * scale)),
                join_enclosed);
  const auto width = static_cast<int>(candidates->width);
  std::vector<std::vector<int>> lists;
  for (std::vector<int>& cluster : kept) {
    for (int& index : cluster) {  // window → frame pixel index
      index = (window.y + index / width) * frame.points.cols + window.x + index % width;
    }
    lists.push_back(std::move(cluster));
  }
  return segmentsFromPixelLists(lists, frame.points.cols, frame.points.rows, min_points);
}

void OrganizedSegmenter::joinFragments(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                       std::vector<std::vector<int>>& clusters,
                                       std::size_t max_fragment, bool join_enclosed) const {
  // A small cluster close to a larger one is a piece of it (a thumb cut off from its palm by
  // the hand's hollow, a handle behind its rim): joined, it does not become an object of its
  // own. Closeness is the gap between the clusters' 3-D boxes. With `join_enclosed`, a cluster
  // of any size whose 3-D box lies inside a much larger cluster's box is a piece of it too (a
  // bottle's handle, cut from its body by the opening behind it).
  if (params_.fragment_join_m <= 0.0 || clusters.size() < 2) {
    return;
  }
  std::vector<Eigen::AlignedBox3f> boxes;
  for (const std::vector<int>& cluster : clusters) {
    Eigen::AlignedBox3f box;
    for (const int index : cluster) {
      box.extend(cloud[static_cast<std::size_t>(index)].getVector3fMap());
    }
    boxes.push_back(box);
  }
  std::vector<std::size_t> order(clusters.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return clusters[a].size() < clusters[b].size(); });
  const auto margin = Eigen::Vector3f::Constant(static_cast<float>(params_.fragment_join_m));
  for (const std::size_t small : order) {
    const std::size_t points = clusters[small].size();
    if (points == 0 || (points > max_fragment && !join_enclosed)) {
      continue;
    }
    std::size_t best = small;
    float best_gap = static_cast<float>(params_.fragment_join_m);
    for (std::size_t other = 0; other < clusters.size(); ++other) {
      if (other == small || clusters[other].size() <= points) {
        continue;
      }
      const Eigen::Vector3f gap = (boxes[small].min() - boxes[other].max())
                                      .cwiseMax(boxes[other].min() - boxes[small].max())
                                      .cwiseMax(Eigen::Vector3f::Zero());
      const bool enclosed =
          join_enclosed && points * kEnclosedRatio <= clusters[other].size() &&
          Eigen::AlignedBox3f(boxes[other].min() - margin, boxes[other].max() + margin)
              .contains(boxes[small]);
      if ((points <= max_fragment || enclosed) && gap.norm() < best_gap) {
        best_gap = gap.norm();
        best = other;
      }
    }
    if (best != small) {
      clusters[best].insert(clusters[best].end(), clusters[small].begin(), clusters[small].end());
      boxes[best].extend(boxes[small]);
      clusters[small].clear();
    }
  }
  clusters.erase(std::remove_if(clusters.begin(), clusters.end(),
                                [](const std::vector<int>& c) { return c.empty(); }),
                 clusters.end());
}

}  // namespace anchorlab::cloud
