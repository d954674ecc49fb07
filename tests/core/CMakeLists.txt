add_executable(anchorlab_core_tests
  anchoring/similarity_test.cpp
  anchoring/color_histogram_test.cpp
  anchoring/observation_features_test.cpp
  anchoring/permanent_world_model_test.cpp
  anchoring/global_assignment_test.cpp
  anchoring/anchoring_system_test.cpp
  anchoring/motion_model_test.cpp
  anchoring/learned_matchers_test.cpp
  anchoring/matcher_io_test.cpp
  anchoring/matcher_save_kill_test.cpp
  config/config_test.cpp
  learning/matcher_trainer_test.cpp
  learning/training_run_test.cpp
  learning/label_store_test.cpp
  learning/label_store_kill_test.cpp
  learning/label_store_fault_test.cpp
  learning/label_store_class_labels_test.cpp
  learning/decision_kind_test.cpp
  learning/oracle_labeller_test.cpp
  learning/mean_similarity_baseline_test.cpp
  learning/decision_boundary_test.cpp
  pipeline/percept_sequence_test.cpp
  pipeline/run_report_test.cpp
  pipeline/tracking_metrics_test.cpp
  pipeline/min_cost_assignment_test.cpp
  pipeline/truth_region_test.cpp
  pipeline/prefetching_frame_source_test.cpp
  pipeline/mot_export_test.cpp
  pipeline/matcher_choice_test.cpp
  pipeline/annotation_session_test.cpp
  pipeline/annotation_protocol_test.cpp
  pipeline/request_gate_test.cpp
  pipeline/class_labels_test.cpp
  pipeline/run_stats_log_test.cpp
  pipeline/frame_view_test.cpp
  sim/camera_test.cpp
  sim/renderer_test.cpp
  sim/oracle_segmenter_test.cpp
  perception/attribute_extractor_test.cpp
  perception/segmentation_quality_test.cpp
  sim/scenario_test.cpp
  sim/scenario_player_test.cpp
  sim/builtin_scenarios_test.cpp
  sim/shell_game_generator_test.cpp
  common/json_text_test.cpp
  common/bounded_json_test.cpp
  classification/segment_features_test.cpp
  classification/feature_classifier_test.cpp
  classification/segment_directory_test.cpp
  classification/dnn_classifier_test.cpp
  classification/fallback_classifier_test.cpp
  classification/classifier_config_test.cpp
)
target_link_libraries(anchorlab_core_tests PRIVATE anchorlab_test_support GTest::gtest_main
                      anchorlab_warnings)
target_compile_definitions(anchorlab_core_tests PRIVATE
  ANCHORLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(anchorlab_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)
# label_store_test.cpp prepares its files (a newer schema, a foreign database) with the plain
# sqlite3 API, as another tool would.
target_link_libraries(anchorlab_core_tests PRIVATE SQLite::SQLite3)

# PCL-bound tests in their own executable, so PCL's headers stay out of the main test binary.
add_executable(anchorlab_cloud_tests
  cloud/organized_cloud_test.cpp
  cloud/frame_file_names_test.cpp
  cloud/intrinsics_estimate_test.cpp
  cloud/pcd_sequence_writer_test.cpp
  cloud/pcd_sequence_source_test.cpp
  cloud/pcd_sequence_kill_test.cpp
  cloud/pcd_sequence_vanish_test.cpp
  cloud/organized_segmenter_test.cpp
  cloud/perception_pipeline_test.cpp
  cloud/workspace_test.cpp
  cloud/own_classes_test.cpp)
target_link_libraries(anchorlab_cloud_tests PRIVATE anchorlab_cloud GTest::gtest_main anchorlab_warnings)
# The real Kinect frame is read from tests/data (a copy of the project's shared data).
target_compile_definitions(anchorlab_cloud_tests PRIVATE ANCHORLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(anchorlab_cloud_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

# The embedded SWI-Prolog in its own executable: one Prolog runtime per process.
add_executable(anchorlab_reasoning_tests reasoning/prolog_engine_test.cpp reasoning/ddc_model_test.cpp
  reasoning/ddc_distributions_test.cpp reasoning/ddc_filter_test.cpp reasoning/ddc_foreign_test.cpp
  pipeline/ddc_reasoner_test.cpp)
target_link_libraries(anchorlab_reasoning_tests PRIVATE anchorlab_reasoning anchorlab_test_support
                      GTest::gtest_main anchorlab_warnings)
target_compile_definitions(anchorlab_reasoning_tests PRIVATE
  ANCHORLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(anchorlab_reasoning_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

# anchorlab's own Prolog, loaded by Debian's swipl as it is compiled in. The embedded runtime
# prints a syntax error of these files and goes on without the clause, so a broken clause would
# only show as a predicate that fails; here every error or warning fails the test.
find_program(ANCHORLAB_SWIPL swipl)
if(ANCHORLAB_SWIPL)
  set(anchorlab_prolog_dir ${PROJECT_SOURCE_DIR}/core/anchorlab/reasoning)
  add_test(NAME prolog_sources_load_cleanly
    COMMAND ${ANCHORLAB_SWIPL} --on-error=status --on-warning=status -q
            -g "load_files(['${anchorlab_prolog_dir}/prolog_bootstrap.pl', '${anchorlab_prolog_dir}/ddc_model.pl', '${anchorlab_prolog_dir}/ddc_distributions.pl', '${anchorlab_prolog_dir}/ddc_compile.pl', '${anchorlab_prolog_dir}/ddc_particle.pl', '${anchorlab_prolog_dir}/ddc_filter.pl'], []), halt")
  set_tests_properties(prolog_sources_load_cleanly PROPERTIES LABELS core)
endif()
