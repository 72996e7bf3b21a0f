# SCIP 2.0 laser emulator: a library the tests use, and the scip-emulator tool.
add_library(gbaram_scip STATIC
  src/ScipCodec.cpp
  src/ScipDevice.cpp
  src/ScipResponder.cpp
  src/ScipEmulator.cpp
  src/ScipFaults.cpp
  src/ScanFeed.cpp
  src/EmulatorApp.cpp
)
target_include_directories(gbaram_scip PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)
target_link_libraries(gbaram_scip PUBLIC gbaram_apps mrpt::maps Threads::Threads PRIVATE gbaram_warnings)
gbaram_pch_reuse(gbaram_scip gbaram_io)

add_executable(scip-emulator main.cpp)
target_link_libraries(scip-emulator PRIVATE gbaram_scip gbaram_warnings)
install(TARGETS scip-emulator RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

