# Every dependency is a Debian 12 package; packaging/setup.sh installs them.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs ml dnn)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(Threads REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets Test Charts)

# OpenCV's config exports plain library names plus an include variable; wrap them in one target.
add_library(anchorlab_opencv INTERFACE)
target_include_directories(anchorlab_opencv SYSTEM INTERFACE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(anchorlab_opencv INTERFACE opencv_core opencv_imgproc opencv_imgcodecs opencv_ml
                      opencv_dnn)

# PCL's config pulls in VTK's, and Debian's VTK 9.1 asks for MPI::MPI_C: find MPI (C is enabled
# in project()) first, or configuring fails. Only the anchorlab_cloud target links PCL.
find_package(MPI REQUIRED COMPONENTS C)
find_package(PCL 1.13 REQUIRED COMPONENTS common features segmentation filters kdtree search sample_consensus io)
add_library(anchorlab_pcl INTERFACE)
target_include_directories(anchorlab_pcl SYSTEM INTERFACE ${PCL_INCLUDE_DIRS})
target_link_libraries(anchorlab_pcl INTERFACE ${PCL_LIBRARIES})
target_compile_definitions(anchorlab_pcl INTERFACE ${PCL_DEFINITIONS})

# SWI-Prolog, embedded for the DDC reasoner (Debian's swi-prolog-core ships SWIPLConfig.cmake
# with the libswipl target). Only the anchorlab_reasoning target links it.
find_package(SWIPL 9 REQUIRED)
