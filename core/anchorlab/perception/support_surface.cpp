#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

#include <anchorlab/perception/support_surface.hpp>

namespace anchorlab::perception {
namespace {

constexpr double kDegree = M_PI / 180.0;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double polygonArea(const std::vector<Eigen::Vector2d>& polygon) {
  double twice = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    twice += cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  }
  return 0.5 * std::fabs(twice);
}

// The convex hull of `points`, counter-clockwise.
std::vector<Eigen::Vector2d> convexHull(const std::vector<Eigen::Vector2d>& points) {
  std::vector<cv::Point2f> input;
  input.reserve(points.size());
  for (const Eigen::Vector2d& p : points) {
    input.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
  }
  std::vector<cv::Point2f> hull;
  cv::convexHull(input, hull, /*clockwise=*/false);
  std::vector<Eigen::Vector2d> out;
  for (const cv::Point2f& p : hull) {
    out.emplace_back(p.x, p.y);
  }
  // OpenCV's orientation flag is for its y-down image convention; make it CCW in x–y.
  double twice = 0.0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    twice += cross(out[i], out[(i + 1) % out.size()]);
  }
  if (twice < 0.0) {
    std::reverse(out.begin(), out.end());
  }
  return out;
}

// The convex polygon with every edge moved `margin` outward (corners mitred).
std::vector<Eigen::Vector2d> grow(const std::vector<Eigen::Vector2d>& hull, double margin) {
  const std::size_t n = hull.size();
  if (n < 3 || margin <= 0.0) {
    return hull;
  }
  std::vector<Eigen::Vector2d> grown;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& prev = hull[(i + n - 1) % n];
    const Eigen::Vector2d& here = hull[i];
    const Eigen::Vector2d& next = hull[(i + 1) % n];
    const Eigen::Vector2d in_dir = (here - prev).normalized();
    const Eigen::Vector2d out_dir = (next - here).normalized();
    // Outward normals of a counter-clockwise polygon point to the right of each edge.
    const Eigen::Vector2d n1(in_dir.y(), -in_dir.x());
    const Eigen::Vector2d n2(out_dir.y(), -out_dir.x());
    const Eigen::Vector2d bisector = n1 + n2;
    const double cos_half = bisector.norm() / 2.0;
    if (cos_half < 1e-3) {
      grown.push_back(here + margin * n1);
      continue;
    }
    grown.push_back(here + bisector.normalized() * (margin / cos_half));
  }
  return grown;
}

// The support frame of a plane: z along its normal, x along the camera's right projected onto
// it, the origin at `centre` projected onto it.
Eigen::Isometry3d supportFrame(const PlaneCandidate& plane, const Eigen::Vector3d& centre) {
  const Eigen::Vector3d z = plane.normal;
  Eigen::Vector3d x = Eigen::Vector3d::UnitX() - z * z.x();
  if (x.norm() < 1e-6) {
    x = Eigen::Vector3d::UnitZ() - z * z.z();
  }
  x.normalize();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d rotation;
  rotation.row(0) = x.transpose();
  rotation.row(1) = y.transpose();
  rotation.row(2) = z.transpose();
  const Eigen::Vector3d origin = centre - z * (z.dot(centre) + plane.offset);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = rotation;
  pose.translation() = -rotation * origin;
  return pose;
}

struct Prism {
  Eigen::Isometry3d pose;
  std::vector<Eigen::Vector2d> hull;
  double area = 0.0;
  int inliers = 0;
};

// The prism of `plane` over its inliers within reach.
Prism prismOf(const PlaneCandidate& plane, const SupportParams& params) {
  Prism prism;
  std::vector<Eigen::Vector3d> near;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : plane.inliers) {
    if (p.norm() <= params.max_distance_m) {
      near.push_back(p);
      sum += p;
    }
  }
  if (near.size() < 3) {
    return prism;
  }
  prism.inliers = static_cast<int>(near.size());
  prism.pose = supportFrame(plane, sum / static_cast<double>(near.size()));
  std::vector<Eigen::Vector2d> flat;
  flat.reserve(near.size());
  for (const Eigen::Vector3d& p : near) {
    flat.push_back((prism.pose * p).head<2>());
  }
  prism.hull = convexHull(flat);
  prism.area = polygonArea(prism.hull);
  return prism;
}

// Fills the hull raster: a cell is inside when its centre is.
void rasterize(SupportSurface& support) {
  Eigen::AlignedBox2d box;
  for (const Eigen::Vector2d& corner : support.hull) {
    box.extend(corner);
  }
  support.cells_origin = box.min();
  support.cells_x = static_cast<int>(std::ceil(box.sizes().x() / support.cell_m)) + 1;
  support.cells_y = static_cast<int>(std::ceil(box.sizes().y() / support.cell_m)) + 1;
  support.hull_cells.assign(
      static_cast<std::size_t>(support.cells_x) * static_cast<std::size_t>(support.cells_y), 0);
  for (int j = 0; j < support.cells_y; ++j) {
    for (int i = 0; i < support.cells_x; ++i) {
      const Eigen::Vector2d centre =
          support.cells_origin + support.cell_m * Eigen::Vector2d(i + 0.5, j + 0.5);
      support.hull_cells[static_cast<std::size_t>(j) * static_cast<std::size_t>(support.cells_x) +
                         static_cast<std::size_t>(i)] =
          insideConvexPolygon(support.hull, centre) ? 1 : 0;
    }
  }
}

}  // namespace

