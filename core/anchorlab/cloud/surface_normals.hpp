#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <anchorlab/perception/segmentation_params.hpp>

namespace anchorlab::cloud {

/// The normals of an organized cloud as segmentation and the support search use them: PCL's
/// integral-image normal estimation (average 3-D gradient) with `params`' depth-change factor
/// and smoothing size. One translation unit instantiates the template for both.
pcl::PointCloud<pcl::Normal>::Ptr estimateNormals(
    const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud,
    const perception::SegmentationParams& params);

}  // namespace anchorlab::cloud
