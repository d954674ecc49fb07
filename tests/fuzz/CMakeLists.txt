# Fuzz targets (issue 18): one per reader of outside input, each a libFuzzer entry point
# (LLVMFuzzerTestOneInput, *_fuzz.cpp), seeded from tests/fuzz/corpus/<name>/.
#
# The normal build links each with fuzz_replay_main.cpp and replays its corpus as a test (label
# "fuzz"), so every seed and every input a campaign kept stays a regression test. A build
# configured with clang and -DANCHORLAB_FUZZ=ON links them with libFuzzer, everything under
# AddressSanitizer and UndefinedBehaviorSanitizer (README "Fuzzing").
set(ANCHORLAB_FUZZ_TARGETS
  scenario percepts config annotation_request live_snapshot matcher_model classifier_model
  label_csv label_store)

foreach(name IN LISTS ANCHORLAB_FUZZ_TARGETS)
  add_executable(anchorlab_fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(anchorlab_fuzz_${name} PRIVATE anchorlab_core anchorlab_warnings)
  if(ANCHORLAB_FUZZ)
    target_link_options(anchorlab_fuzz_${name} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(anchorlab_fuzz_${name} PRIVATE fuzz_replay_main.cpp)
    add_test(NAME fuzz_corpus_${name}
      COMMAND anchorlab_fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    set_tests_properties(fuzz_corpus_${name} PROPERTIES LABELS "fuzz")
  endif()
endforeach()

add_executable(anchorlab_fuzz_seeds make_seeds.cpp)
target_link_libraries(anchorlab_fuzz_seeds PRIVATE anchorlab_core anchorlab_warnings)
