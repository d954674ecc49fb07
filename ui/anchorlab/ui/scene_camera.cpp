#include <cmath>

#include <vtkCamera.h>

#include <anchorlab/ui/scene_camera.hpp>

namespace anchorlab::ui {

namespace {

/// From the sensor's direction, the camera starts this fraction of the sensor's distance from
/// the centre: near enough to tell boxes apart, far enough to see the table.
constexpr double kSensorDistanceFraction = 0.6;
/// The default viewpoint relative to the centre (in front, above; z up), metres: about where
/// the simulator's camera stands.
constexpr double kDefaultEyeOffset_m[3] = {0.0, -0.9, 0.6};
constexpr double kDefaultViewAngleDeg = 40.0;
constexpr double kDegreesPerRadian = 57.29577951308232;

}  // namespace

Eigen::Vector3d sceneCentre(const pipeline::Snapshot* snapshot) {
  if (!snapshot) {
    return Eigen::Vector3d::Zero();
  }
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
  for (const pipeline::AnchorSummary& anchor : snapshot->anchors) {
    if (anchor.state != anchoring::AnchorState::kLost) {
      sum += anchor.position_m;
      ++count;
    }
  }
  if (count > 0) {
    return sum / count;
  }
  if (snapshot->view && !snapshot->view->table_xy.empty()) {
    Eigen::Vector2d xy_sum = Eigen::Vector2d::Zero();
    for (const Eigen::Vector2d& xy : snapshot->view->table_xy) {
      xy_sum += xy;
    }
    xy_sum /= static_cast<double>(snapshot->view->table_xy.size());
    return {xy_sum.x(), xy_sum.y(), 0.0};
  }
  return Eigen::Vector3d::Zero();
}

void placeCamera(vtkCamera& camera, const pipeline::Snapshot* snapshot) {
  const Eigen::Vector3d centre = sceneCentre(snapshot);
  camera.SetFocalPoint(centre.x(), centre.y(), centre.z());
  if (snapshot && snapshot->view) {
    // Look from where the sensor looks, so the 3-D view starts as the camera image does, only
    // nearer the anchors.
    const pipeline::FrameView& view = *snapshot->view;
    const Eigen::Vector3d sensor = view.camera_to_target.translation();
    const Eigen::Vector3d up = -view.camera_to_target.linear().col(1);  // optical y is down
    const Eigen::Vector3d eye = centre + (sensor - centre) * kSensorDistanceFraction;
    camera.SetPosition(eye.x(), eye.y(), eye.z());
    camera.SetViewUp(up.x(), up.y(), up.z());
    // VTK's view angle is the vertical field of view, as the lens gives it.
    const bool known_lens = view.intrinsics.fy > 0.0 && view.intrinsics.height > 0;
    const double half_angle_rad = std::atan(view.intrinsics.height / 2.0 / view.intrinsics.fy);
    camera.SetViewAngle(known_lens ? 2.0 * half_angle_rad * kDegreesPerRadian
                                   : kDefaultViewAngleDeg);
  } else {
    camera.SetPosition(centre.x() + kDefaultEyeOffset_m[0], centre.y() + kDefaultEyeOffset_m[1],
                       centre.z() + kDefaultEyeOffset_m[2]);
    camera.SetViewUp(0.0, 0.0, 1.0);
    camera.SetViewAngle(kDefaultViewAngleDeg);
  }
  camera.OrthogonalizeViewUp();
}

}  // namespace anchorlab::ui
