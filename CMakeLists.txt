cmake_minimum_required(VERSION 3.25)

# C is enabled because Debian's VTK 9.1 config asks for MPI::MPI_C (see cmake/Dependencies.cmake).
project(anchorlab VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Perceptual anchoring with relational object tracking"
        HOMEPAGE_URL "https://example.invalid/anchorlab")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ANCHORLAB_BUILD_TESTS "Build the unit, widget and integration tests" ON)
option(ANCHORLAB_BUILD_BENCHMARKS "Build the Google Benchmark programs under tests/bench" ON)
option(ANCHORLAB_FUZZ
       "Link tests/fuzz with libFuzzer and build everything with ASan and UBSan (clang only)" OFF)
if(ANCHORLAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ANCHORLAB_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++ "
                        "-DCMAKE_C_COMPILER=clang (README \"Fuzzing\")")
  endif()
  # Coverage for libFuzzer in every library the targets reach, and the sanitizers everywhere.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# The whole suite under sanitizers (README "Sanitizers"): "address,undefined" or "thread".
set(ANCHORLAB_SANITIZE "" CACHE STRING
    "Build everything with these -fsanitize= checks (address,undefined or thread)")
if(ANCHORLAB_SANITIZE AND NOT ANCHORLAB_FUZZ)
  add_compile_options(-fsanitize=${ANCHORLAB_SANITIZE} -fno-omit-frame-pointer -g)
  if(ANCHORLAB_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
  add_link_options(-fsanitize=${ANCHORLAB_SANITIZE})
endif()
# Eigen assumes malloc is not 16-byte aligned when it sees __SANITIZE_ADDRESS__ and then frees
# through its own header byte, while Debian's PCL, built without sanitizers, allocates with
# plain malloc: a cloud or vector PCL made and anchorlab frees is read before its start (the
# first AddressSanitizer run of the suite: 18 tests, all in PCL's plane segmentation). glibc's
# and AddressSanitizer's malloc both align to 16 bytes on x86-64, so tell Eigen so, as PCL was.
if(ANCHORLAB_SANITIZE MATCHES "address" OR ANCHORLAB_FUZZ)
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
# Instrumented code runs 2-5 times slower: the tests' time limits grow with it.
if(ANCHORLAB_SANITIZE AND NOT ANCHORLAB_FUZZ)
  set(default_timeout_factor 4)
else()
  set(default_timeout_factor 1)
endif()
set(ANCHORLAB_TEST_TIMEOUT_FACTOR ${default_timeout_factor} CACHE STRING
    "The tests' time limits (CTest TIMEOUT) are multiplied by this")

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(Ccache)
include(GNUInstallDirs)
include(Dependencies)
include(Warnings)

add_subdirectory(core)
add_subdirectory(ui)
add_subdirectory(ros)
add_subdirectory(app)

if(ANCHORLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/anchorlab/models)
install(DIRECTORY resources/schemas/ DESTINATION ${CMAKE_INSTALL_DATADIR}/anchorlab/schemas)
install(FILES resources/config/anchorlab.yaml DESTINATION ${CMAKE_INSTALL_DATADIR}/anchorlab/config)
include(Packaging)
