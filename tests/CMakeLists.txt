find_package(GTest REQUIRED)
include(GoogleTest)

add_library(gbaram_test_support STATIC
  support/SimWorld.cpp
  support/TestData.cpp
)
target_include_directories(gbaram_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(gbaram_test_support PUBLIC gbaram_apps GTest::gtest PRIVATE gbaram_warnings)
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
