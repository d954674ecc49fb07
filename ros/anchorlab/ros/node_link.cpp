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
  const boost::function<void(const std_msgs::String::ConstPtr&)> on_request =
      [this](const std_msgs::String::ConstPtr& message) { onRequest(message); };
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

void NodeLink::onRequest(const std_msgs::String::ConstPtr& message) {
  const std::lock_guard<std::mutex> lock(mutex_);
  try {
    pending_.push_back(
        pipeline::requestFromJson(nlohmann::json::parse(message->data), topics_.request()));
  } catch (const nlohmann::json::exception& e) {
    warnings_.push_back(topics_.request() + ": not JSON: " + e.what());
  } catch (const InputError& e) {
    warnings_.emplace_back(e.what());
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
  return taken;
}

}  // namespace anchorlab::ros
