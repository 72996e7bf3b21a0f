find_package(GTest REQUIRED)
include(GoogleTest)

# The tests mirror the code: metric/, topology/, eval/ and builder/ test the
# library; apps/<concern>/ test the app layer. support/ holds the simulated
# worlds and data helpers they share.
add_library(gbaram_test_support STATIC
  support/SimPeople.cpp
  support/SimWorld.cpp
  support/SimCorridors.cpp
  support/TestData.cpp
)
target_include_directories(gbaram_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(gbaram_test_support PUBLIC gbaram_apps mrpt_gbaram_internal GTest::gtest PRIVATE gbaram_warnings)
target_compile_definitions(gbaram_test_support PUBLIC
  GBARAM_DATA_DIR="${GBARAM_DATA_DIR}"
  GBARAM_BINARY_DIR="${PROJECT_BINARY_DIR}")
gbaram_pch_reuse(gbaram_test_support gbaram_io)

# Dataset-scale accuracy tests (whole Radish logs through gbaram-slam's
# pipeline, with bounds on the relation error): label `heavy`. The GCC run of
# .ci/run runs them; its sanitizer run leaves them out (ctest -LE heavy),
# to keep .ci/run under 30 minutes (Intel alone takes 24 s under ASan, the
# loop-closure runs about 4x that); they exercise no code that the rest of
# the suite does not reach on smaller inputs. The people world
# (test_builder_people: 4 configurations x 3 seeds of a 2-lap simulation,
# 34 s in Release) is heavy for the same reason: test_field_erase and
# test_grid_update reach its code under the sanitizers.
set(GBARAM_HEAVY_TESTS test_datasets test_builder_people)

# Tests that open a MRPT CDisplayWindowGUI (nanogui). Under ASan, closing it
# reports alloc-dealloc-mismatch (operator new vs free) inside MRPT alone:
# libmrpt-gui's CDisplayWindowGUI::createSubWindowsControlUI() creates a
# nanogui widget with the global operator new, and libmrpt-nanogui's
# nanogui::Widget::~Widget() frees it with free() (the widget's own
# aligned operator delete in one library and not in the other); our code
# only destroys the window. And LeakSanitizer then reports 2 indirect
# leaks (112 bytes, calloc) whose only frame is in "<unknown module>": a
# library unloaded before exit (the offscreen path's Mesa driver; all our
# code is linked into gbaram-view and would be named), so no suppression
# entry can name it either. ASan suppression files cannot name these kinds
# of report, so only these tests' processes (and the gbaram-view they
# spawn) run with alloc_dealloc_mismatch=0 and detect_leaks=0; every other
# check stays on, and test_view_app checks gbaram-view's replay and explore
# code for leaks without a window.
set(GBARAM_NANOGUI_WINDOW_TESTS test_view_screenshot)

# Files whose cases share one expensive simulated run (a function-local
# static: the SimWorld laps, the corridor run). CTest runs each discovered
# case in a process of its own, which would redo that run once per case (5 to
# 10 times; about 3 minutes of the sanitizer suite), so these run as one
# CTest test per file. Their cases are still reported one by one in the
# output; run one alone with `tests/<file> --gtest_filter=Suite.Case`.
set(GBARAM_WHOLE_FILE_TESTS test_builder_sim test_builder_people test_loop_attempts test_places_sim
  test_localize_sim test_localize_offmap test_localize_beyond_map test_corridor
  test_matcher_bias test_odometry_recheck)

# One executable per file; each test is discovered and run by CTest. The
# first test hosts the PCH (with gtest.h) that the others reuse
# (cmake/Precompiled.cmake): it must link the fewest libraries, so the
# first foreach list below uses gbaram_test_support.
function(gbaram_add_test path support timeout)
  get_filename_component(name ${path} NAME_WE)
  add_executable(${name} ${path})
  target_link_libraries(${name} PRIVATE ${support} GTest::gtest_main gbaram_warnings)
  get_property(host GLOBAL PROPERTY GBARAM_TEST_PCH_HOST)
  if(host)
    gbaram_pch_reuse(${name} ${host})
  else()
    set_property(GLOBAL PROPERTY GBARAM_TEST_PCH_HOST ${name})
    gbaram_pch(${name} <gtest/gtest.h>)
  endif()
  set(props)
  if(name IN_LIST GBARAM_HEAVY_TESTS)
    list(APPEND props LABELS heavy)
  endif()
  if(GBARAM_SANITIZE AND name IN_LIST GBARAM_NANOGUI_WINDOW_TESTS)
    list(APPEND props ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::alloc_dealloc_mismatch=0:detect_leaks=0")
  endif()
  if(name IN_LIST GBARAM_WHOLE_FILE_TESTS)
    # COST: a long test starts first under ctest -j, not last.
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES TIMEOUT ${timeout} COST 100 ${props})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${timeout} ${props})
  endif()
endfunction()

