# Integration tests of the `anchorlab` executable: they run it as a user would and check its
# output files against the JSON Schemas with Debian's python3-jsonschema.
add_executable(anchorlab_make_test_models make_test_models.cpp)
target_link_libraries(anchorlab_make_test_models PRIVATE anchorlab_test_support anchorlab_warnings)

find_program(ANCHORLAB_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT ANCHORLAB_PYTHON3)
  find_program(ANCHORLAB_PYTHON3 python3 REQUIRED)
endif()

# The command line as a user runs it, in six scripts that run in parallel (tests/app/cli_*.sh,
# sharing cli_support.sh), so one slow step fails only its own part and says which.
foreach(part basics default scenarios learning ros perception)
  add_test(NAME app_cli_${part}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_${part}_test.sh
            $<TARGET_FILE:anchorlab> $<TARGET_FILE:anchorlab_make_test_models>
            ${ANCHORLAB_PYTHON3} ${PROJECT_SOURCE_DIR})
  set_tests_properties(app_cli_${part} PROPERTIES LABELS "app" TIMEOUT 600)
endforeach()

add_test(NAME app_cli_generate
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_generate_test.sh
          $<TARGET_FILE:anchorlab> ${ANCHORLAB_PYTHON3} ${PROJECT_SOURCE_DIR})
set_tests_properties(app_cli_generate PROPERTIES LABELS "app" TIMEOUT 300)

add_test(NAME schemas_validate_shipped_files
  COMMAND ${ANCHORLAB_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/validate_json.py
          --jsonl ${PROJECT_SOURCE_DIR}/resources/schemas/percepts.schema.json
          ${PROJECT_SOURCE_DIR}/resources/sequences/tabletop.jsonl)
set_tests_properties(schemas_validate_shipped_files PROPERTIES LABELS "app")
file(GLOB ANCHORLAB_SHIPPED_SCENARIOS ${PROJECT_SOURCE_DIR}/resources/scenarios/*.json)
add_test(NAME schemas_validate_shipped_scenarios
  COMMAND ${ANCHORLAB_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/validate_json.py
          ${PROJECT_SOURCE_DIR}/resources/schemas/scenario.schema.json ${ANCHORLAB_SHIPPED_SCENARIOS})
set_tests_properties(schemas_validate_shipped_scenarios PROPERTIES LABELS "app")

add_test(NAME schemas_validate_shipped_classifier
  COMMAND ${ANCHORLAB_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/validate_json.py
          ${PROJECT_SOURCE_DIR}/resources/schemas/classifier-metadata.schema.json
          ${PROJECT_SOURCE_DIR}/models/classifier/default.yml.meta.json)
set_tests_properties(schemas_validate_shipped_classifier PROPERTIES LABELS "app")

# The desktop entry and the AppStream metadata must pass their own validators.
add_test(NAME packaging_metadata
  COMMAND bash -c "desktop-file-validate '${PROJECT_SOURCE_DIR}/packaging/anchorlab.desktop' && appstreamcli validate --no-net '${PROJECT_SOURCE_DIR}/packaging/anchorlab.metainfo.xml'")
set_tests_properties(packaging_metadata PROPERTIES LABELS "packaging")

# The .deb must hold the binary, models/, the .desktop file and the icon.
add_test(NAME package_deb
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(package_deb PROPERTIES LABELS "packaging" TIMEOUT 600)

# The tracking measures and the MOTChallenge export of `anchorlab run`.
add_test(NAME app_cli_tracking
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_tracking_test.sh
          $<TARGET_FILE:anchorlab> ${ANCHORLAB_PYTHON3} ${PROJECT_SOURCE_DIR})
set_tests_properties(app_cli_tracking PROPERTIES LABELS "app" TIMEOUT 600)
# The label / labels / train / boundary verbs (decision kinds, store migration, held-out
# training with the baseline, boundary pictures).
add_test(NAME app_cli_labels
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_labels_test.sh
          $<TARGET_FILE:anchorlab> ${ANCHORLAB_PYTHON3} ${PROJECT_SOURCE_DIR})
set_tests_properties(app_cli_labels PROPERTIES LABELS "app" TIMEOUT 600)
# The README's worked example of --classifier dnn:MODEL[,LABELS]: a tiny Darknet network the
# script writes, its classes on the anchors, and the fallback rules (known_labels, a truncated
# weights file with and without fallback).
add_test(NAME app_cli_dnn
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_dnn_test.sh
          $<TARGET_FILE:anchorlab> ${ANCHORLAB_PYTHON3} ${PROJECT_SOURCE_DIR})
set_tests_properties(app_cli_dnn PROPERTIES LABELS "app" TIMEOUT 300)
# A user's own classes: class labels in a label store train the feature classifier.
add_test(NAME app_cli_own_classes
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_own_classes_test.sh
          $<TARGET_FILE:anchorlab> ${ANCHORLAB_PYTHON3} ${PROJECT_SOURCE_DIR})
set_tests_properties(app_cli_own_classes PROPERTIES LABELS "app" TIMEOUT 300)

anchorlab_scale_test_timeouts()
