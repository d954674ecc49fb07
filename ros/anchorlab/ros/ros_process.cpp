#include <chrono>
#include <mutex>
#include <thread>

#include <ros/ros.h>

#include <anchorlab/ros/ros_process.hpp>

namespace anchorlab::ros {

void initRosOnce() {
  static std::once_flag once;
  std::call_once(once, [] {
    int argc = 0;
    ::ros::init(argc, nullptr, "anchorlab",
                ::ros::init_options::AnonymousName | ::ros::init_options::NoSigintHandler |
                    ::ros::init_options::NoRosout);
  });
}

void watchMaster(const std::atomic<bool>& stopping, const std::function<void()>& on_master_up,
                 const std::function<void(bool up)>& after_check) {
  bool master_up = false;
  while (!stopping) {
    const bool up = ::ros::master::check();
    if (up && !master_up) {
      on_master_up();
    }
    master_up = up;
    after_check(up);
    // In short sleeps, so stopping is noticed within 0.1 s.
    for (int i = 0; i < 5 && !stopping; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
}

}  // namespace anchorlab::ros
