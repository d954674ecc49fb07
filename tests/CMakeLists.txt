find_package(GTest REQUIRED)
include(GoogleTest)

# Multiplies the time limit of every test added so far in the calling folder by
# ANCHORLAB_TEST_TIMEOUT_FACTOR (4 in a sanitizer build); called at the end of each folder's
# CMakeLists.txt whose tests set a TIMEOUT, since CMake sets a test's properties only there.
# Tests that gtest_discover_tests finds at test time keep CTest's default limit (1500 s),
# ample for each single case.
function(anchorlab_scale_test_timeouts)
  if(ANCHORLAB_TEST_TIMEOUT_FACTOR EQUAL 1)
    return()
  endif()
  get_property(tests DIRECTORY PROPERTY TESTS)
  foreach(test IN LISTS tests)
    get_test_property(${test} TIMEOUT limit)
    if(limit)
      math(EXPR limit "${limit} * ${ANCHORLAB_TEST_TIMEOUT_FACTOR}")
      set_tests_properties(${test} PROPERTIES TIMEOUT ${limit})
    endif()
  endforeach()
endfunction()

add_subdirectory(support)
add_subdirectory(core)
add_subdirectory(ui)
add_subdirectory(ros)
add_subdirectory(app)
add_subdirectory(fuzz)
add_subdirectory(soak)
if(ANCHORLAB_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
