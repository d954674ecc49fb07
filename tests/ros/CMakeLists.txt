# ROS parts (anchorlab_ros): message conversion and rosbag record / replay; only where the
# ROS packages were found.
if(NOT TARGET anchorlab_ros)
  return()
endif()
add_executable(anchorlab_ros_tests
  kinect2_messages_test.cpp
  rosbag_test.cpp
)
target_link_libraries(anchorlab_ros_tests PRIVATE anchorlab_ros anchorlab_core GTest::gtest_main
                                                  anchorlab_warnings)
gtest_discover_tests(anchorlab_ros_tests PROPERTIES LABELS "ros")
