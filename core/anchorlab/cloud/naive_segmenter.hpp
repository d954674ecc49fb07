#pragma once

#include <anchorlab/cloud/segment_support.hpp>
#include <anchorlab/perception/segmentation_params.hpp>
#include <anchorlab/perception/segmenter.hpp>

namespace anchorlab::cloud {

/// The pipeline most PCL users write first, kept to measure the organized one against: the
/// valid points inside the workspace as an unorganized cloud, a voxel grid, RANSAC planes
/// removed one after another, then EuclideanClusterExtraction over a k-d tree. Each pixel takes
/// the cluster of its voxel, so its masks compare with the organized pipeline's.
class NaiveSegmenter : public perception::Segmenter {
 public:
  struct Params {
    /// Voxel grid leaf, metres.
    double leaf_size_m = 0.005;
    /// RANSAC: inlier distance to the plane, metres (the organized pipeline's plane threshold).
    double plane_distance_m = 0.016;
    /// RANSAC iterations per plane.
    int ransac_iterations = 200;
    /// At most this many planes are removed…
    int max_planes = 1;
    /// …each holding at least this fraction of the voxels left.
    double plane_min_fraction = 0.15;
    /// EuclideanClusterExtraction tolerance, metres.
    double cluster_tolerance_m = 0.01;
    /// A cluster needs at least this many voxels.
    int cluster_min_voxels = 20;
    /// Seed of RANSAC's sampling, so runs repeat.
    unsigned seed = 1;
    Workspace workspace;

    /// The organized pipeline's workspace, plane distance and cluster tolerance, so the two
    /// are compared on equal terms.
    static Params like(const perception::SegmentationParams& organized);
  };

  NaiveSegmenter();
  explicit NaiveSegmenter(Params params);

  perception::SegmentationResult segment(const sensing::RgbdFrame& frame) const override;
  std::string name() const override { return "voxel-ransac-kdtree"; }

 private:
  Params params_;
};

}  // namespace anchorlab::cloud
