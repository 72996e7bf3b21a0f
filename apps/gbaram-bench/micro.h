// gbaram-bench's microbenchmark mode (micro.cpp).
#pragma once

/** Runs the Google Benchmark microbenchmarks with --benchmark_* options. */
int runMicrobenchmarks(int argc, char** argv);
