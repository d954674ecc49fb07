# anchorlab_ros: kinect2_bridge messages, rosbag record and replay, and (later) the live node.
# ROS stays out of core/ (DESIGN.md §2): this target is built whenever Debian's ROS 1 packages
# are present (packaging/setup.sh installs them); without them the app says it was built
# without ROS.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ANCHORLAB_ROSCPP QUIET IMPORTED_TARGET roscpp)
# Debian 12's rosbag_storage.pc requires a pluginlib.pc that its (ROS 2) pluginlib-dev does not
# ship, so rosbag is found by hand: its headers include pluginlib and class_loader, which Debian
# installs one folder deeper (ament layout), and their ament_index_cpp / rcpputils / rcutils.
find_library(ANCHORLAB_ROSBAG_LIBRARY rosbag)
find_library(ANCHORLAB_ROSBAG_STORAGE_LIBRARY rosbag_storage)
find_library(ANCHORLAB_CONSOLE_BRIDGE_LIBRARY console_bridge)
# What rosbag_storage decompresses chunks with, for the bag check before it reads (bag_structure).
find_library(ANCHORLAB_ROSLZ4_LIBRARY roslz4)
find_library(ANCHORLAB_BZ2_LIBRARY bz2)
find_path(ANCHORLAB_PLUGINLIB_INCLUDE_DIR pluginlib/class_loader.hpp PATH_SUFFIXES pluginlib)
find_path(ANCHORLAB_ROSBAG_INCLUDE_DIR rosbag/bag.h)
if(NOT ANCHORLAB_ROSCPP_FOUND OR NOT ANCHORLAB_ROSBAG_LIBRARY OR NOT ANCHORLAB_ROSBAG_STORAGE_LIBRARY
   OR NOT ANCHORLAB_PLUGINLIB_INCLUDE_DIR OR NOT ANCHORLAB_ROSBAG_INCLUDE_DIR
   OR NOT ANCHORLAB_ROSLZ4_LIBRARY OR NOT ANCHORLAB_BZ2_LIBRARY)
  message(STATUS "anchorlab: ROS 1 (roscpp, rosbag) not found; building without ROS")
  return()
endif()
set(ANCHORLAB_ROS_FOUND ON PARENT_SCOPE)

add_library(anchorlab_ros STATIC
  anchorlab/ros/kinect2_topics.cpp
  anchorlab/ros/kinect2_messages.cpp
  anchorlab/ros/stamp_synchronizer.cpp
  anchorlab/ros/rosbag_source.cpp
  anchorlab/ros/bag_structure.cpp
  anchorlab/ros/message_layout.cpp
  anchorlab/ros/bag_export.cpp
  anchorlab/ros/ros_topic_source.cpp
  anchorlab/ros/ros_process.cpp
  anchorlab/ros/camera_pose.cpp
  anchorlab/ros/anchor_markers.cpp
  anchorlab/ros/node_link.cpp
  anchorlab/ros/monitor_link.cpp
  anchorlab/ros/bag_recorder.cpp
)
add_library(anchorlab::ros ALIAS anchorlab_ros)
target_include_directories(anchorlab_ros PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(anchorlab_ros
  PUBLIC anchorlab_core
  PUBLIC PkgConfig::ANCHORLAB_ROSCPP ${ANCHORLAB_ROSBAG_LIBRARY} ${ANCHORLAB_ROSBAG_STORAGE_LIBRARY}
         ${ANCHORLAB_CONSOLE_BRIDGE_LIBRARY}
  PRIVATE ${ANCHORLAB_ROSLZ4_LIBRARY} ${ANCHORLAB_BZ2_LIBRARY} anchorlab_warnings)
# ROS headers are system headers here: their warnings are not ours.
target_include_directories(anchorlab_ros SYSTEM PUBLIC
  ${ANCHORLAB_PLUGINLIB_INCLUDE_DIR} /usr/include/class_loader /usr/include/ament_index_cpp
  /usr/include/rcpputils /usr/include/rcutils)
