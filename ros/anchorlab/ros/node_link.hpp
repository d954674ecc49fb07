#pragma once

#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <ros/ros.h>
#include <std_msgs/Header.h>
#include <std_msgs/String.h>

#include <anchorlab/pipeline/annotation_protocol.hpp>
#include <anchorlab/pipeline/request_gate.hpp>
#include <anchorlab/pipeline/snapshot.hpp>
#include <anchorlab/ros/anchorlab_topics.hpp>

namespace anchorlab::ros {

/// The `anchorlab ros` node's side of its topics: publishes each snapshot as markers, particles
/// and a JSON document, and receives annotation requests, which the node's loop takes between
/// frames and answers with reply(). Callbacks need a spinner on the global queue (a
/// RosTopicSource has one). Publishing is from the node's loop only.
class NodeLink {
 public:
  /// Advertises at once (initRosOnce first).
  explicit NodeLink(AnchorlabTopics topics);

  /// Advertises and subscribes again: after a master restart the new master knows nothing of
  /// the old registrations.
  void advertise();
  /// The snapshot on all three topics; the JSON document also gets `header`'s stamp
  /// ({"sec", "nsec"}) and frame id, which is how a monitor pairs it with images and particles.
  /// A snapshot in the frame of a support found from the data ("table") also puts that frame on
  /// /tf, below `camera_frame_id` (the cloud's frame id), so RViz can place its markers.
  void publish(const pipeline::Snapshot& snapshot, const std_msgs::Header& header,
               const std::string& camera_frame_id = "");
  /// Requests received since the last call, oldest first.
  std::vector<pipeline::AnnotationRequest> takeRequests();
  void reply(const pipeline::AnnotationReply& reply);
  /// Requests refused since the last call (pipeline::RequestGate: too big, too deep, not UTF-8,
  /// not valid against the schema, over the publisher's rate, or the queue full), one line
  /// each, the first 8 and then one line counting the rest.
  std::vector<std::string> takeWarnings();
  /// Requests refused since the start.
  std::size_t refusedRequests() {
    const std::lock_guard<std::mutex> lock(mutex_);
    return gate_.refusedCount() + queue_full_;
  }

 private:
  void onRequest(const ::ros::MessageEvent<const std_msgs::String>& event);
  void warn(const std::string& line);

  /// Requests waiting for the node's loop at most, and warning lines kept between two takes.
  static constexpr std::size_t kMaxPending = 64;
  static constexpr std::size_t kMaxWarnings = 8;

  AnchorlabTopics topics_;
  std::unique_ptr<::ros::NodeHandle> handle_;
  ::ros::Publisher markers_;
  ::ros::Publisher tf_;
  ::ros::Publisher particles_;
  ::ros::Publisher snapshot_;
  ::ros::Publisher reply_;
  ::ros::Subscriber requests_;
  std::mutex mutex_;
  std::deque<pipeline::AnnotationRequest> pending_;
  std::vector<std::string> warnings_;
  std::size_t unsaid_warnings_ = 0;
  std::size_t queue_full_ = 0;
  pipeline::RequestGate gate_;
};

}  // namespace anchorlab::ros
