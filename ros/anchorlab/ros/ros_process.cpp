#include <mutex>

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

}  // namespace anchorlab::ros
