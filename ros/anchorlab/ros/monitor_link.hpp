#pragma once

#include <memory>
#include <string>
#include <vector>

#include <anchorlab/pipeline/remote_anchoring.hpp>
#include <anchorlab/ros/anchorlab_topics.hpp>
#include <anchorlab/ros/kinect2_topics.hpp>

namespace anchorlab::ros {

/// The window's monitor mode over ROS: a remote `anchorlab ros` node's snapshots, completed with
/// its particles (/anchorlab/particles) and the camera's images and cloud (kinect2_bridge's
/// topics, `camera`) of the same stamp, and annotation requests answered by the node.
///
/// A snapshot waits up to `pairing_wait_s` for its particles and images; after that it is shown
/// without what did not come (a node whose camera this machine cannot see still shows its
/// anchors). Like RosTopicSource, it waits for a master and subscribes again when the master
/// restarts.
class MonitorLink : public pipeline::RemoteAnchoring {
 public:
  MonitorLink(AnchorlabTopics node, Kinect2Topics camera, double pairing_wait_s = 0.5);
  ~MonitorLink() override;

  std::string name() const override;
  std::string status() const override;
  std::vector<std::shared_ptr<const pipeline::Snapshot>> takeSnapshots() override;
  std::vector<std::string> takeWarnings() override;
  pipeline::AnnotationReply ask(pipeline::AnnotationRequest request, double timeout_s) override;

  MonitorLink(const MonitorLink&) = delete;
  MonitorLink& operator=(const MonitorLink&) = delete;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace anchorlab::ros
