#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <anchorlab/sim/noise_source.hpp>
#include <anchorlab/sim/ray_geometry.hpp>
#include <anchorlab/sim/renderer.hpp>

namespace anchorlab::sim {

constexpr double kNoHit = std::numeric_limits<double>::infinity();
constexpr std::uint16_t kRoom = 0;

// The nearest surface along one pixel's ray (noiseless).
struct PixelHit {
  double depth = kNoHit;  // z in the optical frame, metres
  Eigen::Vector3d normal_camera{0, 0, 0};
  Eigen::Vector3d albedo{0, 0, 0};
  std::uint16_t instance = kRoom;
  bool hit = false;
};

// What does not change from frame to frame for one camera and room: each pixel's room hit, its
// unit view vector (towards the camera) and, for the room hit, the normal turned to face the
// viewer and the cosine between them. The per-frame pass then computes these only where an
// object may be.
struct RoomCache {
  Room room;
  std::vector<PixelHit> hits;
  std::vector<Eigen::Vector3d> views;
  std::vector<Eigen::Vector3d> facing_normals;
  std::vector<double> cos_views;
  // (u - cx) / fx by column and (v - cy) / fy by row: the ray of pixel (u, v) is (x, y, 1).
  std::vector<double> ray_x, ray_y;
};

namespace {

// An object prepared for ray casting: its solids, its pose inverse and where it can appear.
struct PreparedObject {
  std::vector<Solid> solids;
  Eigen::Matrix3d world_to_object_rotation;
  Eigen::Vector3d origin_in_object;  // the camera centre in the object frame
  Eigen::Matrix3d object_to_world_rotation;
  Eigen::Vector3d albedo;
  int u0 = 0, u1 = -1, v0 = 0, v1 = -1;  // pixel rectangle that can see it, inclusive
};

// The pixel rectangle that an object's bounding sphere can cover (whole image if the sphere
// reaches behind the camera).
void boundingRectangle(const CameraIntrinsics& k, const Eigen::Isometry3d& world_to_camera,
                       const SceneObject& object, PreparedObject& prepared) {
  const BoundingSphere bound = boundingSphereOf(object.shape, object.size_m);
  const Eigen::Vector3d centre_world = object.pose * bound.centre;
  const double radius = bound.radius + 0.005;
  const Eigen::Vector3d c = world_to_camera * centre_world;
  if (c.z() - radius <= 0.01) {
    prepared.u0 = 0;
    prepared.v0 = 0;
    prepared.u1 = k.width - 1;
    prepared.v1 = k.height - 1;
    return;
  }
  const double near_z = c.z() - radius;
  const double u = k.fx * c.x() / c.z() + k.cx;
  const double v = k.fy * c.y() / c.z() + k.cy;
  // A sphere's image lies within its centre's projection ± f·r / (z − r), plus the shift of the
  // centre itself when it moves closer.
  const double du = k.fx * (radius + std::abs(c.x()) * radius / near_z) / near_z + 1.0;
  const double dv = k.fy * (radius + std::abs(c.y()) * radius / near_z) / near_z + 1.0;
  prepared.u0 = std::max(0, static_cast<int>(std::floor(u - du)));
  prepared.u1 = std::min(k.width - 1, static_cast<int>(std::ceil(u + du)));
  prepared.v0 = std::max(0, static_cast<int>(std::floor(v - dv)));
  prepared.v1 = std::min(k.height - 1, static_cast<int>(std::ceil(v + dv)));
}

// The room's planes, in the camera frame: the table rectangle (seen from above), the floor and
// the wall.
struct RoomPlanes {
  Eigen::Vector3d camera_world;
  Eigen::Matrix3d camera_to_world;
  const Room* room;
};

bool hitRoom(const RoomPlanes& planes, const Eigen::Vector3d& ray_camera, PixelHit& best) {
  const Eigen::Vector3d d = planes.camera_to_world * ray_camera;
  const Eigen::Vector3d& o = planes.camera_world;
  const Room& room = *planes.room;
  bool any = false;
  auto consider = [&](double t, const Eigen::Vector3d& normal_world, const Eigen::Vector3d& rgb) {
    if (t > 0.0 && t < best.depth) {
      best.depth = t;
      best.normal_camera = planes.camera_to_world.transpose() * normal_world;
      best.albedo = rgb;
      best.instance = kRoom;
      best.hit = true;
      any = true;
    }
  };
  if (std::abs(d.z()) > 1e-12) {
    const double t_table = -o.z() / d.z();
    const Eigen::Vector3d p = o + t_table * d;
    if (o.z() > 0.0 && std::abs(p.x()) <= room.table_size_m.x() / 2 &&
        std::abs(p.y()) <= room.table_size_m.y() / 2) {
      consider(t_table, {0, 0, 1}, room.table_rgb);
    }
    consider((-room.floor_depth_m - o.z()) / d.z(), {0, 0, 1}, room.floor_rgb);
  }
  if (std::abs(d.y()) > 1e-12) {
    consider((room.wall_distance_m - o.y()) / d.y(), {0, -1, 0}, room.wall_rgb);
  }
  return any;
}

std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t frame) {
  // splitmix64 of the pair, so neighbouring frames get unrelated streams.
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (frame + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::uint8_t toByte(double value) {
  return static_cast<std::uint8_t>(std::clamp(value, 0.0, 255.0) + 0.5);
}

bool sameRoom(const Room& a, const Room& b) {
  return a.table_size_m == b.table_size_m && a.table_rgb == b.table_rgb &&
         a.floor_depth_m == b.floor_depth_m && a.floor_rgb == b.floor_rgb &&
         a.wall_distance_m == b.wall_distance_m && a.wall_rgb == b.wall_rgb;
}

}  // namespace

Renderer::Renderer(CameraIntrinsics intrinsics, CameraPose pose, NoiseModel noise)
    : intrinsics_(intrinsics), world_to_camera_(pose.worldToCamera()), noise_(noise) {
  if (intrinsics_.width <= 0 || intrinsics_.height <= 0 || intrinsics_.fx <= 0 ||
      intrinsics_.fy <= 0) {
    throw std::invalid_argument("camera intrinsics must have a positive size and focal length");
  }
}

RenderedFrame Renderer::render(const Scene& scene, std::uint64_t seed,
                               std::uint64_t frame_index) const {
  return renderImpl(scene, true, seed, frame_index);
}

RenderedFrame Renderer::renderNoiseless(const Scene& scene) const {
  return renderImpl(scene, false, 0, 0);
}

const RoomCache& Renderer::roomHits(const Room& room) const {
  // The room does not move, so its hits are cast once per camera and room, not per frame.
  if (room_cache_ && sameRoom(room_cache_->room, room)) {
    return *room_cache_;
  }
  const CameraIntrinsics& k = intrinsics_;
  const Eigen::Isometry3d camera_to_world = world_to_camera_.inverse();
  const RoomPlanes planes{camera_to_world.translation(), camera_to_world.linear(), &room};
  auto cache = std::make_unique<RoomCache>();
  cache->room = room;
  const std::size_t pixels = static_cast<std::size_t>(k.width) * static_cast<std::size_t>(k.height);
  cache->hits.resize(pixels);
  cache->views.resize(pixels);
  cache->facing_normals.resize(pixels);
  cache->cos_views.assign(pixels, 1.0);
  for (int u = 0; u < k.width; ++u) {
    cache->ray_x.push_back((u - k.cx) / k.fx);
  }
  for (int v = 0; v < k.height; ++v) {
    cache->ray_y.push_back((v - k.cy) / k.fy);
  }
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * static_cast<std::size_t>(k.width) +
                            static_cast<std::size_t>(u);
      const Eigen::Vector3d ray(cache->ray_x[static_cast<std::size_t>(u)],
                                cache->ray_y[static_cast<std::size_t>(v)], 1.0);
      PixelHit& hit = cache->hits[i];
      hitRoom(planes, ray, hit);
      cache->views[i] = -ray.normalized();
      Eigen::Vector3d normal = hit.normal_camera;
      if (normal.dot(cache->views[i]) < 0.0) {
        normal = -normal;
      }
      cache->facing_normals[i] = normal;
      if (hit.hit) {
        cache->cos_views[i] = normal.dot(cache->views[i]);
      }
    }
  }
  room_cache_ = std::move(cache);
  return *room_cache_;
}

