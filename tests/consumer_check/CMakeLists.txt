# consumer_find_package: installs this build into a private prefix, then
# configures, builds and runs a separate tiny project that only knows
# find_package(mrpt_gbaram). Catches broken install/export rules and headers
# that are not installed. Needs the whole project built first (cmake --install
# installs every target), so run it after a full build, as ctest normally is.
add_test(NAME consumer_find_package
  COMMAND ${CMAKE_COMMAND}
    -DGBARAM_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_PREFIX=${PROJECT_BINARY_DIR}/consumer_prefix
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/project
    -DCONSUMER_BINARY_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_build
    -DCONSUMER_GENERATOR=${CMAKE_GENERATOR}
    -DCONSUMER_CXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DCONSUMER_CONFIG=$<CONFIG>
    "-DCONSUMER_CXX_FLAGS=${GBARAM_SANITIZE_FLAGS_STRING}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/RunConsumerCheck.cmake
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# Each step in the script has its own timeout; this bounds the whole test.
set_tests_properties(consumer_find_package PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