bool insideConvexPolygon(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& point) {
  const std::size_t n = hull.size();
  if (n < 3) {
    return false;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (cross(hull[(i + 1) % n] - hull[i], point - hull[i]) < 0.0) {
      return false;
    }
  }
  return true;
}

bool SupportSurface::onOtherPlane(const Eigen::Vector3d& p) const {
  return std::any_of(other_planes.begin(), other_planes.end(), [&](const Eigen::Vector4d& plane) {
    return std::fabs(plane.head<3>().dot(p) + plane.w()) < other_plane_distance_m;
  });
}

bool SupportSurface::contains(const Eigen::Vector3d& p) const {
  if (!(p.squaredNorm() <= max_distance_m * max_distance_m)) {
    return false;
  }
  if (hasPlane()) {
    const Eigen::Vector3d q = optical_to_support * p;
    if (q.z() < min_height_m || q.z() > max_height_m || !insideHull(q.x(), q.y())) {
      return false;
    }
  }
  return !onOtherPlane(p);
}

SupportSurface chooseSupport(const std::vector<PlaneCandidate>& planes,
                             const Eigen::Vector3d& up_optical, double max_tilt_deg,
                             const SupportParams& params) {
  SupportSurface support;
  support.min_height_m = params.min_height_m;
  support.max_height_m = params.max_height_m;
  support.max_distance_m = params.max_distance_m;
  support.other_plane_distance_m = params.min_height_m;
  const double min_cos = std::cos(max_tilt_deg * kDegree);
  int best = -1;
  Prism best_prism;
  std::vector<Prism> prisms;
  for (const PlaneCandidate& plane : planes) {
    prisms.push_back(prismOf(plane, params));
  }
  for (std::size_t i = 0; i < planes.size(); ++i) {
    const Prism& prism = prisms[i];
    if (planes[i].normal.dot(up_optical) < min_cos || prism.area < params.min_area_m2) {
      continue;
    }
    if (best < 0 || prism.inliers > best_prism.inliers) {
      best = static_cast<int>(i);
      best_prism = prism;
    }
  }
  if (best < 0) {
    return support;  // the fallback: the distance bound alone
  }
  support.optical_to_support = best_prism.pose;
  support.hull = grow(best_prism.hull, params.hull_margin_m);
  rasterize(support);
  support.inliers = best_prism.inliers;
  support.area_m2 = best_prism.area;
  // Other large planes that reach into the prism (a wall behind the table) are not objects.
  for (std::size_t i = 0; i < planes.size(); ++i) {
    if (static_cast<int>(i) == best || prisms[i].area < params.min_area_m2) {
      continue;
    }
    const std::size_t inside = static_cast<std::size_t>(
        std::count_if(planes[i].inliers.begin(), planes[i].inliers.end(),
                      [&](const Eigen::Vector3d& p) { return support.contains(p); }));
    if (inside > 0) {
      support.other_planes.emplace_back(planes[i].normal.x(), planes[i].normal.y(),
                                        planes[i].normal.z(), planes[i].offset);
    }
  }
  return support;
}

bool sameSupport(const SupportSurface& a, const SupportSurface& b, const SupportParams& params) {
  if (a.hasPlane() != b.hasPlane()) {
    return false;
  }
  if (!a.hasPlane()) {
    return true;
  }
  const Eigen::Vector3d na = a.optical_to_support.linear().row(2).transpose();
  const Eigen::Vector3d nb = b.optical_to_support.linear().row(2).transpose();
  const double angle = std::acos(std::clamp(na.dot(nb), -1.0, 1.0));
  // Offsets along the normal: the heights of the camera above each plane.
  const double height_a = a.optical_to_support.translation().z();
  const double height_b = b.optical_to_support.translation().z();
  return angle <= params.moved_angle_deg * kDegree &&
         std::fabs(height_a - height_b) <= params.moved_offset_m;
}

std::string describeSupport(const SupportSurface& support) {
  char line[200];
  if (!support.hasPlane()) {
    std::snprintf(line, sizeof line,
                  "no supporting plane: objects are bounded by distance only (%.2f m)",
                  support.max_distance_m);
    return line;
  }
  const Eigen::Vector3d forward = support.optical_to_support.linear().col(2);
  const double pitch = std::asin(std::clamp(-forward.z(), -1.0, 1.0)) / kDegree;
  std::snprintf(line, sizeof line,
                "support plane %.2f m below the camera (looking %.0f° %s), %.2f m² within "
                "%.2f m, objects %.3f–%.2f m above it%s",
                support.cameraHeight(), std::fabs(pitch), pitch >= 0.0 ? "down" : "up", support.area_m2, support.max_distance_m,
                support.min_height_m, support.max_height_m,
                support.other_planes.empty()
                    ? ""
                    : (", " + std::to_string(support.other_planes.size()) + " other plane(s) cut")
                          .c_str());
  return line;
}

}  // namespace anchorlab::perception
