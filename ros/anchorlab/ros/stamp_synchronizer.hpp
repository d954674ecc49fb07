#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <ros/time.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>

namespace anchorlab::ros {

/// The four messages of one kinect2_bridge frame.
struct Kinect2Set {
  sensor_msgs::PointCloud2::ConstPtr points;
  sensor_msgs::Image::ConstPtr color;
  sensor_msgs::Image::ConstPtr depth;
  sensor_msgs::CameraInfo::ConstPtr info;
  bool complete() const { return points && color && depth && info; }
};

/// Groups kinect2_bridge's messages by their exact header stamp (it stamps the four of a frame
/// alike) and hands out each frame once all four came. Sets older than a completed one are
/// dropped with a warning: kinect2_bridge publishes in stamp order, so they will not complete.
/// Holds at most `max_pending` incomplete stamps. Not thread-safe.
class StampSynchronizer {
 public:
  explicit StampSynchronizer(std::size_t max_pending = 30) : max_pending_(max_pending) {}

  /// Each returns the completed set when the message completed one.
  std::optional<Kinect2Set> add(const sensor_msgs::PointCloud2::ConstPtr& points);
  std::optional<Kinect2Set> addColor(const sensor_msgs::Image::ConstPtr& color);
  std::optional<Kinect2Set> addDepth(const sensor_msgs::Image::ConstPtr& depth);
  std::optional<Kinect2Set> add(const sensor_msgs::CameraInfo::ConstPtr& info);

  /// Warnings since the last call ("stamp S lacks some of its four messages, skipped").
  std::vector<std::string> takeWarnings();
  void clear();

 private:
  /// Files `message` in its stamp's set (`slot` says which of the four it is), then settles.
  template <typename Ptr>
  std::optional<Kinect2Set> put(Ptr Kinect2Set::*slot, const Ptr& message) {
    pending_[message->header.stamp].*slot = message;
    return settle(message->header.stamp);
  }
  std::optional<Kinect2Set> settle(const ::ros::Time& stamp);
  /// Drops the oldest incomplete set, with its warning.
  void dropOldest();

  std::size_t max_pending_;
  std::map<::ros::Time, Kinect2Set> pending_;
  std::vector<std::string> warnings_;
};

/// "1700000000.033333333".
std::string stampText(const ::ros::Time& stamp);

}  // namespace anchorlab::ros
