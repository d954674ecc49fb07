#pragma once

#include <algorithm>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <boost/function.hpp>
#include <nlohmann/json.hpp>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <visualization_msgs/MarkerArray.h>

#include <anchorlab/ros/anchorlab_topics.hpp>
#include <anchorlab/ros/camera_pose.hpp>
#include <anchorlab/ros/kinect2_messages.hpp>
#include <anchorlab/ros/kinect2_topics.hpp>

namespace anchorlab::ros::test {

/// The test's camera: publishes frames on kinect2_bridge's topics, as the bridge would.
class CameraPublisher {
 public:
  explicit CameraPublisher(Kinect2Topics topics = {}) : topics_(std::move(topics)) { advertise(); }

  /// (Again, after a master restart.)
  void advertise() {
    // The old publications go first, or roscpp would reuse them without telling the master.
    points_ = color_ = depth_ = info_ = pose_ = {};
    ::ros::NodeHandle nh;
    points_ = nh.advertise<sensor_msgs::PointCloud2>(topics_.points(), 2);
    color_ = nh.advertise<sensor_msgs::Image>(topics_.color(), 2);
    depth_ = nh.advertise<sensor_msgs::Image>(topics_.depth(), 2);
    info_ = nh.advertise<sensor_msgs::CameraInfo>(topics_.cameraInfo(), 2);
    // Latched, as a static transform publisher does.
    pose_ = nh.advertise<tf2_msgs::TFMessage>(Kinect2Topics::kTfStatic, 1, true);
    if (pose_message_) {
      pose_.publish(*pose_message_);
    }
  }
  /// Publishes (latched) the pose of `frame`'s camera in its target frame on /tf_static.
  void publishPose(const sensing::RgbdFrame& frame) {
    pose_message_ = cameraPoseMessage(frame, ::ros::Time::now(), kFrameId);
    pose_.publish(*pose_message_);
  }
  /// Whether a subscriber listens on every topic.
  bool connected() const {
    return points_.getNumSubscribers() > 0 && color_.getNumSubscribers() > 0 &&
           depth_.getNumSubscribers() > 0 && info_.getNumSubscribers() > 0;
  }
  /// The fewest subscribers of any of the four topics.
  std::uint32_t subscribers() const {
    return std::min({points_.getNumSubscribers(), color_.getNumSubscribers(),
                     depth_.getNumSubscribers(), info_.getNumSubscribers()});
  }
  void publish(const sensing::RgbdFrame& frame, const ::ros::Time& stamp) {
    const Kinect2Messages m = toMessages(frame, stamp, kFrameId);
    color_.publish(m.color);
    depth_.publish(m.depth);
    info_.publish(m.info);
    points_.publish(m.points);
  }

 private:
  static constexpr const char* kFrameId = "kinect2_rgb_optical_frame";
  Kinect2Topics topics_;
  ::ros::Publisher points_, color_, depth_, info_, pose_;
  std::optional<tf2_msgs::TFMessage> pose_message_;
};

/// What the node publishes, kept by stamp.
class NodeListener {
 public:
  explicit NodeListener(AnchorlabTopics topics = {}) : topics_(std::move(topics)) { subscribe(); }

  void subscribe() {
    snapshot_sub_ = markers_sub_ = {};
    ::ros::NodeHandle nh;
    const boost::function<void(const std_msgs::String::ConstPtr&)> on_snapshot =
        [this](const std_msgs::String::ConstPtr& m) {
          const nlohmann::json document = nlohmann::json::parse(m->data);
          const std::lock_guard<std::mutex> lock(mutex_);
          snapshots_[stampOf(document)] = document;
        };
    const boost::function<void(const visualization_msgs::MarkerArray::ConstPtr&)> on_markers =
        [this](const visualization_msgs::MarkerArray::ConstPtr& m) {
          const std::lock_guard<std::mutex> lock(mutex_);
          if (!m->markers.empty()) {
            markers_[m->markers.front().header.stamp] = m;
          }
        };
    snapshot_sub_ = nh.subscribe<std_msgs::String>(topics_.snapshot(), 64, on_snapshot);
    markers_sub_ = nh.subscribe<visualization_msgs::MarkerArray>(topics_.markers(), 64, on_markers);
  }
  bool connected() const {
    return snapshot_sub_.getNumPublishers() > 0 && markers_sub_.getNumPublishers() > 0;
  }
  bool hasSnapshot(const ::ros::Time& stamp) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return snapshots_.count(stamp) > 0;
  }
  nlohmann::json snapshot(const ::ros::Time& stamp) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return snapshots_.at(stamp);
  }
  bool hasMarkers(const ::ros::Time& stamp) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return markers_.count(stamp) > 0;
  }
  visualization_msgs::MarkerArray::ConstPtr markers(const ::ros::Time& stamp) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return markers_.at(stamp);
  }
  static ::ros::Time stampOf(const nlohmann::json& document) {
    return {document.at("stamp").at("sec").get<std::uint32_t>(),
            document.at("stamp").at("nsec").get<std::uint32_t>()};
  }

 private:
  AnchorlabTopics topics_;
  ::ros::Subscriber snapshot_sub_, markers_sub_;
  mutable std::mutex mutex_;
  std::map<::ros::Time, nlohmann::json> snapshots_;
  std::map<::ros::Time, visualization_msgs::MarkerArray::ConstPtr> markers_;
};

/// A client of the node's annotation protocol speaking raw JSON, as any ROS tool could.
class AnnotationClient {
 public:
  explicit AnnotationClient(AnchorlabTopics topics = {}) : topics_(std::move(topics)) {
    ::ros::NodeHandle nh;
    requests_ = nh.advertise<std_msgs::String>(topics_.request(), 4);
    const boost::function<void(const std_msgs::String::ConstPtr&)> on_reply =
        [this](const std_msgs::String::ConstPtr& m) {
          const nlohmann::json reply = nlohmann::json::parse(m->data);
          const std::lock_guard<std::mutex> lock(mutex_);
          replies_[reply.at("id").get<std::uint64_t>()] = reply;
        };
    replies_sub_ = nh.subscribe<std_msgs::String>(topics_.reply(), 16, on_reply);
  }
  bool connected() const {
    return requests_.getNumSubscribers() > 0 && replies_sub_.getNumPublishers() > 0;
  }
  void send(const nlohmann::json& request) { sendText(request.dump()); }
  /// Any bytes on the request topic, as a hostile or broken node might send them.
  void sendText(const std::string& text) {
    std_msgs::String message;
    message.data = text;
    requests_.publish(message);
  }
  bool hasReply(std::uint64_t id) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return replies_.count(id) > 0;
  }
  nlohmann::json reply(std::uint64_t id) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return replies_.at(id);
  }

 private:
  AnchorlabTopics topics_;
  ::ros::Publisher requests_;
  ::ros::Subscriber replies_sub_;
  mutable std::mutex mutex_;
  std::map<std::uint64_t, nlohmann::json> replies_;
};

/// The texts of a marker array's id markers that are shown ("cup-1", "block-1 (tracked)").
inline std::set<std::string> shownIds(const visualization_msgs::MarkerArray& markers) {
  std::set<std::string> ids;
  for (const visualization_msgs::Marker& m : markers.markers) {
    if (m.ns == "ids" && m.action == visualization_msgs::Marker::ADD) {
      ids.insert(m.text);
    }
  }
  return ids;
}

}  // namespace anchorlab::ros::test
