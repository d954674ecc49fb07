#pragma once

namespace anchorlab::ros {

/// ros::init for this process, once: an anonymous node "anchorlab", without ROS's SIGINT
/// handler (the application owns its signals) and without rosout. Every part of anchorlab_ros
/// that talks to a master calls it first; the master's address (ROS_MASTER_URI) is read here,
/// once per process.
void initRosOnce();

}  // namespace anchorlab::ros
