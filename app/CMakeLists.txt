add_executable(anchorlab
  main.cpp
  app_options.cpp
  perception_inputs.cpp
  reasoning_inputs.cpp
  query_printer.cpp
  eval_perception_command.cpp
  eval_reasoning_command.cpp
  eval_tracking_command.cpp
  scenario_play.cpp
  tracking_tables.cpp
  run_command.cpp
  config_command.cpp
  label_command.cpp
  labels_command.cpp
  train_command.cpp
  boundary_command.cpp
  record_command.cpp
  generate_command.cpp
  train_classifier_command.cpp
  gui_command.cpp
)
# The ROS inputs (--bag, export) where anchorlab_ros was built; a stand-in that says so otherwise.
if(TARGET anchorlab_ros)
  target_sources(anchorlab PRIVATE ros_inputs.cpp ros_node_command.cpp)
  target_link_libraries(anchorlab PRIVATE anchorlab_ros)
else()
  target_sources(anchorlab PRIVATE ros_inputs_missing.cpp)
endif()
target_link_libraries(anchorlab PRIVATE anchorlab_core anchorlab_cloud anchorlab_reasoning anchorlab_ui Qt5::Widgets
                      anchorlab_warnings)
install(TARGETS anchorlab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/packaging/anchorlab.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/anchorlab.metainfo.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo RENAME org.anchorlab.anchorlab.metainfo.xml)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/anchorlab.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
