# GBARAM_SANITIZE: AddressSanitizer + UndefinedBehaviorSanitizer on every
# target of the project (library, apps, tools, tests). Any report aborts the
# program (-fno-sanitize-recover=all), so a test that triggers one fails.
# GBARAM_FUZZ (Clang only): also builds the libFuzzer harnesses of tests/fuzz/;
# the project's code is then instrumented for coverage (fuzzer-no-link), which
# the sanitizer runtime serves in the programs that are not fuzzers.
option(GBARAM_SANITIZE "Build everything with ASan + UBSan (-fno-sanitize-recover=all)" OFF)
option(GBARAM_FUZZ "Build the libFuzzer harnesses in tests/fuzz (Clang only; implies GBARAM_SANITIZE)" OFF)

if(GBARAM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GBARAM_FUZZ=ON needs Clang (libFuzzer); configure with CXX=clang++")
  endif()
  set(GBARAM_SANITIZE ON CACHE BOOL "" FORCE)
endif()

if(GBARAM_SANITIZE)
  set(GBARAM_SANITIZE_FLAGS
    -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
    -fno-omit-frame-pointer -gline-tables-only -O1)
  if(GBARAM_FUZZ)
    list(APPEND GBARAM_SANITIZE_FLAGS -fsanitize=fuzzer-no-link)
  endif()
  # Global on purpose: every target, including the tools and tests, and the
  # link of every program and shared library (the sanitizer runtimes).
  add_compile_options(${GBARAM_SANITIZE_FLAGS})
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
  # As one string for sub-builds (tests/consumer_check) that must match.
  string(REPLACE ";" " " GBARAM_SANITIZE_FLAGS_STRING "${GBARAM_SANITIZE_FLAGS}")
  message(STATUS "mrpt_gbaram: sanitizers on: ${GBARAM_SANITIZE_FLAGS_STRING}")
endif()
