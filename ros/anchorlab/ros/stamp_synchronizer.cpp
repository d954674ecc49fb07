#include <cstdio>

#include <anchorlab/ros/stamp_synchronizer.hpp>

namespace anchorlab::ros {

std::string stampText(const ::ros::Time& stamp) {
  char text[48];
  std::snprintf(text, sizeof text, "%u.%09u", stamp.sec, stamp.nsec);
  return text;
}

std::optional<Kinect2Set> StampSynchronizer::add(const sensor_msgs::PointCloud2::ConstPtr& points) {
  pending_[points->header.stamp].points = points;
  return settle(points->header.stamp);
}

std::optional<Kinect2Set> StampSynchronizer::addColor(const sensor_msgs::Image::ConstPtr& color) {
  pending_[color->header.stamp].color = color;
  return settle(color->header.stamp);
}

std::optional<Kinect2Set> StampSynchronizer::addDepth(const sensor_msgs::Image::ConstPtr& depth) {
  pending_[depth->header.stamp].depth = depth;
  return settle(depth->header.stamp);
}

std::optional<Kinect2Set> StampSynchronizer::add(const sensor_msgs::CameraInfo::ConstPtr& info) {
  pending_[info->header.stamp].info = info;
  return settle(info->header.stamp);
}

std::optional<Kinect2Set> StampSynchronizer::settle(const ::ros::Time& stamp) {
  const auto found = pending_.find(stamp);
  if (!found->second.complete()) {
    while (pending_.size() > max_pending_) {
      warnings_.push_back("stamp " + stampText(pending_.begin()->first) +
                          " lacks some of its four messages, skipped");
      pending_.erase(pending_.begin());
    }
    return std::nullopt;
  }
  Kinect2Set done = found->second;
  for (auto it = pending_.begin(); it != pending_.end() && it->first < stamp;) {
    warnings_.push_back("stamp " + stampText(it->first) +
                        " lacks some of its four messages, skipped");
    it = pending_.erase(it);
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
