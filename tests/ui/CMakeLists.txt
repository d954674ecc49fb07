# Widget tests of anchorlab_ui. They need no display: CTest runs them on Qt's offscreen platform
# (DESIGN.md §2 "Headless"), and ui_test_main.cpp defaults to it when run by hand.
if(NOT TARGET GTest::gtest)
  find_package(GTest REQUIRED)
endif()

add_executable(anchorlab_ui_tests
  ui_test_main.cpp
  anchor_table_model_test.cpp
  event_log_model_test.cpp
  anchor_thumbnails_test.cpp
  replay_controller_test.cpp
  main_window_test.cpp
  camera_view_test.cpp
  map_view_test.cpp
  timeline_widget_test.cpp
  scene_builder_test.cpp
  scene_view_test.cpp
  snapshot_history_test.cpp
  pipeline_status_test.cpp
  monitoring_window_test.cpp
  annotation_test.cpp
  training_dialog_test.cpp
)
# The scene tests look at the builder's VTK camera and props.
target_link_libraries(anchorlab_ui_tests PRIVATE anchorlab_ui anchorlab_reasoning GTest::gtest Qt5::Test
                                                 VTK::RenderingCore anchorlab_warnings)
# The training dialog's tests write stores of generated labelled pairs.
target_link_libraries(anchorlab_ui_tests PRIVATE anchorlab_test_support)
# Four shards of the cases (gtest's GTEST_SHARD_INDEX), so that CTest runs them side by side:
# one process for all of them was the suite's longest test (216 s under load).
set(ui_shards 4)
math(EXPR last_ui_shard "${ui_shards} - 1")
foreach(shard RANGE ${last_ui_shard})
  add_test(NAME ui_tests_${shard} COMMAND anchorlab_ui_tests)
  set_tests_properties(ui_tests_${shard} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;QT_QPA_OFFSCREEN_NO_GLX=1;GTEST_TOTAL_SHARDS=${ui_shards};GTEST_SHARD_INDEX=${shard}"
    LABELS "ui")
endforeach()

# Tests that render with OpenGL: they need a display (Xvfb will do), so they carry the label
# "gl", which packaging/test.sh leaves out without DISPLAY; without GL they skip.
add_executable(anchorlab_ui_gl_tests
  gl_test_main.cpp
  scene_view_gl_test.cpp
)
target_link_libraries(anchorlab_ui_gl_tests PRIVATE anchorlab_ui anchorlab_reasoning GTest::gtest
                                                    Qt5::Test anchorlab_warnings)
add_test(NAME ui_gl_tests COMMAND anchorlab_ui_gl_tests)
# The suite's environment sets the offscreen platform for every test; this one needs the display.
set_tests_properties(ui_gl_tests PROPERTIES
  ENVIRONMENT "QT_QPA_PLATFORM=xcb;QT_QPA_OFFSCREEN_NO_GLX="
  LABELS "gl")
