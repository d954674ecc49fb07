#include <cstdio>

#include <anchorlab/ros/stamp_synchronizer.hpp>

namespace anchorlab::ros {

std::string stampText(const ::ros::Time& stamp) {
  char text[48];
  std::snprintf(text, sizeof text, "%u.%09u", stamp.sec, stamp.nsec);
  return text;
}

std::optional<Kinect2Set> StampSynchronizer::add(const sensor_msgs::PointCloud2::ConstPtr& points) {
  return put(&Kinect2Set::points, points);
}

std::optional<Kinect2Set> StampSynchronizer::addColor(const sensor_msgs::Image::ConstPtr& color) {
  return put(&Kinect2Set::color, color);
}

std::optional<Kinect2Set> StampSynchronizer::addDepth(const sensor_msgs::Image::ConstPtr& depth) {
  return put(&Kinect2Set::depth, depth);
}

std::optional<Kinect2Set> StampSynchronizer::add(const sensor_msgs::CameraInfo::ConstPtr& info) {
  return put(&Kinect2Set::info, info);
}

void StampSynchronizer::dropOldest() {
  warnings_.push_back("stamp " + stampText(pending_.begin()->first) +
                      " lacks some of its four messages, skipped");
  pending_.erase(pending_.begin());
}

std::optional<Kinect2Set> StampSynchronizer::settle(const ::ros::Time& stamp) {
  const auto found = pending_.find(stamp);
  if (!found->second.complete()) {
    while (pending_.size() > max_pending_) {
      dropOldest();
    }
    return std::nullopt;
  }
  const Kinect2Set done = found->second;
  while (pending_.begin()->first < stamp) {
    dropOldest();
  }
  pending_.erase(stamp);
  return done;
}

std::vector<std::string> StampSynchronizer::takeWarnings() {
  std::vector<std::string> taken;
  taken.swap(warnings_);
  return taken;
}

void StampSynchronizer::clear() {
  pending_.clear();
  warnings_.clear();
}

}  // namespace anchorlab::ros
