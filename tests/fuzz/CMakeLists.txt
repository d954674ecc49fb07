# Fuzz targets (issue 18): one per reader of outside input, each a libFuzzer entry point
# (LLVMFuzzerTestOneInput, *_fuzz.cpp), seeded from tests/fuzz/corpus/<name>/.
#
# The normal build links each with fuzz_replay_main.cpp and replays its corpus as a test (label
# "fuzz"), so every seed and every input a campaign kept stays a regression test. A build
# configured with clang and -DANCHORLAB_FUZZ=ON links them with libFuzzer, everything under
# AddressSanitizer and UndefinedBehaviorSanitizer (README "Fuzzing").
# name → the library its reader lives in.
set(ANCHORLAB_FUZZ_TARGETS
  scenario:anchorlab_core percepts:anchorlab_core config:anchorlab_core
  annotation_request:anchorlab_core live_snapshot:anchorlab_core matcher_model:anchorlab_core
  classifier_model:anchorlab_core label_csv:anchorlab_core label_store:anchorlab_core
  pcd_frame:anchorlab_cloud sequence_files:anchorlab_cloud ddc_model:anchorlab_reasoning)
if(ANCHORLAB_ROS_FOUND)
  list(APPEND ANCHORLAB_FUZZ_TARGETS kinect2_messages:anchorlab_ros rosbag:anchorlab_ros)
endif()

# The DDC target is seeded from the shipped models themselves, not from copies that go stale:
# each file as it is, and the shell game as one file with its includes inlined (a fuzz input is
# one file, so an include would name nothing). Written at configure time.
set(ANCHORLAB_DDC_SEEDS ${CMAKE_CURRENT_BINARY_DIR}/ddc_model_seeds)
set(shell_game_whole "")
foreach(model anchoring occlusion shell-game)
  file(STRINGS ${PROJECT_SOURCE_DIR}/models/reasoning/${model}.pl lines)
  foreach(line IN LISTS lines)
    if(NOT line MATCHES "^:- include\\(")
      string(APPEND shell_game_whole "${line}\n")
    endif()
  endforeach()
endforeach()
file(WRITE ${ANCHORLAB_DDC_SEEDS}/shell-game-whole.pl "${shell_game_whole}")
set(ANCHORLAB_FUZZ_EXTRA_SEEDS_ddc_model ${PROJECT_SOURCE_DIR}/models/reasoning ${ANCHORLAB_DDC_SEEDS})

foreach(entry IN LISTS ANCHORLAB_FUZZ_TARGETS)
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 name)
  list(GET parts 1 library)
  add_executable(anchorlab_fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(anchorlab_fuzz_${name} PRIVATE ${library} anchorlab_warnings)
  if(ANCHORLAB_FUZZ)
    target_link_options(anchorlab_fuzz_${name} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(anchorlab_fuzz_${name} PRIVATE fuzz_replay_main.cpp)
    add_test(NAME fuzz_corpus_${name}
      COMMAND anchorlab_fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
              ${ANCHORLAB_FUZZ_EXTRA_SEEDS_${name}})
    set_tests_properties(fuzz_corpus_${name} PROPERTIES LABELS "fuzz")
  endif()
endforeach()

add_executable(anchorlab_fuzz_seeds make_seeds.cpp)
target_link_libraries(anchorlab_fuzz_seeds PRIVATE anchorlab_core anchorlab_warnings)

if(ANCHORLAB_ROS_FOUND)
  add_executable(anchorlab_fuzz_frame_seeds make_frame_seeds.cpp)
  target_link_libraries(anchorlab_fuzz_frame_seeds PRIVATE anchorlab_cloud anchorlab_ros
    anchorlab_warnings)
endif()
