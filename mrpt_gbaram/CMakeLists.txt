# The algorithm library: no file or device I/O here.
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/mrpt_gbaram/version.h @ONLY)

add_library(mrpt_gbaram
  src/GridValues.cpp
  src/ScanBeams.cpp
  src/TableIUpdate.cpp
  src/MatchField.cpp
  src/GridMapper.cpp
  src/Fitness.cpp
  src/SSGA.cpp
  src/ScanMatcher.cpp
  src/MotionPrior.cpp
  src/CSSGAMatcher.cpp
  src/LoopCloser.cpp
  src/MapImage.cpp
  src/CMetricMapBuilderGBARAM.cpp
  src/RelationMetric.cpp
  src/TrajectoryError.cpp
  src/BayesianARAM.cpp
  src/ARAMChannels.cpp
  src/TopologicalMap.cpp
  src/PlaceLayer.cpp
)
add_library(mrpt_gbaram::mrpt_gbaram ALIAS mrpt_gbaram)
target_include_directories(mrpt_gbaram PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mrpt_gbaram
  PUBLIC mrpt::slam mrpt::graphslam mrpt::maps mrpt::img mrpt::obs mrpt::poses mrpt::config mrpt::system mrpt::random Boost::graph
  PRIVATE $<BUILD_INTERFACE:gbaram_warnings>)
set_target_properties(mrpt_gbaram PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

install(TARGETS mrpt_gbaram EXPORT mrpt_gbaramTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/mrpt_gbaram DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/mrpt_gbaram/version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mrpt_gbaram)
