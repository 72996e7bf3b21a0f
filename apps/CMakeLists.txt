# The app layer: one static library per concern (headers in
# include/gbaram_apps/<concern>/, sources in src/<concern>/), and thin mains.
#   io    readers (CARMEN, rawlog, relations), writers, atomic files, hybrid map files
#   run   what every app shares (INI, signals, progress) and the offline app
#   plan  gbaram-plan
#   eval  gbaram-eval
#   export gbaram-export (map exports for ROS, evo, SceneViewer3D)
#   bench gbaram-bench's suite mode (ICP-SLAM peer, reports, plots)
#   live  gbaram-slam-live (sensor thread, recorder, checkpoints, viewer)
#   view  gbaram-view (replay and explore windows on nanogui, screenshots)
set(GBARAM_APPS_INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Command lines on CLI11, JSON files on nlohmann-json (both header-only).
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
# map.3Dscene (COpenGLScene).
find_package(mrpt-opengl REQUIRED)
# gzip in memory (writeGzAtomically) and PNG CRCs (PngCheck).
find_package(ZLIB REQUIRED)

function(gbaram_app_library name)
  cmake_parse_arguments(A "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${A_SOURCES})
  target_include_directories(${name} PUBLIC ${GBARAM_APPS_INCLUDE})
  target_link_libraries(${name} PUBLIC ${A_DEPS} PRIVATE gbaram_warnings)
  # gbaram_io, the first, hosts the PCH of the static libraries (cmake/Precompiled.cmake).
  if(name STREQUAL "gbaram_io")
    gbaram_pch(${name})
  else()
    gbaram_pch_reuse(${name} gbaram_io)
  endif()
endfunction()

gbaram_app_library(gbaram_io DEPS mrpt_gbaram mrpt::io mrpt::img mrpt::opengl
  nlohmann_json::nlohmann_json ZLIB::ZLIB SOURCES
  src/io/ScanSource.cpp
  src/io/CarmenLogReader.cpp
  src/io/carmen/LineReader.cpp
  src/io/carmen/CarmenFields.cpp
  src/io/carmen/RobotLaserRecord.cpp
  src/io/carmen/FLaserRecord.cpp
  src/io/carmen/OdomRecord.cpp
  src/io/RawlogScanSource.cpp
  src/io/RawlogBuffer.cpp
  src/io/RelationsFile.cpp
  src/io/TrajectoryFile.cpp
  src/io/AtomicFile.cpp
  src/io/PngCheck.cpp
  src/io/OutputFolder.cpp
  src/io/HybridMap.cpp
  src/io/JsonText.cpp
  src/io/ErrorText.cpp
  src/io/ScanLimits.cpp
  src/io/RunSummary.cpp
  src/io/RosMapExport.cpp
  src/io/TumTrajectory.cpp
  src/io/SceneExport.cpp
  src/io/MapExports.cpp
  src/io/RawlogOut.cpp
  src/io/SavedMap.cpp
)
gbaram_app_library(gbaram_run DEPS gbaram_io CLI11::CLI11 SOURCES
  src/run/AppBase.cpp
  src/run/CliOptions.cpp
  src/run/GbaramConfig.cpp
  src/run/IcpSlamConfig.cpp
  src/run/StopSignals.cpp
  src/run/DisplayCheck.cpp
  src/run/Progress.cpp
  src/run/Percentile.cpp
  src/run/RunReport.cpp
  src/run/SlamApp.cpp
  src/run/SlamContinue.cpp
  src/run/LocalizationConfig.cpp
)
target_compile_definitions(gbaram_run PUBLIC GBARAM_SOURCE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
gbaram_app_library(gbaram_plan DEPS gbaram_run SOURCES
  src/plan/PlanApp.cpp
)
gbaram_app_library(gbaram_localize DEPS gbaram_run SOURCES
  src/localize/LocalizeApp.cpp
  src/localize/LocalizeReport.cpp
)
gbaram_app_library(gbaram_eval DEPS gbaram_run SOURCES
  src/eval/EvalApp.cpp
)
gbaram_app_library(gbaram_export DEPS gbaram_run SOURCES
  src/export/ExportApp.cpp
)
gbaram_app_library(gbaram_bench DEPS gbaram_run SOURCES
  src/bench/BenchSuite.cpp
  src/bench/BenchRun.cpp
  src/bench/BenchRbpf.cpp
  src/bench/BenchProcess.cpp
  src/bench/BenchPlan.cpp
  src/bench/BenchReport.cpp
  src/bench/BenchHeadline.cpp
  src/bench/BenchPlots.cpp
  src/bench/BenchApp.cpp
  src/bench/BenchArgs.cpp
)

# Everything but the live app, for the tests and tools.
add_library(gbaram_apps INTERFACE)
target_link_libraries(gbaram_apps INTERFACE gbaram_io gbaram_run gbaram_localize gbaram_plan gbaram_eval gbaram_export gbaram_bench)

add_executable(gbaram-slam gbaram-slam/main.cpp)
target_link_libraries(gbaram-slam PRIVATE gbaram_run gbaram_warnings)
install(TARGETS gbaram-slam RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(gbaram-localize gbaram-localize/main.cpp)
target_link_libraries(gbaram-localize PRIVATE gbaram_localize gbaram_warnings)
install(TARGETS gbaram-localize RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(gbaram-eval gbaram-eval/main.cpp)
target_link_libraries(gbaram-eval PRIVATE gbaram_eval gbaram_warnings)
install(TARGETS gbaram-eval RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(gbaram-plan gbaram-plan/main.cpp)
target_link_libraries(gbaram-plan PRIVATE gbaram_plan gbaram_warnings)
install(TARGETS gbaram-plan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(gbaram-export gbaram-export/main.cpp)
target_link_libraries(gbaram-export PRIVATE gbaram_export gbaram_warnings)
install(TARGETS gbaram-export RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# gbaram-bench: the suite against ICP-SLAM, and Google Benchmark
# microbenchmarks (Debian libbenchmark-dev).
if(GBARAM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(gbaram-bench gbaram-bench/main.cpp gbaram-bench/micro.cpp
    gbaram-bench/micro_world.cpp gbaram-bench/micro_localize.cpp)
  target_link_libraries(gbaram-bench PRIVATE gbaram_bench mrpt_gbaram_internal benchmark::benchmark gbaram_warnings)
  install(TARGETS gbaram-bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# ---- gbaram-slam-live: live mapping from an MRPT 2D laser driver ----
find_package(mrpt-hwdrivers REQUIRED)
find_package(mrpt-gui REQUIRED)
find_package(Threads REQUIRED)
gbaram_app_library(gbaram_live DEPS gbaram_run mrpt::hwdrivers mrpt::gui Threads::Threads SOURCES
  src/live/ScanQueue.cpp
  src/live/RawlogRecorder.cpp
  src/live/LidarSensor.cpp
  src/live/LiveOptions.cpp
  src/live/LiveStats.cpp
  src/live/MapCheckpoint.cpp
  src/live/LiveView.cpp
  src/live/LiveSlamApp.cpp
  src/live/LiveAppArgs.cpp
  src/live/LinkWatchdog.cpp
  src/live/DriverSocketWrites.cpp
)

add_executable(gbaram-slam-live gbaram-slam-live/main.cpp)
target_link_libraries(gbaram-slam-live PRIVATE gbaram_live gbaram_warnings)
install(TARGETS gbaram-slam-live RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# ---- gbaram-view: replay a log scan by scan, explore a saved map ----
# MRPT's CDisplayWindowGUI (nanogui, built into Debian's libmrpt-gui) and
# offscreen rendering with CFBORender (EGL).
gbaram_app_library(gbaram_view DEPS gbaram_run mrpt::gui mrpt::opengl SOURCES
  src/view/ViewFrame.cpp
  src/view/ViewControls.cpp
  src/view/ViewCamera.cpp
  src/view/ViewScene.cpp
  src/view/ReplaySession.cpp
  src/view/ExploreSession.cpp
  src/view/ViewWindow.cpp
  src/view/ViewApp.cpp
)

add_executable(gbaram-view gbaram-view/main.cpp)
target_link_libraries(gbaram-view PRIVATE gbaram_view gbaram_warnings)
install(TARGETS gbaram-view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
