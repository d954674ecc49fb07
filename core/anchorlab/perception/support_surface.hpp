#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace anchorlab::perception {

/// How the workspace is found from the data (README "The workspace"). Distances in metres.
struct SupportParams {
  /// "auto": find the support on frames the configured workspace box does not apply to (a
  /// camera without pose); "always": on every frame, inside the box too; "never": only the box.
  std::string mode = "auto";
  /// A support is a plane whose normal is within this of "up": the target frame's z when the
  /// frame has a pose…
  double max_tilt_deg = 15.0;
  /// …else the camera's up (−y of the optical frame), so a camera pitched down by up to this
  /// much still finds its table.
  double max_camera_pitch_deg = 60.0;
  /// A support's inliers span at least this area (convex hull), m²: a table top, not the face
  /// of a box.
  double min_area_m2 = 0.1;
  /// Nothing farther than this from the camera becomes an object, support or not: a Kinect's
  /// depth noise grows with the square of the distance (about 1 cm at 1.5 m), and the room
  /// beyond a tabletop is not the workspace.
  double max_distance_m = 1.5;
  /// Objects are the points between these heights above the support; points lower are the
  /// support itself.
  double min_height_m = 0.015;
  double max_height_m = 0.6;
  /// The support's hull is grown by this margin, so an object on the table's edge is whole
  /// (the simulator's cups at the reach's edge needed 5 cm; 2 cm cut 127 of 208 699 points).
  double hull_margin_m = 0.05;
  /// Seconds of stream time between re-estimates of a found support (never per frame).
  double reestimate_s = 5.0;
  /// A re-estimate that differs by more than these (normal angle, offset along the normal) is a
  /// moved camera; after `moved_confirmations` such in a row the support is replaced. Smaller
  /// differences keep the support exactly, so positions do not jitter.
  double moved_angle_deg = 3.0;
  double moved_offset_m = 0.02;
  int moved_confirmations = 2;
  /// The plane search runs on every n-th pixel of every n-th row; 0 picks n so that about
  /// 34 000 pixels are searched (3 for 640 × 480 and 512 × 424, 4 for 960 × 540)…
  int decimation = 0;
  /// …and joins neighbouring normals within this angle, degrees: looser than the per-frame
  /// segmentation's, since a support may be far (depth noise) and is found only now and then.
  double angular_threshold_deg = 4.0;
};

/// A plane found in a frame, a candidate support: its model and inliers in the optical frame.
struct PlaneCandidate {
  /// n · p + d = 0 with |n| = 1, n pointing to the camera's side (d > 0).
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0.0;
  /// Inlier points (of the decimated search), optical frame, metres.
  std::vector<Eigen::Vector3d> inliers;
};

/// The surface objects stand on, and the prism above it where objects may be (as PCL's
/// ExtractPolygonalPrismData bounds it): its inliers' convex hull, grown by a margin, between
/// two heights. Also a gravity-aligned frame with the support at z = 0.
struct SupportSurface {
  /// Optical frame → support frame: z up along the plane normal, the plane at z = 0, the origin
  /// under the hull's centroid, x along the camera's right.
  Eigen::Isometry3d optical_to_support = Eigen::Isometry3d::Identity();
  /// The prism's base, support frame x–y, metres, counter-clockwise; empty: no plane was found
  /// and only the distance bound applies (the fallback).
  std::vector<Eigen::Vector2d> hull;
  double min_height_m = 0.015;
  double max_height_m = 0.6;
  /// The distance bound from the camera, metres.
  double max_distance_m = 1.5;
  /// Other large planes seen with it (walls at the table's edge), optical frame (n, d): points
  /// near them are not objects.
  std::vector<Eigen::Vector4d> other_planes;
  /// Points within this of an other plane are on it.
  double other_plane_distance_m = 0.015;
  /// Inliers of the plane search, and the hull's area, m².
  int inliers = 0;
  double area_m2 = 0.0;
  /// Stream time of the estimate in use, seconds.
  double estimated_at_s = 0.0;

  /// The grown hull rasterized (1 inside) on a grid of `cell_m` cells from `cells_origin`,
  /// `cells_x` per row, so the per-point test is a lookup.
  std::vector<unsigned char> hull_cells;
  Eigen::Vector2d cells_origin = Eigen::Vector2d::Zero();
  double cell_m = 0.01;
  int cells_x = 0;
  int cells_y = 0;

  /// Whether a plane was found (else only the distance bound holds).
  bool hasPlane() const { return !hull.empty(); }
  /// Whether the support-frame x–y point lies inside the grown hull (to the raster's cell).
  bool insideHull(double x, double y) const {
    const int i = static_cast<int>(std::floor((x - cells_origin.x()) / cell_m));
    const int j = static_cast<int>(std::floor((y - cells_origin.y()) / cell_m));
    return i >= 0 && j >= 0 && i < cells_x && j < cells_y &&
           hull_cells[static_cast<std::size_t>(j) * static_cast<std::size_t>(cells_x) +
                      static_cast<std::size_t>(i)] != 0;
  }
  /// Whether the optical-frame point `p` is on one of other_planes.
  bool onOtherPlane(const Eigen::Vector3d& p) const;
  /// Whether the optical-frame point `p` may be part of an object.
  bool contains(const Eigen::Vector3d& p) const;
  /// Height of `p` (optical frame) above the support.
  double height(const Eigen::Vector3d& p) const { return (optical_to_support * p).z(); }
  /// The support frame → optical frame.
  Eigen::Isometry3d supportToOptical() const { return optical_to_support.inverse(); }
  /// The camera's height above the support, metres.
  double cameraHeight() const { return optical_to_support.translation().z(); }
};

/// Chooses the support among `planes` (the largest horizontal plane with enough area within
/// reach; "up" is `up_optical`, a unit vector in the optical frame, and `max_tilt_deg` bounds
/// the normal's angle to it) and builds its prism. Without such a plane, the distance bound
/// alone. Planes that are not the support become `other_planes` when they reach into the prism.
SupportSurface chooseSupport(const std::vector<PlaneCandidate>& planes,
                             const Eigen::Vector3d& up_optical, double max_tilt_deg,
                             const SupportParams& params);

/// Whether `a` and `b` are the same surface seen twice, within the moved thresholds.
bool sameSupport(const SupportSurface& a, const SupportSurface& b, const SupportParams& params);

/// Whether the 2-D point lies inside the counter-clockwise convex polygon `hull`.
bool insideConvexPolygon(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& point);

/// One line for logs and reports: "support: plane 0.46 m below the camera, 2.1 m², …".
std::string describeSupport(const SupportSurface& support);

}  // namespace anchorlab::perception
