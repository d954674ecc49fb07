#include <chrono>

#include <boost/function.hpp>
#include <sensor_msgs/PointCloud2.h>
#include <visualization_msgs/MarkerArray.h>

#include <anchorlab/common/error.hpp>
#include <anchorlab/pipeline/snapshot_json.hpp>
#include <anchorlab/ros/anchor_markers.hpp>
#include <anchorlab/ros/camera_pose.hpp>
#include <anchorlab/ros/node_link.hpp>

namespace anchorlab::ros {

NodeLink::NodeLink(AnchorlabTopics topics) : topics_(std::move(topics)) {
  handle_ = std::make_unique<::ros::NodeHandle>();
  advertise();
}

void NodeLink::advertise() {
  // Drop the old registrations first: roscpp hands out the existing publication for a topic
  // still advertised, without telling the (new) master about it.
  markers_ = {};
  tf_ = {};
  particles_ = {};
  snapshot_ = {};
  reply_ = {};
  requests_ = {};
  ::ros::NodeHandle& nh = *handle_;
  markers_ = nh.advertise<visualization_msgs::MarkerArray>(topics_.markers(), 4);
  tf_ = nh.advertise<tf2_msgs::TFMessage>("/tf", 16);
  particles_ = nh.advertise<sensor_msgs::PointCloud2>(topics_.particles(), 4);
  snapshot_ = nh.advertise<std_msgs::String>(topics_.snapshot(), 8);
  reply_ = nh.advertise<std_msgs::String>(topics_.reply(), 16);
  // An explicit boost::function: roscpp's overloads, given a lambda, pick one that never
  // delivers (see RosTopicSource).
  // A MessageEvent, to know which node sent each request (the rate is per publisher).
  const boost::function<void(const ::ros::MessageEvent<const std_msgs::String>&)> on_request =
      [this](const ::ros::MessageEvent<const std_msgs::String>& event) { onRequest(event); };
  requests_ = nh.subscribe<std_msgs::String>(topics_.request(), 16, on_request);
}

void NodeLink::publish(const pipeline::Snapshot& snapshot, const std_msgs::Header& header,
                       const std::string& camera_frame_id) {
  if (snapshot.view && snapshot.view->target_frame == "table" && !camera_frame_id.empty() &&
      camera_frame_id != header.frame_id) {
    tf_.publish(supportFrameMessage(snapshot.view->camera_to_target, "table", header.stamp,
                                    camera_frame_id));
  }
  // Particles first: a monitor that has the document waits for its particles, not the other
  // way round.
  particles_.publish(particleCloud(snapshot, header));
  markers_.publish(anchorMarkers(snapshot, header));
  nlohmann::json document = pipeline::liveSnapshotJson(snapshot);
  document["stamp"] = {{"sec", header.stamp.sec}, {"nsec", header.stamp.nsec}};
  document["frame_id"] = header.frame_id;
  std_msgs::String message;
  message.data = document.dump();
  snapshot_.publish(message);
}

void NodeLink::onRequest(const ::ros::MessageEvent<const std_msgs::String>& event) {
  const std::lock_guard<std::mutex> lock(mutex_);
  const double now_s = std::chrono::duration<double>(
                           std::chrono::steady_clock::now().time_since_epoch())
                           .count();
  std::string refusal;
  std::optional<pipeline::AnnotationRequest> request = gate_.admit(
      event.getMessage()->data, event.getPublisherName(), now_s, topics_.request(), refusal);
  if (!request) {
    warn(refusal);
  } else if (pending_.size() >= kMaxPending) {
    ++queue_full_;
    warn(topics_.request() + ": " + std::to_string(kMaxPending) +
         " requests already wait for the next frame; dropped one from " +
         event.getPublisherName());
  } else {
    pending_.push_back(std::move(*request));
  }
}

void NodeLink::warn(const std::string& line) {
  // A flood of bad requests must not become a flood of lines: the first few are said, the rest
  // counted.
  if (warnings_.size() < kMaxWarnings) {
    warnings_.push_back(line);
  } else {
    ++unsaid_warnings_;
  }
}

std::vector<pipeline::AnnotationRequest> NodeLink::takeRequests() {
  const std::lock_guard<std::mutex> lock(mutex_);
  std::vector<pipeline::AnnotationRequest> taken(pending_.begin(), pending_.end());
  pending_.clear();
  return taken;
}

void NodeLink::reply(const pipeline::AnnotationReply& reply) {
  std_msgs::String message;
  message.data = pipeline::replyJson(reply).dump();
  reply_.publish(message);
}

std::vector<std::string> NodeLink::takeWarnings() {
  const std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> taken;
  taken.swap(warnings_);
  if (unsaid_warnings_ > 0) {
    taken.push_back(topics_.request() + ": " + std::to_string(unsaid_warnings_) +
                    " more requests refused");
    unsaid_warnings_ = 0;
  }
  return taken;
}

}  // namespace anchorlab::ros
