find_package(GTest REQUIRED)
include(GoogleTest)

add_library(gbaram_test_support STATIC
  support/SimWorld.cpp
  support/TestData.cpp
)
target_include_directories(gbaram_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(gbaram_test_support PUBLIC gbaram_apps mrpt_gbaram_internal GTest::gtest PRIVATE gbaram_warnings)
target_compile_definitions(gbaram_test_support PUBLIC
  GBARAM_SHARED_DIR="${GBARAM_SHARED_DIR}"
  GBARAM_BINARY_DIR="${PROJECT_BINARY_DIR}")

# One executable per area; each test is discovered and run by CTest.
set(GBARAM_TESTS
  test_grid_update
  test_fitness
  test_ssga
  test_ssga_matcher
  test_builder_sim
  test_carmen_reader
  test_rawlog_source
  test_relations
  test_evaluation
  test_slam_app
  test_bad_input
  test_datasets
  test_config
  test_aram
  test_topology
  test_places_sim
  test_hybrid_map
  test_bench
)
foreach(t ${GBARAM_TESTS})
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE gbaram_test_support GTest::gtest_main gbaram_warnings)
  gtest_discover_tests(${t} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endforeach()

add_subdirectory(consumer_check)

# ---- gbaram-slam-live and the SCIP 2.0 emulator (issue #5) ----
add_library(gbaram_live_test_support STATIC live/LiveRig.cpp)
target_include_directories(gbaram_live_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gbaram_live_test_support PUBLIC gbaram_test_support gbaram_scip gbaram_live
  PRIVATE gbaram_warnings)
foreach(t test_scip_emulator test_slam_live)
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE gbaram_live_test_support GTest::gtest_main gbaram_warnings)
  gtest_discover_tests(${t} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endforeach()
# The signal tests run the real program.
add_dependencies(test_slam_live gbaram-slam-live)
