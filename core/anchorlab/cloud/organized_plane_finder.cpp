#include <algorithm>
#include <cmath>

#include <pcl/segmentation/organized_multi_plane_segmentation.h>

#include <anchorlab/cloud/organized_plane_finder.hpp>
#include <anchorlab/cloud/segment_support.hpp>
#include <anchorlab/cloud/surface_normals.hpp>

namespace anchorlab::cloud {

int planeSearchStep(int width, int height, int requested) {
  if (requested > 0) {
    return requested;
  }
  const double pixels = static_cast<double>(width) * height;
  return std::max(1, static_cast<int>(std::lround(std::sqrt(pixels / 34000.0))));
}

std::vector<perception::PlaneCandidate> OrganizedPlaneFinder::planes(
    const sensing::RgbdFrame& frame, const perception::SupportParams& support) const {
  requireOrganizedFrame(frame, "plane search");
  const int step = planeSearchStep(frame.points.cols, frame.points.rows, support.decimation);
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;
  auto cloud = pcl::make_shared<Cloud>(static_cast<std::uint32_t>((frame.points.cols + step - 1) / step),
                                       static_cast<std::uint32_t>((frame.points.rows + step - 1) / step));
  std::size_t valid = 0;
  const float reach = static_cast<float>(support.max_distance_m);
  for (std::uint32_t v = 0; v < cloud->height; ++v) {
    const cv::Vec3f* row = frame.points.ptr<cv::Vec3f>(static_cast<int>(v) * step);
    for (std::uint32_t u = 0; u < cloud->width; ++u) {
      const cv::Vec3f& q = row[u * static_cast<std::uint32_t>(step)];
      pcl::PointXYZ& p = cloud->at(u, v);
      // Beyond reach nothing is an object, so no plane there is a support either; leaving those
      // points out also keeps the far floor's noise from bending the near table's normals.
      const bool keep = std::isfinite(q[2]) && q[0] * q[0] + q[1] * q[1] + q[2] * q[2] <= reach * reach;
      p.x = keep ? q[0] : std::numeric_limits<float>::quiet_NaN();
      p.y = keep ? q[1] : std::numeric_limits<float>::quiet_NaN();
      p.z = keep ? q[2] : std::numeric_limits<float>::quiet_NaN();
      valid += keep ? 1 : 0;
    }
  }
  cloud->is_dense = false;
  if (valid < 50) {
    return {};
  }
  const pcl::PointCloud<pcl::Normal>::Ptr normals = estimateNormals(cloud, params_);

  pcl::OrganizedMultiPlaneSegmentation<pcl::PointXYZ, pcl::Normal, pcl::Label> segmentation;
  // Few inliers suffice on the coarse grid: what makes a support is its area, which
  // perception::chooseSupport checks.
  segmentation.setMinInliers(50);
  segmentation.setAngularThreshold(support.angular_threshold_deg * M_PI / 180.0);
  segmentation.setDistanceThreshold(params_.plane_distance_threshold_m);
  segmentation.setMaximumCurvature(params_.plane_max_curvature);
  segmentation.setInputNormals(normals);
  segmentation.setInputCloud(cloud);
  std::vector<pcl::ModelCoefficients> models;
  std::vector<pcl::PointIndices> inliers;
  std::vector<Eigen::Vector4f, Eigen::aligned_allocator<Eigen::Vector4f>> centroids;
  std::vector<Eigen::Matrix3f, Eigen::aligned_allocator<Eigen::Matrix3f>> covariances;
  pcl::PointCloud<pcl::Label> labels;
  std::vector<pcl::PointIndices> label_indices;
  // segment() only: the contour tracing of segmentAndRefine can run away on some label images
  // (see OrganizedSegmenter::findPlanes).
  segmentation.segment(models, inliers, centroids, covariances, labels, label_indices);

  const auto [up, tilt] = perception::upOf(frame, support);
  const double min_cos = std::cos(tilt * M_PI / 180.0);
  std::vector<perception::PlaneCandidate> planes;
  for (std::size_t k = 0; k < models.size(); ++k) {
    const std::vector<float>& c = models[k].values;
    if (c.size() < 4) {
      continue;
    }
    perception::PlaneCandidate plane;
    plane.normal = Eigen::Vector3d(c[0], c[1], c[2]);
    plane.offset = c[3];
    const double norm = plane.normal.norm();
    if (!(norm > 0.0)) {
      continue;
    }
    plane.normal /= norm;
    plane.offset /= norm;
    if (plane.offset < 0.0) {  // face the camera
      plane.normal = -plane.normal;
      plane.offset = -plane.offset;
    }
    if (plane.normal.dot(up) >= min_cos) {
      // A support's inliers are every point near its model, not only the region the
      // segmentation grew: sensor noise splits a table into several regions of similar
      // normals, and the prism is the hull of the whole surface.
      const Eigen::Vector3f normal = plane.normal.cast<float>();
      const auto offset = static_cast<float>(plane.offset);
      const auto near = static_cast<float>(params_.plane_distance_threshold_m);
      for (const pcl::PointXYZ& p : cloud->points) {
        if (std::isfinite(p.z) && std::fabs(normal.dot(p.getVector3fMap()) + offset) < near) {
          plane.inliers.push_back(p.getVector3fMap().cast<double>());
        }
      }
    } else {  // a wall, a box's face: its own region
      for (const int index : inliers[k].indices) {
        plane.inliers.push_back(
            (*cloud)[static_cast<std::size_t>(index)].getVector3fMap().cast<double>());
      }
    }
    planes.push_back(std::move(plane));
  }
  return planes;
}

}  // namespace anchorlab::cloud
