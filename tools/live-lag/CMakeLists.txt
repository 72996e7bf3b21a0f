# gbaram-live-lag: end-to-end lag measurement of gbaram-slam-live against the
# SCIP 2.0 emulator (a measurement program, not a test; not installed).
add_executable(gbaram-live-lag main.cpp LiveLagApp.cpp)
target_link_libraries(gbaram-live-lag PRIVATE gbaram_scip gbaram_live gbaram_warnings)
