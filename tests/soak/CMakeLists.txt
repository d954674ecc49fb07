# The soak (issue 18, README "Soak"): tests/soak/soak.sh runs it by hand for an hour; ctest
# does not. Its camera needs ROS.
if(ANCHORLAB_ROS_FOUND)
  add_executable(anchorlab_soak_camera soak_camera.cpp)
  target_link_libraries(anchorlab_soak_camera PRIVATE anchorlab_ros anchorlab_core anchorlab_warnings)
endif()

add_executable(anchorlab_soak_reasoner soak_reasoner.cpp)
target_link_libraries(anchorlab_soak_reasoner PRIVATE anchorlab_reasoning anchorlab_core anchorlab_warnings)
