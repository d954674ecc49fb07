#pragma once

#include <atomic>
#include <functional>

namespace anchorlab::ros {

/// ros::init for this process, once: an anonymous node "anchorlab", without ROS's SIGINT
/// handler (the application owns its signals) and without rosout. Every part of anchorlab_ros
/// that talks to a master calls it first; the master's address (ROS_MASTER_URI) is read here,
/// once per process.
void initRosOnce();

/// A watchdog's loop, until `stopping`: twice a second it checks the master, calls
/// `on_master_up` when the master (re)appears — a restarted master knows nothing of earlier
/// registrations — and then `after_check` with whether it is up (to say what is missing).
void watchMaster(const std::atomic<bool>& stopping, const std::function<void()>& on_master_up,
                 const std::function<void(bool up)>& after_check);

}  // namespace anchorlab::ros
