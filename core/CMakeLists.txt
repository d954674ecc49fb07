# anchorlab_core: the algorithms. No Qt, no VTK, no ROS (DESIGN.md §4.1): only the libraries
# linked below, so an include of anything else fails to build.

# The shipped defaults and the built-in percept sequence are compiled in, so the binary works
# from any directory and installed or not.
include(${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake)
anchorlab_embed_text(${PROJECT_SOURCE_DIR}/resources/config/anchorlab.yaml
                     ${CMAKE_CURRENT_BINARY_DIR}/embedded_default_config.cpp
                     anchorlab::config::detail kDefaultConfigText)
anchorlab_embed_text(${PROJECT_SOURCE_DIR}/resources/sequences/tabletop.jsonl
                     ${CMAKE_CURRENT_BINARY_DIR}/embedded_builtin_sequence.cpp
                     anchorlab::pipeline::detail kBuiltinSequenceText)
# The schemas of what arrives from outside and is checked before use (common/json_schema).
anchorlab_embed_text(${PROJECT_SOURCE_DIR}/resources/schemas/annotation-request.schema.json
                     ${CMAKE_CURRENT_BINARY_DIR}/embedded_annotation_request_schema.cpp
                     anchorlab::detail kAnnotationRequestSchemaText)
anchorlab_embed_text(${PROJECT_SOURCE_DIR}/resources/schemas/run-report.schema.json
                     ${CMAKE_CURRENT_BINARY_DIR}/embedded_run_report_schema.cpp
                     anchorlab::detail kRunReportSchemaText)
# The shipped scenarios, addressable by name (sim/builtin_scenarios.cpp).
set(ANCHORLAB_BUILTIN_SCENARIOS simple-occlusion moving-occluded unexpected-reveal shell-game apple-skin
    hard-cases)
set(ANCHORLAB_SCENARIO_SOURCES)
foreach(name IN LISTS ANCHORLAB_BUILTIN_SCENARIOS)
  string(REPLACE "-" "_" symbol "${name}")
  anchorlab_embed_text(${PROJECT_SOURCE_DIR}/resources/scenarios/${name}.json
                       ${CMAKE_CURRENT_BINARY_DIR}/embedded_scenario_${symbol}.cpp
                       anchorlab::sim::detail kScenario_${symbol})
  list(APPEND ANCHORLAB_SCENARIO_SOURCES ${CMAKE_CURRENT_BINARY_DIR}/embedded_scenario_${symbol}.cpp)
endforeach()
# The shipped trained matcher, when models/matcher/default.yml exists (pipeline/matcher_choice).
set(ANCHORLAB_DEFAULT_MODEL ${PROJECT_SOURCE_DIR}/models/matcher/default.yml)
# Adding or removing the model changes the folder, which re-runs this configuration.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/models/matcher)
set(ANCHORLAB_EMPTY_TEXT ${CMAKE_CURRENT_BINARY_DIR}/empty.txt)
file(WRITE ${ANCHORLAB_EMPTY_TEXT} "")
if(EXISTS ${ANCHORLAB_DEFAULT_MODEL})
  set(model_text ${ANCHORLAB_DEFAULT_MODEL})
else()
  set(model_text ${ANCHORLAB_EMPTY_TEXT})
endif()
if(EXISTS ${ANCHORLAB_DEFAULT_MODEL}.meta.json)
  set(sidecar_text ${ANCHORLAB_DEFAULT_MODEL}.meta.json)
else()
  set(sidecar_text ${ANCHORLAB_EMPTY_TEXT})
endif()
anchorlab_embed_text(${model_text} ${CMAKE_CURRENT_BINARY_DIR}/embedded_default_model.cpp
                     anchorlab::pipeline::detail kDefaultModelText)
anchorlab_embed_text(${sidecar_text} ${CMAKE_CURRENT_BINARY_DIR}/embedded_default_model_sidecar.cpp
                     anchorlab::pipeline::detail kDefaultModelSidecarText)
# The shipped feature classifier, when models/classifier/default.yml exists
# (classification/classifier_choice).
set(ANCHORLAB_DEFAULT_CLASSIFIER ${PROJECT_SOURCE_DIR}/models/classifier/default.yml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/models/classifier)
set(classifier_text ${ANCHORLAB_EMPTY_TEXT})
set(classifier_sidecar_text ${ANCHORLAB_EMPTY_TEXT})
if(EXISTS ${ANCHORLAB_DEFAULT_CLASSIFIER} AND EXISTS ${ANCHORLAB_DEFAULT_CLASSIFIER}.meta.json)
  set(classifier_text ${ANCHORLAB_DEFAULT_CLASSIFIER})
  set(classifier_sidecar_text ${ANCHORLAB_DEFAULT_CLASSIFIER}.meta.json)
endif()
anchorlab_embed_text(${classifier_text} ${CMAKE_CURRENT_BINARY_DIR}/embedded_default_classifier.cpp
                     anchorlab::classification::detail kDefaultClassifierText)
anchorlab_embed_text(${classifier_sidecar_text}
                     ${CMAKE_CURRENT_BINARY_DIR}/embedded_default_classifier_sidecar.cpp
                     anchorlab::classification::detail kDefaultClassifierSidecarText)
configure_file(anchorlab/common/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)

add_library(anchorlab_core STATIC
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_default_config.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_builtin_sequence.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/version.cpp
  ${ANCHORLAB_SCENARIO_SOURCES}
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_default_model.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_default_model_sidecar.cpp
  anchorlab/pipeline/matcher_choice.cpp
  anchorlab/common/atomic_file.cpp
  anchorlab/common/json_text.cpp
  anchorlab/common/bounded_json.cpp
  anchorlab/common/json_schema.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_annotation_request_schema.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_run_report_schema.cpp
  anchorlab/common/model_file.cpp
  anchorlab/common/utc_time.cpp
  anchorlab/common/file_storage_check.cpp
  anchorlab/config/config.cpp
  anchorlab/config/stage_params.cpp
  anchorlab/config/segmentation_params_reader.cpp
  anchorlab/anchoring/color_histogram.cpp
  anchorlab/anchoring/color_grounding.cpp
  anchorlab/anchoring/similarity.cpp
  anchorlab/anchoring/observation_features.cpp
  anchorlab/anchoring/anchor.cpp
  anchorlab/anchoring/permanent_world_model.cpp
  anchorlab/anchoring/motion_model.cpp
  anchorlab/anchoring/anchor_expectations.cpp
  anchorlab/anchoring/matcher.cpp
  anchorlab/anchoring/rule_matcher.cpp
  anchorlab/anchoring/learned_matcher.cpp
  anchorlab/anchoring/additive_intersection_svm.cpp
  anchorlab/anchoring/svm_matcher.cpp
  anchorlab/anchoring/mlp_matcher.cpp
  anchorlab/anchoring/knn_matcher.cpp
  anchorlab/anchoring/normal_bayes_matcher.cpp
  anchorlab/anchoring/matcher_io.cpp
  anchorlab/anchoring/global_assignment.cpp
  anchorlab/anchoring/anchoring_system.cpp
  anchorlab/learning/labelled_pair.cpp
  anchorlab/learning/matcher_trainer.cpp
  anchorlab/learning/training_run.cpp
  anchorlab/learning/label_store.cpp
  anchorlab/learning/label_store_schema.cpp
  anchorlab/learning/label_store_csv.cpp
  anchorlab/learning/label_store_class_labels.cpp
  anchorlab/learning/oracle_labeller.cpp
  anchorlab/learning/decision_kind.cpp
  anchorlab/learning/mean_similarity_baseline.cpp
  anchorlab/learning/decision_boundary.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_default_classifier.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_default_classifier_sidecar.cpp
  anchorlab/classification/segment_patch.cpp
  anchorlab/classification/segment_features.cpp
  anchorlab/classification/feature_classifier.cpp
  anchorlab/classification/classifier_io.cpp
  anchorlab/classification/classifier_trainer.cpp
  anchorlab/classification/novelty_model.cpp
  anchorlab/classification/simulated_segments.cpp
  anchorlab/classification/segment_directory.cpp
  anchorlab/classification/dnn_classifier.cpp
  anchorlab/classification/fallback_classifier.cpp
  anchorlab/classification/classifier_choice.cpp
  anchorlab/pipeline/percept_sequence.cpp
  anchorlab/pipeline/builtin_sequence.cpp
  anchorlab/pipeline/frame_view.cpp
  anchorlab/pipeline/snapshot.cpp
  anchorlab/pipeline/class_labels.cpp
  anchorlab/pipeline/replay_runner.cpp
  anchorlab/pipeline/sequence_source.cpp
  anchorlab/pipeline/scenario_source.cpp
  anchorlab/pipeline/perceiving_source.cpp
  anchorlab/pipeline/prefetching_frame_source.cpp
  anchorlab/pipeline/anchor_json.cpp
  anchorlab/pipeline/snapshot_json.cpp
  anchorlab/pipeline/annotation_protocol.cpp
  anchorlab/pipeline/request_gate.cpp
  anchorlab/pipeline/run_stats_log.cpp
  anchorlab/pipeline/annotation_session.cpp
  anchorlab/pipeline/run_report.cpp
  anchorlab/pipeline/hidden_object_log.cpp
  anchorlab/pipeline/min_cost_assignment.cpp
  anchorlab/pipeline/tracking_metrics.cpp
  anchorlab/pipeline/truth_region.cpp
  anchorlab/pipeline/mot_export.cpp
  anchorlab/sim/scene.cpp
  anchorlab/sim/camera.cpp
  anchorlab/sim/ray_geometry.cpp
  anchorlab/sim/noise_source.cpp
  anchorlab/sim/renderer.cpp
  anchorlab/sim/oracle_segmenter.cpp
  anchorlab/perception/attribute_extractor.cpp
  anchorlab/perception/segmentation_quality.cpp
  anchorlab/perception/perception_pipeline.cpp
  anchorlab/perception/segmenter.cpp
  anchorlab/perception/support_surface.cpp
  anchorlab/perception/workspace_tracker.cpp
  anchorlab/sim/scenario.cpp
  anchorlab/sim/scenario_actions.cpp
  anchorlab/sim/scenario_timeline.cpp
  anchorlab/sim/timeline_compiler.cpp
  anchorlab/sim/timeline_actions.cpp
  anchorlab/sim/scenario_player.cpp
  anchorlab/sim/builtin_scenarios.cpp
  anchorlab/sim/scenario_variants.cpp
  anchorlab/sim/shell_game_generator.cpp
  anchorlab/sim/scenario_frame_source.cpp
  anchorlab/sim/generated_games_source.cpp
)
add_library(anchorlab::core ALIAS anchorlab_core)
target_include_directories(anchorlab_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(anchorlab_core
  PUBLIC Eigen3::Eigen anchorlab_opencv nlohmann_json::nlohmann_json yaml-cpp
  PRIVATE SQLite::SQLite3 anchorlab_warnings)
set_target_properties(anchorlab_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# anchorlab_cloud: frames as PCL clouds. PCL templates are instantiated here only, so they do not
# spread through the rest of the build.
add_library(anchorlab_cloud STATIC
  anchorlab/cloud/organized_cloud.cpp
  anchorlab/cloud/sequence_layout.cpp
  anchorlab/cloud/frame_file_names.cpp
  anchorlab/cloud/intrinsics_estimate.cpp
  anchorlab/cloud/pcd_frame_file.cpp
  anchorlab/cloud/pcd_sequence_writer.cpp
  anchorlab/cloud/pcd_sequence_source.cpp
  anchorlab/cloud/segment_support.cpp
  anchorlab/cloud/surface_normals.cpp
  anchorlab/cloud/organized_segmenter.cpp
  anchorlab/cloud/organized_plane_finder.cpp
  anchorlab/cloud/naive_segmenter.cpp)
target_link_libraries(anchorlab_cloud PUBLIC anchorlab_core anchorlab_pcl PRIVATE anchorlab_warnings)

# anchorlab_reasoning: the embedded SWI-Prolog and the DDC reasoner on it; the only target that
# includes SWI-Prolog.h. The bootstrap predicates are compiled in.
anchorlab_embed_text(${CMAKE_CURRENT_SOURCE_DIR}/anchorlab/reasoning/prolog_bootstrap.pl
                     ${CMAKE_CURRENT_BINARY_DIR}/embedded_prolog_bootstrap.cpp
                     anchorlab::reasoning::detail kPrologBootstrapText)
anchorlab_embed_text(${CMAKE_CURRENT_SOURCE_DIR}/anchorlab/reasoning/ddc_model.pl
                     ${CMAKE_CURRENT_BINARY_DIR}/embedded_ddc_model.cpp
                     anchorlab::reasoning::detail kDdcModelText)
anchorlab_embed_text(${CMAKE_CURRENT_SOURCE_DIR}/anchorlab/reasoning/ddc_distributions.pl
                     ${CMAKE_CURRENT_BINARY_DIR}/embedded_ddc_distributions.cpp
                     anchorlab::reasoning::detail kDdcDistributionsText)
anchorlab_embed_text(${CMAKE_CURRENT_SOURCE_DIR}/anchorlab/reasoning/ddc_compile.pl
                     ${CMAKE_CURRENT_BINARY_DIR}/embedded_ddc_compile.cpp
                     anchorlab::reasoning::detail kDdcCompileText)
anchorlab_embed_text(${CMAKE_CURRENT_SOURCE_DIR}/anchorlab/reasoning/ddc_particle.pl
                     ${CMAKE_CURRENT_BINARY_DIR}/embedded_ddc_particle.cpp
                     anchorlab::reasoning::detail kDdcParticleText)
anchorlab_embed_text(${CMAKE_CURRENT_SOURCE_DIR}/anchorlab/reasoning/ddc_filter.pl
                     ${CMAKE_CURRENT_BINARY_DIR}/embedded_ddc_filter.cpp
                     anchorlab::reasoning::detail kDdcFilterText)
# The shipped DDC models, loadable as builtin:models/reasoning/NAME.pl
# (reasoning/builtin_models.cpp).
set(ANCHORLAB_REASONING_MODELS anchoring occlusion shell-game)
set(ANCHORLAB_REASONING_MODEL_SOURCES)
foreach(name IN LISTS ANCHORLAB_REASONING_MODELS)
  string(REPLACE "-" "_" symbol "${name}")
  anchorlab_embed_text(${PROJECT_SOURCE_DIR}/models/reasoning/${name}.pl
                       ${CMAKE_CURRENT_BINARY_DIR}/embedded_reasoning_${symbol}.cpp
                       anchorlab::reasoning::detail kReasoningModel_${symbol})
  list(APPEND ANCHORLAB_REASONING_MODEL_SOURCES
       ${CMAKE_CURRENT_BINARY_DIR}/embedded_reasoning_${symbol}.cpp)
endforeach()
add_library(anchorlab_reasoning STATIC
  ${ANCHORLAB_REASONING_MODEL_SOURCES}
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_ddc_filter.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_ddc_compile.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_ddc_particle.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_ddc_distributions.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_prolog_bootstrap.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_ddc_model.cpp
  anchorlab/reasoning/builtin_models.cpp
  anchorlab/reasoning/prolog_engine.cpp
  anchorlab/reasoning/ddc_filter.cpp
  anchorlab/reasoning/ddc_foreign.cpp
  anchorlab/pipeline/ddc_reasoner.cpp)
target_link_libraries(anchorlab_reasoning PUBLIC anchorlab_core PRIVATE swipl::libswipl
                      anchorlab_warnings)
