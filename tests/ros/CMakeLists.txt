# ROS parts (anchorlab_ros): message conversion and rosbag record / replay; only where the
# ROS packages were found.
if(NOT TARGET anchorlab_ros)
  return()
endif()
add_executable(anchorlab_ros_tests
  stamp_synchronizer_test.cpp
  kinect2_messages_test.cpp
  rosbag_test.cpp
  message_layout_test.cpp
  anchor_markers_test.cpp
)
target_link_libraries(anchorlab_ros_tests PRIVATE anchorlab_ros anchorlab_core GTest::gtest_main
                                                  anchorlab_warnings)
target_compile_definitions(anchorlab_ros_tests PRIVATE ANCHORLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(anchorlab_ros_tests PROPERTIES LABELS "ros")

# A real roscore on a free loopback port and `rosbag play` as the camera: a process of its own,
# since ROS reads the master's address once per process.
add_executable(anchorlab_ros_live_tests ros_topic_source_test.cpp)
target_link_libraries(anchorlab_ros_live_tests PRIVATE anchorlab_ros anchorlab_core
                                                       GTest::gtest_main anchorlab_warnings)
add_test(NAME ros_live COMMAND anchorlab_ros_live_tests)
set_tests_properties(ros_live PROPERTIES LABELS "ros" TIMEOUT 300)

# `anchorlab ros` as a process of its own with this test as its camera and listener, on a real
# roscore that is killed and restarted half way.
add_executable(anchorlab_ros_node_tests ros_node_test.cpp)
target_link_libraries(anchorlab_ros_node_tests PRIVATE anchorlab_ros anchorlab_core
                                                       GTest::gtest_main anchorlab_warnings)
find_program(ANCHORLAB_ROS_TEST_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
target_compile_definitions(anchorlab_ros_node_tests
                           PRIVATE ANCHORLAB_BINARY="$<TARGET_FILE:anchorlab>"
                                   ANCHORLAB_PYTHON3="${ANCHORLAB_ROS_TEST_PYTHON3}"
                                   ANCHORLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(anchorlab_ros_node_tests anchorlab)
add_test(NAME ros_node COMMAND anchorlab_ros_node_tests)
set_tests_properties(ros_node PROPERTIES LABELS "ros" TIMEOUT 600)

# Monitor mode: the window (offscreen) and `anchorlab ros` as two processes on one roscore.
add_executable(anchorlab_ros_monitor_tests monitor_test.cpp ${PROJECT_SOURCE_DIR}/tests/ui/ui_test_main.cpp)
target_link_libraries(anchorlab_ros_monitor_tests PRIVATE anchorlab_ros anchorlab_ui anchorlab_core
                                                          GTest::gtest Qt5::Test anchorlab_warnings)
target_compile_definitions(anchorlab_ros_monitor_tests
                           PRIVATE ANCHORLAB_BINARY="$<TARGET_FILE:anchorlab>")
add_dependencies(anchorlab_ros_monitor_tests anchorlab)
add_test(NAME ros_monitor COMMAND anchorlab_ros_monitor_tests)
set_tests_properties(ros_monitor PROPERTIES LABELS "ros" TIMEOUT 600
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QT_QPA_OFFSCREEN_NO_GLX=1")

# Recording live topics (BagRecorder), with its own roscore: a process of its own for the same
# reason.
add_executable(anchorlab_ros_recorder_tests bag_recorder_test.cpp)
target_link_libraries(anchorlab_ros_recorder_tests PRIVATE anchorlab_ros anchorlab_core
                                                           GTest::gtest_main anchorlab_warnings)
add_test(NAME ros_recorder COMMAND anchorlab_ros_recorder_tests)
set_tests_properties(ros_recorder PROPERTIES LABELS "ros" TIMEOUT 300)

anchorlab_scale_test_timeouts()
