# anchorlab_ui: Qt widgets and the controllers that drive anchorlab_core from the GUI
# (DESIGN.md §2). No algorithm lives here.

# The 3-D view: plain VTK actors in a QVTKOpenGLNativeWidget (DESIGN.md §4.17), only the modules
# it uses. RenderingFreeType draws the anchor labels; RenderingOpenGL2 supplies the OpenGL
# classes behind the abstract mappers and renderers, registered by vtk_module_autoinit below.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel RenderingCore RenderingOpenGL2 RenderingFreeType InteractionStyle
  GUISupportQt)

add_library(anchorlab_ui STATIC
  anchorlab/ui/snapshot_types.cpp
  anchorlab/ui/anchor_palette.cpp
  anchorlab/ui/anchor_trails.cpp
  anchorlab/ui/replay_worker.cpp
  anchorlab/ui/worker_base.cpp
  anchorlab/ui/monitor_worker.cpp
  anchorlab/ui/replay_controller.cpp
  anchorlab/ui/anchor_table_model.cpp
  anchorlab/ui/event_log_model.cpp
  anchorlab/ui/elided_label.cpp
  anchorlab/ui/label_layout.cpp
  anchorlab/ui/camera_view.cpp
  anchorlab/ui/relation_texts.cpp
  anchorlab/ui/map_view.cpp
  anchorlab/ui/timeline_widget.cpp
  anchorlab/ui/snapshot_history.cpp
  anchorlab/ui/pipeline_status.cpp
  anchorlab/ui/source_request.cpp
  anchorlab/ui/window_settings.cpp
  anchorlab/ui/query_panel.cpp
  anchorlab/ui/shortcuts_dialog.cpp
  anchorlab/ui/main_window.cpp
  anchorlab/ui/poly_actor.cpp
  anchorlab/ui/scene_builder.cpp
  anchorlab/ui/scene_camera.cpp
  anchorlab/ui/scene_view.cpp
  anchorlab/ui/main_window_playback.cpp
  anchorlab/ui/main_window_io.cpp
  anchorlab/ui/anchor_thumbnails.cpp
  anchorlab/ui/annotation_panel.cpp
  anchorlab/ui/main_window_annotation.cpp
  anchorlab/ui/training_job.cpp
  anchorlab/ui/training_results_model.cpp
  anchorlab/ui/training_chart.cpp
  anchorlab/ui/confusion_matrix_view.cpp
  anchorlab/ui/label_store_list.cpp
  anchorlab/ui/training_options.cpp
  anchorlab/ui/training_dialog.cpp
  anchorlab/ui/classifier_training_panel.cpp
)
add_library(anchorlab::ui ALIAS anchorlab_ui)
# The Q_OBJECT headers sit next to their sources, so AUTOMOC finds them without a list.
set_target_properties(anchorlab_ui PROPERTIES AUTOMOC ON)
target_include_directories(anchorlab_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(anchorlab_ui
  PUBLIC anchorlab_core Qt5::Widgets Qt5::Charts
  PRIVATE anchorlab_warnings VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore
          VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle VTK::GUISupportQt)
vtk_module_autoinit(TARGETS anchorlab_ui
  MODULES VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
