#pragma once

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
class OrganizedSegmenter : public perception::Segmenter {
 public:
  using Params = perception::SegmentationParams;

  OrganizedSegmenter();
  explicit OrganizedSegmenter(Params params);

  perception::SegmentationResult segment(const sensing::RgbdFrame& frame) const override;
  std::string name() const override { return "organized"; }
  const Params& params() const { return params_; }

 private:
  bool liesInPlane(const pcl::PointCloud<pcl::PointXYZ>& cloud, const std::vector<int>& indices,
                   const std::vector<pcl::ModelCoefficients>& planes) const;

  Params params_;
};

}  // namespace anchorlab::cloud