foreach(t
    metric/test_grid_update.cpp metric/test_fitness.cpp metric/test_ssga.cpp
    metric/test_scan_matcher.cpp metric/test_ssga_matcher.cpp metric/test_robust_pose_graph.cpp
    metric/test_field_erase.cpp metric/test_freeness_update.cpp metric/test_loop_attempts.cpp metric/test_loop_verification.cpp
    metric/test_robust_score.cpp metric/test_matcher_bias.cpp metric/test_motion_prior.cpp
    metric/test_odometry_recheck.cpp
    topology/test_aram_learning.cpp topology/test_aram_competition.cpp
    topology/test_aram_options.cpp topology/test_topological_map.cpp
    topology/test_topology_io.cpp topology/test_topology_dot.cpp topology/test_places_sim.cpp
    topology/test_topology_loops.cpp
    eval/test_evaluation.cpp eval/test_relations.cpp eval/test_map_picture.cpp
    eval/test_relations_streams.cpp
    builder/test_builder_sim.cpp builder/test_config.cpp builder/test_corridor.cpp
    localize/test_localize_sim.cpp apps/localize/test_localize_app.cpp
    localize/test_localize_offmap.cpp localize/test_localize_changed.cpp
    localize/test_scan_agreement.cpp localize/test_whole_map_search.cpp
    localize/test_gap_relocalize.cpp
    localize/test_localize_beyond_map.cpp localize/test_local_submap.cpp
    builder/test_builder_people.cpp builder/test_builder_loops.cpp
    apps/io/test_carmen_reader.cpp apps/io/test_rawlog_source.cpp apps/io/test_hybrid_map.cpp
    apps/io/test_map_exports.cpp apps/export/test_export_app.cpp
    apps/io/test_rawlog_out.cpp apps/io/test_atomic_file.cpp apps/io/test_mrpt_tools_open.cpp
    apps/io/test_hostile_carmen.cpp apps/io/test_hostile_rawlog.cpp apps/io/test_error_text.cpp
    apps/plan/test_route_planning.cpp
    apps/run/test_slam_app.cpp apps/run/test_slam_app_cli.cpp apps/run/test_app_cli.cpp
    apps/run/test_bad_input.cpp apps/run/test_datasets.cpp apps/run/test_icp_slam_config.cpp
    apps/run/test_full_disk.cpp apps/run/test_hostile_config.cpp
    apps/bench/test_bench.cpp apps/bench/test_bench_peers.cpp)
  gbaram_add_test(${t} gbaram_test_support 900)
endforeach()
# The command-line tests run the real programs.
add_dependencies(test_slam_app_cli gbaram-slam)
add_dependencies(test_localize_app gbaram-localize)
add_dependencies(test_app_cli gbaram-slam gbaram-slam-live gbaram-plan gbaram-eval gbaram-export
  scip-emulator gbaram-live-lag)
add_dependencies(test_export_app gbaram-export)
add_dependencies(test_rawlog_out gbaram-slam)
add_dependencies(test_icp_slam_config gbaram-slam)
add_dependencies(test_full_disk gbaram-slam)
add_dependencies(test_mrpt_tools_open gbaram-slam)
add_dependencies(test_hostile_config gbaram-slam)
if(GBARAM_BUILD_BENCH)
  add_dependencies(test_app_cli gbaram-bench)
  # The whole-scan microbenchmarks (localization and SLAM) run briefly: each
  # reports an error when its tracked pose leaves the simulated truth by
  # more than 0.2 m. A check of what they measure, not of their times.
  add_test(NAME BenchMicro.WholeScansStayOnTheTruth
    COMMAND gbaram-bench "--benchmark_filter=LocalizeScan|MapScan" --benchmark_min_time=0.01)
  set_tests_properties(BenchMicro.WholeScansStayOnTheTruth PROPERTIES
    FAIL_REGULAR_EXPRESSION "ERROR OCCURRED" TIMEOUT 300)
endif()

add_subdirectory(consumer_check)

# libFuzzer harnesses: a Clang sanitizer build with GBARAM_FUZZ=ON only.
if(GBARAM_FUZZ)
  add_subdirectory(fuzz)
endif()

# ---- gbaram-slam-live and the SCIP 2.0 emulator ----
add_library(gbaram_live_test_support STATIC apps/live/LiveRig.cpp)
target_include_directories(gbaram_live_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/apps/live)
target_link_libraries(gbaram_live_test_support PUBLIC gbaram_test_support gbaram_scip gbaram_live
  PRIVATE gbaram_warnings)
gbaram_pch_reuse(gbaram_live_test_support gbaram_io)
foreach(t apps/live/test_scip_protocol.cpp apps/live/test_scip_emulator.cpp apps/live/test_slam_live.cpp
    apps/live/test_live_link_drop.cpp apps/live/test_rawlog_recorder.cpp apps/live/test_live_reloc.cpp)
  gbaram_add_test(${t} gbaram_live_test_support 300)
endforeach()
# The signal tests run the real program.
add_dependencies(test_slam_live gbaram-slam-live)
add_dependencies(test_live_link_drop gbaram-slam-live)
add_dependencies(test_live_reloc gbaram-slam-live)
add_dependencies(test_rawlog_recorder gbaram-slam-live)

# ---- the data that ships with the code ----
# datasets/SHA256SUMS lists every data file; a file changed, truncated or
# missing (e.g. a clone without the data) fails this test.
find_program(GBARAM_SHA256SUM sha256sum)
if(GBARAM_SHA256SUM)
  add_test(NAME datasets_checksums
    COMMAND ${GBARAM_SHA256SUM} --check --strict SHA256SUMS
    WORKING_DIRECTORY ${GBARAM_DATA_DIR})
endif()

# gbaram-view (issue #15): the replay, explore mode and the no-display exit
# without a window; the screenshot under Xvfb (skipped without xvfb-run).
find_package(mrpt-gui REQUIRED)
add_library(gbaram_view_test_support INTERFACE)
target_link_libraries(gbaram_view_test_support INTERFACE gbaram_test_support gbaram_view)
foreach(t apps/view/test_view_app.cpp apps/view/test_view_screenshot.cpp apps/view/test_view_controls.cpp)
  gbaram_add_test(${t} gbaram_view_test_support 300)
endforeach()
add_dependencies(test_view_app gbaram-view)
add_dependencies(test_view_screenshot gbaram-view gbaram-slam)
