#include <pcl/features/integral_image_normal.h>

#include <anchorlab/cloud/surface_normals.hpp>

namespace anchorlab::cloud {

pcl::PointCloud<pcl::Normal>::Ptr estimateNormals(
    const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud,
    const perception::SegmentationParams& params) {
  auto normals = pcl::make_shared<pcl::PointCloud<pcl::Normal>>();
  pcl::IntegralImageNormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
  estimation.setNormalEstimationMethod(estimation.AVERAGE_3D_GRADIENT);
  estimation.setMaxDepthChangeFactor(params.normal_max_depth_change_factor);
  estimation.setNormalSmoothingSize(params.normal_smoothing_size);
  estimation.setInputCloud(cloud);
  estimation.compute(*normals);
  return normals;
}

}  // namespace anchorlab::cloud
