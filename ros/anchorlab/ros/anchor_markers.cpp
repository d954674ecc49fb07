#include <array>
#include <cstring>

#include <sensor_msgs/PointField.h>

#include <anchorlab/common/error.hpp>
#include <anchorlab/ros/anchor_markers.hpp>

namespace anchorlab::ros {
namespace {

/// Ten colours that stay apart on RViz's dark background (Tableau 10), by anchor index.
constexpr std::array<std::array<float, 3>, 10> kPalette = {{{0.12f, 0.47f, 0.71f},
                                                            {1.00f, 0.50f, 0.05f},
                                                            {0.17f, 0.63f, 0.17f},
                                                            {0.84f, 0.15f, 0.16f},
                                                            {0.58f, 0.40f, 0.74f},
                                                            {0.55f, 0.34f, 0.29f},
                                                            {0.89f, 0.47f, 0.76f},
                                                            {0.50f, 0.50f, 0.50f},
                                                            {0.74f, 0.74f, 0.13f},
                                                            {0.09f, 0.75f, 0.81f}}};

/// Offsets of the particle cloud's fields; one point is kPointStep bytes.
constexpr std::uint32_t kWeightOffset = 12;
constexpr std::uint32_t kAnchorOffset = 16;
constexpr std::uint32_t kPointStep = 20;

std_msgs::ColorRGBA colorOf(std::size_t index, float alpha) {
  std_msgs::ColorRGBA color;
  const std::array<float, 3>& rgb = kPalette[index % kPalette.size()];
  color.r = rgb[0];
  color.g = rgb[1];
  color.b = rgb[2];
  color.a = alpha;
  return color;
}

geometry_msgs::Point pointOf(const Eigen::Vector3d& p) {
  geometry_msgs::Point point;
  point.x = p.x();
  point.y = p.y();
  point.z = p.z();
  return point;
}

visualization_msgs::Marker marker(const std_msgs::Header& header, const char* ns, std::size_t id,
                                  int type) {
  visualization_msgs::Marker m;
  m.header = header;
  m.ns = ns;
  m.id = static_cast<int>(id);
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  return m;
}

sensor_msgs::PointField field(const char* name, std::uint32_t offset, std::uint8_t type) {
  sensor_msgs::PointField f;
  f.name = name;
  f.offset = offset;
  f.datatype = type;
  f.count = 1;
  return f;
}

const sensor_msgs::PointField* findField(const sensor_msgs::PointCloud2& cloud, const char* name,
                                         std::uint8_t type) {
  for (const sensor_msgs::PointField& f : cloud.fields) {
    if (f.name == name && f.datatype == type) {
      return &f;
    }
  }
  return nullptr;
}

}  // namespace

visualization_msgs::MarkerArray anchorMarkers(const pipeline::Snapshot& snapshot,
                                              const std_msgs::Header& header) {
  visualization_msgs::MarkerArray markers;
  for (std::size_t i = 0; i < snapshot.anchors.size(); ++i) {
    const pipeline::AnchorSummary& anchor = snapshot.anchors[i];
    const bool tracked = anchor.state == anchoring::AnchorState::kTracked && anchor.belief;
    visualization_msgs::Marker box = marker(header, "anchors", i, visualization_msgs::Marker::CUBE);
    visualization_msgs::Marker text =
        marker(header, "ids", i, visualization_msgs::Marker::TEXT_VIEW_FACING);
    visualization_msgs::Marker particles =
        marker(header, "particles", i, visualization_msgs::Marker::POINTS);
    if (anchor.state == anchoring::AnchorState::kLost) {
      // Gone from the scene: its markers go from RViz too.
      for (visualization_msgs::Marker* m : {&box, &text, &particles}) {
        m->action = visualization_msgs::Marker::DELETE;
        markers.markers.push_back(*m);
      }
      continue;
    }
    const Eigen::Vector3d centre = tracked ? anchor.belief->mean_m : anchor.position_m;
    box.pose.position = pointOf(centre);
    box.scale.x = std::max(anchor.size_m.x(), 0.01);
    box.scale.y = std::max(anchor.size_m.y(), 0.01);
    box.scale.z = std::max(anchor.size_m.z(), 0.01);
    box.color = colorOf(i, tracked ? 0.35f : 0.8f);
    markers.markers.push_back(box);

    text.pose.position = pointOf(centre);
    // Above the box in a z-up target frame, beside it in the camera's optical frame (y down).
    const double lift = 0.5 * anchor.size_m.maxCoeff() + 0.04;
    text.pose.position.z += snapshot.view && snapshot.view->target_frame != "camera" ? lift : 0.0;
    text.pose.position.y -= snapshot.view && snapshot.view->target_frame != "camera" ? 0.0 : lift;
    text.scale.z = 0.04;
    text.color = colorOf(i, 1.0f);
    text.text = anchor.id + (tracked ? " (tracked)" : "");
    markers.markers.push_back(text);

    if (tracked && !anchor.belief->particles.empty()) {
      particles.scale.x = particles.scale.y = 0.006;
      particles.color = colorOf(i, 0.8f);
      for (const anchoring::WeightedPosition& p : anchor.belief->particles) {
        particles.points.push_back(pointOf(p.position_m));
      }
    } else {
      particles.action = visualization_msgs::Marker::DELETE;
    }
    markers.markers.push_back(particles);
  }
  return markers;
}

sensor_msgs::PointCloud2 particleCloud(const pipeline::Snapshot& snapshot,
                                       const std_msgs::Header& header) {
  sensor_msgs::PointCloud2 cloud;
  cloud.header = header;
  cloud.height = 1;
  cloud.fields = {field("x", 0, sensor_msgs::PointField::FLOAT32),
                  field("y", 4, sensor_msgs::PointField::FLOAT32),
                  field("z", 8, sensor_msgs::PointField::FLOAT32),
                  field("weight", kWeightOffset, sensor_msgs::PointField::FLOAT32),
                  field("anchor", kAnchorOffset, sensor_msgs::PointField::UINT32)};
  cloud.is_bigendian = false;
  cloud.point_step = kPointStep;
  cloud.is_dense = true;
  for (std::size_t i = 0; i < snapshot.anchors.size(); ++i) {
    const pipeline::AnchorSummary& anchor = snapshot.anchors[i];
    if (anchor.state != anchoring::AnchorState::kTracked || !anchor.belief) {
      continue;
    }
    for (const anchoring::WeightedPosition& p : anchor.belief->particles) {
      const std::array<float, 4> values = {
          static_cast<float>(p.position_m.x()), static_cast<float>(p.position_m.y()),
          static_cast<float>(p.position_m.z()), static_cast<float>(p.weight)};
      const auto index = static_cast<std::uint32_t>(i);
      const std::size_t at = cloud.data.size();
      cloud.data.resize(at + kPointStep);
      std::memcpy(&cloud.data[at], values.data(), sizeof values);
      std::memcpy(&cloud.data[at + kAnchorOffset], &index, sizeof index);
    }
  }
  cloud.width = static_cast<std::uint32_t>(cloud.data.size() / kPointStep);
  cloud.row_step = static_cast<std::uint32_t>(cloud.data.size());
  return cloud;
}

void addParticles(pipeline::Snapshot& snapshot, const sensor_msgs::PointCloud2& cloud,
                  const std::string& source) {
  const sensor_msgs::PointField* fields[] = {
      findField(cloud, "x", sensor_msgs::PointField::FLOAT32),
      findField(cloud, "y", sensor_msgs::PointField::FLOAT32),
      findField(cloud, "z", sensor_msgs::PointField::FLOAT32),
      findField(cloud, "weight", sensor_msgs::PointField::FLOAT32),
      findField(cloud, "anchor", sensor_msgs::PointField::UINT32)};
  for (const sensor_msgs::PointField* f : fields) {
    if (!f || f->offset + 4 > cloud.point_step) {
      throw InputError(source +
                       ": not a particle cloud (needs float32 x, y, z, weight and "
                       "uint32 anchor within point_step)");
    }
  }
  const std::size_t points = std::size_t{cloud.width} * cloud.height;
  if (cloud.data.size() < points * cloud.point_step) {
    throw InputError(source + ": " + std::to_string(cloud.data.size()) + " bytes of data for " +
                     std::to_string(points) + " particles of " + std::to_string(cloud.point_step) +
                     " bytes");
  }
  for (pipeline::AnchorSummary& anchor : snapshot.anchors) {
    if (anchor.belief) {
      anchor.belief->particles.clear();
    }
  }
  for (std::size_t p = 0; p < points; ++p) {
    const std::uint8_t* point = &cloud.data[p * cloud.point_step];
    std::array<float, 4> values{};
    for (std::size_t k = 0; k < values.size(); ++k) {
      std::memcpy(&values[k], point + fields[k]->offset, sizeof(float));
    }
    std::uint32_t index = 0;
    std::memcpy(&index, point + fields[4]->offset, sizeof index);
    if (index >= snapshot.anchors.size() || !snapshot.anchors[index].belief) {
      throw InputError(source + ": particle " + std::to_string(p) + " is of anchor " +
                       std::to_string(index) + ", which is not tracked in the snapshot");
    }
    snapshot.anchors[index].belief->particles.push_back(
        {Eigen::Vector3d(values[0], values[1], values[2]), values[3]});
  }
}

}  // namespace anchorlab::ros
