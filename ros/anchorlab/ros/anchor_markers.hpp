#pragma once

#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Header.h>
#include <visualization_msgs/MarkerArray.h>

#include <anchorlab/pipeline/snapshot.hpp>

namespace anchorlab::ros {

/// The anchors of `snapshot` for RViz, stamped and framed by `header`: per anchor a box (ns
/// "anchors": observed at its position, tracked at its belief's mean and half transparent) and
/// its id as text above it (ns "ids": "cup-1", "block-1 (tracked)"), and per tracked anchor its
/// particles (ns "particles", points). Marker ids are the anchor's index in the world model
/// (anchors are never removed, so an id stays one anchor's); lost anchors' markers are deleted.
/// Colours follow the anchor's index, like the window's palette.
visualization_msgs::MarkerArray anchorMarkers(const pipeline::Snapshot& snapshot,
                                              const std_msgs::Header& header);

/// The particles of every tracked anchor as one cloud: fields x, y, z, weight (float32) and
/// anchor (uint32, the anchor's index in the snapshot's anchors).
sensor_msgs::PointCloud2 particleCloud(const pipeline::Snapshot& snapshot,
                                       const std_msgs::Header& header);

/// Puts the particles of `cloud` (as particleCloud writes it) back into the beliefs of
/// `snapshot`'s anchors. Throws InputError naming `source` for a cloud without those fields,
/// with short data, or naming an anchor the snapshot does not have.
void addParticles(pipeline::Snapshot& snapshot, const sensor_msgs::PointCloud2& cloud,
                  const std::string& source);

}  // namespace anchorlab::ros
