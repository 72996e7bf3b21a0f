# Run with cmake -P (see CMakeLists.txt next to this file). Every path comes in
# as an absolute -D variable, so the current directory does not matter.
cmake_minimum_required(VERSION 3.16)

foreach(v GBARAM_BUILD_DIR CONSUMER_PREFIX CONSUMER_SOURCE_DIR CONSUMER_BINARY_DIR
          CONSUMER_GENERATOR CONSUMER_CXX_COMPILER)
  if(NOT DEFINED ${v} OR "${${v}}" STREQUAL "")
    message(FATAL_ERROR "RunConsumerCheck.cmake: -D${v}=... is required")
  endif()
endforeach()
if(NOT CONSUMER_CONFIG)
  set(CONSUMER_CONFIG Release)
endif()

# Runs one step; stops the script (test fails) with its output on error.
function(run_step name timeout)
  message(STATUS "consumer_check: ${name}")
  execute_process(COMMAND ${ARGN}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
    TIMEOUT ${timeout})
  if(NOT rc STREQUAL "0")
    message(FATAL_ERROR "consumer_check: '${name}' failed (${rc})\n"
      "command: ${ARGN}\n--- stdout ---\n${out}\n--- stderr ---\n${err}")
  endif()
  if(name STREQUAL "run consumer")
    message(STATUS "${out}")
  endif()
endfunction()

# Start clean: stale installed files or a stale consumer cache would hide bugs.
file(REMOVE_RECURSE "${CONSUMER_PREFIX}" "${CONSUMER_BINARY_DIR}")

run_step("install" 120
  "${CMAKE_COMMAND}" --install "${GBARAM_BUILD_DIR}" --prefix "${CONSUMER_PREFIX}"
  --config "${CONSUMER_CONFIG}")

run_step("configure consumer" 120
  "${CMAKE_COMMAND}" -S "${CONSUMER_SOURCE_DIR}" -B "${CONSUMER_BINARY_DIR}"
  -G "${CONSUMER_GENERATOR}"
  "-DCMAKE_CXX_COMPILER=${CONSUMER_CXX_COMPILER}"
  "-DCMAKE_BUILD_TYPE=${CONSUMER_CONFIG}"
  "-DCMAKE_PREFIX_PATH=${CONSUMER_PREFIX}"
  # A sanitizer build (GBARAM_SANITIZE) installs an instrumented library: the
  # consumer is then compiled and linked with the same flags (empty otherwise).
  "-DCMAKE_CXX_FLAGS=${CONSUMER_CXX_FLAGS}"
  "-DCMAKE_EXE_LINKER_FLAGS=${CONSUMER_CXX_FLAGS}"
  # find the installed package, never the build tree's export/registry
  -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)

run_step("build consumer" 180
  "${CMAKE_COMMAND}" --build "${CONSUMER_BINARY_DIR}" --config "${CONSUMER_CONFIG}")

# Single-config generators put it at the top; multi-config ones in <config>/.
set(exe "${CONSUMER_BINARY_DIR}/consumer")
if(NOT EXISTS "${exe}")
  set(exe "${CONSUMER_BINARY_DIR}/${CONSUMER_CONFIG}/consumer")
endif()
run_step("run consumer" 30 "${exe}")
message(STATUS "consumer_check: OK")
