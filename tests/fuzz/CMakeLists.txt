# libFuzzer harnesses (GBARAM_FUZZ=ON with Clang; see cmake/Sanitizers.cmake).
# One fuzz_<target>.cpp each; seeds in corpus/<target>/, crashing inputs kept
# in regressions/<target>/. tools/fuzz.sh runs them; .ci/run for a bounded time.
add_library(gbaram_fuzz_support STATIC FuzzSupport.cpp)
target_link_libraries(gbaram_fuzz_support PUBLIC gbaram_io PRIVATE gbaram_warnings)

# Targets whose kept crashes (regressions/<target>/) are not fixed yet: their
# seeds replay in the suite, their crashes do not. Remove a name once its
# parser is fixed, so that the crashes become regression tests. (None now:
# rawlog's rotating-scan OOM is refused by the reader's pre-check.)
set(GBARAM_FUZZ_KNOWN_CRASHES)
function(gbaram_add_fuzzer name)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE gbaram_fuzz_support ${ARGN} gbaram_warnings)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  # In the suite: every seed (and kept regression) runs once, no fuzzing.
  set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}
     AND NOT name IN_LIST GBARAM_FUZZ_KNOWN_CRASHES)
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
  add_test(NAME fuzz_${name}_corpus COMMAND fuzz_${name} -runs=0 -rss_limit_mb=2048 ${inputs})
  set_tests_properties(fuzz_${name}_corpus PROPERTIES TIMEOUT 300 LABELS fuzz)
endfunction()

gbaram_add_fuzzer(carmen gbaram_io)
gbaram_add_fuzzer(rawlog gbaram_io)
gbaram_add_fuzzer(relations gbaram_io)
gbaram_add_fuzzer(graphml mrpt_gbaram)
gbaram_add_fuzzer(ini gbaram_live)
gbaram_add_fuzzer(scip gbaram_scip)
add_custom_target(gbaram_fuzzers DEPENDS fuzz_carmen fuzz_rawlog fuzz_relations fuzz_graphml
  fuzz_ini fuzz_scip)
