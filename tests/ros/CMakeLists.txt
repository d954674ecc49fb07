# ROS parts (anchorlab_ros): message conversion and rosbag record / replay; only where the
# ROS packages were found.
if(NOT TARGET anchorlab_ros)
  return()
endif()
add_executable(anchorlab_ros_tests
  stamp_synchronizer_test.cpp
  kinect2_messages_test.cpp
  rosbag_test.cpp
)
target_link_libraries(anchorlab_ros_tests PRIVATE anchorlab_ros anchorlab_core GTest::gtest_main
                                                  anchorlab_warnings)
gtest_discover_tests(anchorlab_ros_tests PROPERTIES LABELS "ros")

# A real roscore on a free loopback port and `rosbag play` as the camera: a process of its own,
# since ROS reads the master's address once per process.
add_executable(anchorlab_ros_live_tests ros_topic_source_test.cpp)
target_link_libraries(anchorlab_ros_live_tests PRIVATE anchorlab_ros anchorlab_core
                                                       GTest::gtest_main anchorlab_warnings)
add_test(NAME ros_live COMMAND anchorlab_ros_live_tests)
set_tests_properties(ros_live PROPERTIES LABELS "ros" TIMEOUT 300)
