#pragma once

#include <opencv2/core/types.hpp>
#include <pcl/ModelCoefficients.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <anchorlab/cloud/segment_support.hpp>
#include <anchorlab/perception/segmentation_params.hpp>
#include <anchorlab/perception/segmenter.hpp>

namespace anchorlab::cloud {

/// The paper's segmentation on an organized cloud (DESIGN.md §1.1), all PCL organized
/// algorithms working on the image grid: integral-image normals (average 3-D gradient),
/// organized multi-plane segmentation with refinement, then organized connected components with
/// a Euclidean comparator over the valid points that are on no plane and inside the workspace.
/// Normals and planes may run on every `plane_decimation`-th pixel (planes are large; objects
/// are clustered at full resolution). Stateless: one instance may segment on several threads.
class OrganizedSegmenter : public perception::Segmenter {
 public:
  using Params = perception::SegmentationParams;

  OrganizedSegmenter();
  explicit OrganizedSegmenter(Params params);

  perception::SegmentationResult segment(const sensing::RgbdFrame& frame) const override;
  /// With a support plane, no normals or planes per frame: the points inside the support's
  /// prism (above the table, within its hull and reach) are clustered directly. Without one
  /// (the distance bound alone), the full segmentation, keeping only points within reach.
  perception::SegmentationResult segmentWithin(
      const sensing::RgbdFrame& frame, const perception::SupportSurface& support) const override;
  std::string name() const override { return "organized"; }
  const Params& params() const { return params_; }

 private:
  perception::SegmentationResult run(const sensing::RgbdFrame& frame,
                                     const perception::SupportSurface* support) const;
  perception::SegmentationResult segmentAboveSupport(
      const sensing::RgbdFrame& frame, const perception::SupportSurface& support) const;
  // Per pixel of `cloud`: inlier of a plane? Fills the plane models.
  std::vector<bool> findPlanes(const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud,
                               const pcl::PointCloud<pcl::Normal>::Ptr& normals, double count_scale,
                               std::vector<pcl::ModelCoefficients>& planes) const;
  // Per full-resolution point: on a plane? Fills each plane's full-resolution inlier count,
  // largest first.
  std::vector<bool> planeMembership(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                    const std::vector<bool>& coarse_on_plane,
                                    std::uint32_t coarse_width,
                                    const std::vector<pcl::ModelCoefficients>& planes,
                                    std::vector<int>& inlier_counts) const;
  std::vector<perception::Segment> clusterCandidates(const sensing::RgbdFrame& frame,
                                                     const cv::Rect& window,
                                                     const pcl::PointCloud<pcl::PointXYZ>& cloud,
                                                     const std::vector<bool>& on_plane,
                                                     std::size_t min_points,
                                                     const perception::SupportSurface* support) const;
  // Connected components of the finite points of `candidates` (the window's organized cloud),
  // fragments joined, as segments of the frame.
  std::vector<perception::Segment> components(const sensing::RgbdFrame& frame,
                                              const cv::Rect& window,
                                              const pcl::PointCloud<pcl::PointXYZ>::Ptr& candidates,
                                              std::size_t min_points, bool join_enclosed) const;
  void joinFragments(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                     std::vector<std::vector<int>>& clusters, std::size_t max_fragment,
                     bool join_enclosed) const;

  Params params_;
};

}  // namespace anchorlab::cloud
