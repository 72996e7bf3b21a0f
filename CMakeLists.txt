cmake_minimum_required(VERSION 3.16)
project(mrpt_gbaram VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(GBARAM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GBARAM_BUILD_BENCH "Build gbaram-bench (Google Benchmark)" ON)
option(GBARAM_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" ON)

# The benchmark logs ship in datasets/ (see datasets/README.md); tests and
# benchmarks read them from there.
set(GBARAM_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/datasets" CACHE PATH
    "Folder holding radish/ (the Radish logs and their relations)")

include(GNUInstallDirs)
include(cmake/Sanitizers.cmake)
include(cmake/Precompiled.cmake)
include(cmake/Linker.cmake)

find_package(mrpt-slam REQUIRED)
find_package(mrpt-graphslam REQUIRED)
find_package(mrpt-maps REQUIRED)
find_package(mrpt-obs REQUIRED)
find_package(mrpt-poses REQUIRED)
find_package(mrpt-config REQUIRED)
find_package(mrpt-io REQUIRED)
find_package(mrpt-system REQUIRED)
find_package(mrpt-random REQUIRED)
find_package(mrpt-img REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS graph)
# The keyframe graph's robust back end (src/metric/RobustPoseGraph.cpp).
find_package(Ceres REQUIRED)

# Warnings for our own targets only. Dependencies (MRPT, Eigen, Boost, GTest)
# come in through imported targets, whose include folders are SYSTEM, so these
# flags apply to the project's code alone.
add_library(gbaram_warnings INTERFACE)
target_compile_options(gbaram_warnings INTERFACE -Wall -Wextra -Wpedantic
  # A local that shadows another local or a parameter. GCC spells it
  # -Wshadow=local; Clang has no such option (it fails the build under -Werror)
  # and its nearest equivalent is -Wshadow-uncaptured-local.
  $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local>
  $<$<CXX_COMPILER_ID:Clang,AppleClang>:-Wshadow-uncaptured-local>)
if(GBARAM_WARNINGS_AS_ERRORS)
  target_compile_options(gbaram_warnings INTERFACE -Werror)
endif()

add_subdirectory(mrpt_gbaram)
add_subdirectory(apps)
add_subdirectory(tools/scip-emulator)
add_subdirectory(tools/live-lag)

if(GBARAM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# ---- install + package config ----
include(CMakePackageConfigHelpers)
install(EXPORT mrpt_gbaramTargets
  NAMESPACE mrpt_gbaram::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mrpt_gbaram)
configure_package_config_file(cmake/mrpt_gbaramConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/mrpt_gbaramConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mrpt_gbaram)
write_basic_package_version_file(
  ${CMAKE_CURRENT_BINARY_DIR}/mrpt_gbaramConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/mrpt_gbaramConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/mrpt_gbaramConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mrpt_gbaram)
install(DIRECTORY config/ DESTINATION ${CMAKE_INSTALL_DATADIR}/mrpt_gbaram/config)
