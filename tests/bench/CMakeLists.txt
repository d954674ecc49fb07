# Google Benchmark programs. They are run by hand (or by CI as a separate step), never by CTest:
# timings are not pass/fail tests.
find_package(benchmark REQUIRED)

add_executable(anchorlab_matching_bench matching_bench.cpp)
target_link_libraries(anchorlab_matching_bench PRIVATE anchorlab_test_support benchmark::benchmark
                      anchorlab_warnings)

# Simulator render time per frame (sd and qhd, six objects, one core).
add_executable(anchorlab_render_bench render_bench.cpp)
target_link_libraries(anchorlab_render_bench PRIVATE anchorlab_test_support benchmark::benchmark
                      anchorlab_warnings)

# Recorded sequences: bytes and write / read time per frame, sd and qhd (anchorlab_cloud).
add_executable(anchorlab_pcd_sequence_bench pcd_sequence_bench.cpp)
target_link_libraries(anchorlab_pcd_sequence_bench PRIVATE anchorlab_cloud benchmark::benchmark
                      anchorlab_warnings)

# Perception per stage and in total, sd and qhd, organized vs voxel/RANSAC/k-d tree (issue 4);
# the real Kinect frames of tests/data with the workspace found from the data (issue 17).
add_executable(anchorlab_perception_bench perception_bench.cpp)
target_link_libraries(anchorlab_perception_bench PRIVATE anchorlab_cloud benchmark::benchmark
                      anchorlab_warnings)
target_compile_definitions(anchorlab_perception_bench PRIVATE
                           ANCHORLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# DDC particle filter step time against particles and tracked objects (issue 5).
add_executable(anchorlab_ddc_bench ddc_bench.cpp)
target_link_libraries(anchorlab_ddc_bench PRIVATE anchorlab_reasoning benchmark::benchmark
                      anchorlab_warnings)
# The shell-game case loads models/reasoning/shell-game.pl from the source tree.
target_compile_definitions(anchorlab_ddc_bench PRIVATE ANCHORLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# kinect2_bridge PointCloud2 and images ↔ frames, sd and qhd (issue 8), where ROS is built.
if(TARGET anchorlab_ros)
  add_executable(anchorlab_ros_bench ros_bench.cpp)
  target_link_libraries(anchorlab_ros_bench PRIVATE anchorlab_ros benchmark::benchmark
                        anchorlab_warnings)
  # Stamp → markers through `anchorlab ros` on a real roscore (README "ROS").
  add_executable(anchorlab_ros_latency_bench ros_latency_bench.cpp)
  target_include_directories(anchorlab_ros_latency_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/ros)
  target_link_libraries(anchorlab_ros_latency_bench PRIVATE anchorlab_ros benchmark::benchmark
                        anchorlab_warnings)
  target_compile_definitions(anchorlab_ros_latency_bench
                             PRIVATE ANCHORLAB_BINARY="$<TARGET_FILE:anchorlab>")
  add_dependencies(anchorlab_ros_latency_bench anchorlab)
endif()
