# The app layer: data sources, outputs, logging, progress. Mains stay thin.
add_library(gbaram_apps STATIC
  common/src/ScanSource.cpp
  common/src/CarmenLogReader.cpp
  common/src/RawlogScanSource.cpp
  common/src/RelationsFile.cpp
  common/src/AtomicFile.cpp
  common/src/Progress.cpp
  common/src/OutputFolder.cpp
  common/src/SlamApp.cpp
  common/src/HybridMap.cpp
  common/src/PlanApp.cpp
  common/src/ArgParse.cpp
  common/src/GbaramConfig.cpp
  common/src/StopSignals.cpp
  common/src/Percentile.cpp
  common/src/BenchSuite.cpp
  common/src/BenchRun.cpp
  common/src/BenchProcess.cpp
  common/src/BenchReport.cpp
  common/src/BenchPlots.cpp
  common/src/BenchApp.cpp
)
target_include_directories(gbaram_apps PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common/include)
target_link_libraries(gbaram_apps PUBLIC mrpt_gbaram mrpt::io mrpt::img PRIVATE gbaram_warnings)
target_compile_definitions(gbaram_apps PUBLIC GBARAM_SOURCE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")

add_executable(gbaram-slam gbaram-slam/main.cpp)
target_link_libraries(gbaram-slam PRIVATE gbaram_apps gbaram_warnings)
install(TARGETS gbaram-slam RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(gbaram-eval gbaram-eval/main.cpp)
target_link_libraries(gbaram-eval PRIVATE gbaram_apps gbaram_warnings)
install(TARGETS gbaram-eval RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(gbaram-plan gbaram-plan/main.cpp)
target_link_libraries(gbaram-plan PRIVATE gbaram_apps gbaram_warnings)
install(TARGETS gbaram-plan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# gbaram-bench: the suite against ICP-SLAM, and Google Benchmark
# microbenchmarks (Debian libbenchmark-dev).
if(GBARAM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(gbaram-bench gbaram-bench/main.cpp gbaram-bench/micro.cpp)
  target_link_libraries(gbaram-bench PRIVATE gbaram_apps mrpt_gbaram_internal benchmark::benchmark gbaram_warnings)
  install(TARGETS gbaram-bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# ---- gbaram-slam-live: live mapping from an MRPT 2D laser driver (issue #5) ----
find_package(mrpt-hwdrivers REQUIRED)
find_package(mrpt-gui REQUIRED)
find_package(Threads REQUIRED)
add_library(gbaram_apps_live STATIC
  common/src/ScanQueue.cpp
  common/src/RawlogRecorder.cpp
  common/src/LidarSensor.cpp
  common/src/LiveOptions.cpp
  common/src/LiveStats.cpp
  common/src/MapCheckpoint.cpp
  common/src/LiveView.cpp
  common/src/LiveSlamApp.cpp
  common/src/LiveAppArgs.cpp
  common/src/LinkWatchdog.cpp
)
target_link_libraries(gbaram_apps_live PUBLIC gbaram_apps mrpt::hwdrivers mrpt::gui Threads::Threads
  PRIVATE gbaram_warnings)

add_executable(gbaram-slam-live gbaram-slam-live/main.cpp)
target_link_libraries(gbaram-slam-live PRIVATE gbaram_apps_live gbaram_warnings)
install(TARGETS gbaram-slam-live RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
