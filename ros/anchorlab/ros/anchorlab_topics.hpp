#pragma once

#include <string>

namespace anchorlab::ros {

/// The topics of the `anchorlab ros` node under its namespace (default "/anchorlab"):
/// markers (visualization_msgs/MarkerArray), particles (sensor_msgs/PointCloud2), snapshot
/// (std_msgs/String, resources/schemas/live-snapshot.schema.json) and the annotation protocol's
/// request and reply (std_msgs/String, annotation-request / annotation-reply schemas).
struct AnchorlabTopics {
  std::string ns = "/anchorlab";

  std::string markers() const { return ns + "/markers"; }
  std::string particles() const { return ns + "/particles"; }
  std::string snapshot() const { return ns + "/snapshot"; }
  std::string request() const { return ns + "/annotation/request"; }
  std::string reply() const { return ns + "/annotation/reply"; }
};

}  // namespace anchorlab::ros