RenderedFrame Renderer::renderImpl(const Scene& scene, bool noisy, std::uint64_t seed,
                                   std::uint64_t frame_index) const {
  const CameraIntrinsics& k = intrinsics_;
  const Eigen::Isometry3d camera_to_world = world_to_camera_.inverse();
  const Eigen::Vector3d camera_world = camera_to_world.translation();

  std::vector<PreparedObject> objects(scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& object = scene.objects[i];
    PreparedObject& prepared = objects[i];
    if (!object.present) {
      continue;  // an empty rectangle: never tested
    }
    prepared.solids = solidsOf(object.shape, object.size_m);
    const Eigen::Isometry3d world_to_object = object.pose.inverse();
    prepared.world_to_object_rotation = world_to_object.linear() * camera_to_world.linear();
    prepared.origin_in_object = world_to_object * camera_world;
    prepared.object_to_world_rotation = object.pose.linear();
    prepared.albedo = object.color_rgb;
    boundingRectangle(k, world_to_camera_, object, prepared);
  }
  const RoomCache& room = roomHits(scene.room);
  const Eigen::Vector3d light_camera =
      (world_to_camera_.linear() * scene.light.direction).normalized();

  RenderedFrame frame;
  frame.intrinsics = k;
  frame.world_to_camera = world_to_camera_;
  frame.bgr.create(k.height, k.width, CV_8UC3);
  frame.depth_mm.create(k.height, k.width, CV_16UC1);
  frame.points.create(k.height, k.width, CV_32FC3);
  frame.instance.create(k.height, k.width, CV_16UC1);
  cv::Mat exact_depth(k.height, k.width, CV_32F);
  std::vector<std::size_t> nearest_count(objects.size(), 0);
  std::vector<std::size_t> silhouette_count(objects.size(), 0);

  NoiseSource rng(mixSeed(seed, frame_index));
  const double cos_grazing = std::cos(noise_.grazing_angle_deg * M_PI / 180.0);
  const double grazing_angle_rad = noise_.grazing_angle_deg * M_PI / 180.0;
  const double soft_angle_rad = 0.7 * grazing_angle_rad;
  const double cos_grazing_soft = std::cos(soft_angle_rad);

  std::vector<std::size_t> row_objects;  // the objects whose rectangle meets this row
  for (int v = 0; v < k.height; ++v) {
    row_objects.clear();
    for (std::size_t i = 0; i < objects.size(); ++i) {
      if (v >= objects[i].v0 && v <= objects[i].v1) {
        row_objects.push_back(i);
      }
    }
    auto* instance_row = frame.instance.ptr<std::uint16_t>(v);
    auto* exact_row = exact_depth.ptr<float>(v);
    auto* bgr_row = frame.bgr.ptr<cv::Vec3b>(v);
    auto* depth_row = frame.depth_mm.ptr<std::uint16_t>(v);
    auto* points_row = frame.points.ptr<cv::Vec3f>(v);
    const double ray_y = room.ray_y[static_cast<std::size_t>(v)];
    for (int u = 0; u < k.width; ++u) {
      const std::size_t pixel = static_cast<std::size_t>(v) * static_cast<std::size_t>(k.width) +
                                static_cast<std::size_t>(u);
      // With z = 1 in the optical frame, the ray parameter t is the depth itself.
      const PixelHit* best = &room.hits[pixel];
      PixelHit object_hit;
      for (const std::size_t i : row_objects) {
        const PreparedObject& object = objects[i];
        if (u < object.u0 || u > object.u1) {
          continue;
        }
        const Eigen::Vector3d ray(room.ray_x[static_cast<std::size_t>(u)], ray_y, 1.0);
        const Eigen::Vector3d d = object.world_to_object_rotation * ray;
        bool silhouette = false;
        for (const Solid& solid : object.solids) {
          RayHit hit;
          if (!intersect(solid, object.origin_in_object, d, hit)) {
            continue;
          }
          silhouette = true;
          if (hit.t < best->depth) {
            object_hit.depth = hit.t;
            object_hit.normal_camera =
                world_to_camera_.linear() * (object.object_to_world_rotation * hit.normal);
            object_hit.albedo = object.albedo;
            object_hit.instance = static_cast<std::uint16_t>(i + 1);
            object_hit.hit = true;
            best = &object_hit;
          }
        }
        silhouette_count[i] += silhouette ? 1 : 0;
      }
      instance_row[u] = best->instance;
      if (best->instance != kRoom) {
        ++nearest_count[best->instance - 1u];
      }
      exact_row[u] = best->hit ? static_cast<float>(best->depth) : 0.0f;

      // Lambert shading; the light and the viewer see the front face of the surface.
      Eigen::Vector3d rgb = Eigen::Vector3d::Zero();
      double cos_view = 1.0;
      if (best->hit) {
        Eigen::Vector3d normal;
        if (best == &object_hit) {
          const Eigen::Vector3d& view = room.views[pixel];
          normal = best->normal_camera;
          if (normal.dot(view) < 0.0) {
            normal = -normal;  // the inside of a cup seen through its open bottom
          }
          cos_view = normal.dot(view);
        } else {
          normal = room.facing_normals[pixel];
          cos_view = room.cos_views[pixel];
        }
        const double lambert = std::max(0.0, normal.dot(light_camera));
        rgb = best->albedo * (scene.light.ambient + scene.light.diffuse * lambert);
      }
      cv::Vec3b& colour = bgr_row[u];
      for (int c = 0; c < 3; ++c) {
        double value = 255.0 * rgb[2 - c];  // BGR
        if (noisy) {
          value += noise_.color_sigma * rng.gaussian();
        }
        colour[c] = toByte(value);
      }

      double depth = best->hit ? best->depth : 0.0;
      if (noisy && best->hit) {
        // Losses rise with the angle through the soft zone rather than jumping to their
        // maximum: a flat i.i.d. 50 % loss leaves a surface at the percolation threshold,
        // shattered into specks no real ToF sensor shows.
        const bool soft_loss =
            cos_view < cos_grazing_soft &&
            rng.uniform() < noise_.grazing_dropout *
                                (std::acos(std::min(1.0, cos_view)) - soft_angle_rad) /
                                (grazing_angle_rad - soft_angle_rad);
        if (cos_view < cos_grazing || soft_loss) {
          depth = 0.0;
        } else {
          depth += (noise_.depth_sigma_base_m + noise_.depth_sigma_per_m2 * depth * depth) *
                   rng.gaussian();
        }
      }
      depth_row[u] = 0;
      points_row[u] = cv::Vec3f(0, 0, static_cast<float>(depth));
    }
  }

  // Depth edges: the far side of a jump loses its return or becomes a flying pixel between
  // the two surfaces, as a time-of-flight sensor mixes both within one pixel.
  if (noisy) {
    for (int v = 1; v + 1 < k.height; ++v) {
      for (int u = 1; u + 1 < k.width; ++u) {
        const float z = exact_depth.at<float>(v, u);
        if (z <= 0.0f) {
          continue;
        }
        float nearest = z;
        for (const auto& [du, dv] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
          const float n = exact_depth.at<float>(v + dv, u + du);
          if (n > 0.0f && n < nearest) {
            nearest = n;
          }
        }
        if (z - nearest <= noise_.edge_jump_m) {
          continue;
        }
        const double draw = rng.uniform();
        cv::Vec3f& point = frame.points.at<cv::Vec3f>(v, u);
        if (draw < noise_.edge_dropout) {
          point[2] = 0.0f;
        } else if (draw < noise_.edge_dropout + noise_.flying_pixel_rate) {
          const double mix = 0.2 + 0.6 * rng.uniform();
          point[2] = static_cast<float>(nearest + mix * (z - nearest));
        }
      }
    }
  }

  // Depth in millimetres and organized points from the final depth of every pixel.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < k.height; ++v) {
    auto* points_row = frame.points.ptr<cv::Vec3f>(v);
    auto* depth_row = frame.depth_mm.ptr<std::uint16_t>(v);
    const double ray_y = room.ray_y[static_cast<std::size_t>(v)];
    for (int u = 0; u < k.width; ++u) {
      cv::Vec3f& point = points_row[u];
      const double z = point[2];
      if (z <= 0.0) {
        point = cv::Vec3f(nan, nan, nan);
        depth_row[u] = 0;
        continue;
      }
      point[0] = static_cast<float>(room.ray_x[static_cast<std::size_t>(u)] * z);
      point[1] = static_cast<float>(ray_y * z);
      depth_row[u] = static_cast<std::uint16_t>(std::min(65535.0, std::round(z * 1000.0)));
    }
  }

  frame.visible_fraction.assign(objects.size(), 0.0);
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (silhouette_count[i] > 0) {
      frame.visible_fraction[i] =
          static_cast<double>(nearest_count[i]) / static_cast<double>(silhouette_count[i]);
    }
  }
  return frame;
}

}  // namespace anchorlab::sim
