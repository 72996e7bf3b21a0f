# The algorithm library: no file or device I/O here.
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/mrpt_gbaram/version.h @ONLY)

add_library(mrpt_gbaram
  src/metric/GridValues.cpp
  src/metric/ScanBeams.cpp
  src/metric/TableIUpdate.cpp
  src/metric/MatchField.cpp
  src/metric/GridMapper.cpp
  src/metric/Fitness.cpp
  src/metric/DynamicBeams.cpp
  src/metric/SSGA.cpp
  src/metric/ScanMatcher.cpp
  src/metric/MotionPrior.cpp
  src/metric/Degeneracy.cpp
  src/metric/OdometryGate.cpp
  src/metric/OdometryTimeOffset.cpp
  src/CSSGAMatcher.cpp
  src/metric/LoopClosureOptions.cpp
  src/metric/LoopCloser.cpp
  src/metric/LoopVerification.cpp
  src/metric/KeyframeGraph.cpp
  src/metric/RobustPoseGraph.cpp
  src/eval/MapImage.cpp
  src/OptionRead.cpp
  src/eval/MapPicture.cpp
  src/eval/MapPicturePanel.cpp
  src/BuilderOptions.cpp
  src/GbaramParams.cpp
  src/CMetricMapBuilderGBARAM.cpp
  src/CMetricMapBuilderGBARAMLocalize.cpp
  src/CMetricMapBuilderGBARAMGap.cpp
  src/CMetricMapBuilderGBARAMMrpt.cpp
  src/localize/LocalizationOptions.cpp
  src/localize/GlobalLocalizer.cpp
  src/localize/GapRelocalizer.cpp
  src/localize/GlobalLocalizerTrack.cpp
  src/localize/ScanAgreement.cpp
  src/localize/LocalSubmap.cpp
  src/localize/MapTrack.cpp
  src/localize/WholeMapSearch.cpp
  src/eval/PoseHelpers.cpp
  src/eval/RelationMetric.cpp
  src/eval/TrajectoryError.cpp
  src/topology/BayesianARAMOptions.cpp
  src/topology/BayesianARAM.cpp
  src/topology/BayesianARAMRecognize.cpp
  src/topology/BayesianARAMLearn.cpp
  src/topology/ARAMChannels.cpp
  src/topology/TopologicalMap.cpp
  src/topology/TopologyIO.cpp
  src/topology/PlaceLayer.cpp
)
add_library(mrpt_gbaram::mrpt_gbaram ALIAS mrpt_gbaram)
target_include_directories(mrpt_gbaram PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Internal headers (kernels: fitness, grid values, Table I, match field; the
# ARAM arithmetic, the topology's angle wrap and helpers) live beside the
# sources under src/ and are not installed.
target_include_directories(mrpt_gbaram PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mrpt_gbaram
  PUBLIC mrpt::slam mrpt::graphslam mrpt::maps mrpt::img mrpt::obs mrpt::poses mrpt::config mrpt::system mrpt::random Boost::graph
  PRIVATE Ceres::ceres $<BUILD_INTERFACE:gbaram_warnings>)
gbaram_pch(mrpt_gbaram)
set_target_properties(mrpt_gbaram PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

install(TARGETS mrpt_gbaram EXPORT mrpt_gbaramTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/mrpt_gbaram DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/mrpt_gbaram/version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mrpt_gbaram)

# The project's own tests and microbenchmarks reach the internal kernels.
add_library(mrpt_gbaram_internal INTERFACE)
target_include_directories(mrpt_gbaram_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(mrpt_gbaram_internal INTERFACE mrpt_gbaram)
