// gbaram-bench: the benchmark suite against MRPT's ICP-SLAM (SUITE.ini), or
// the Google Benchmark microbenchmarks (only --benchmark_* options). See --help.
#include <gbaram_apps/bench/BenchApp.h>

#include "micro.h"

int main(int argc, char** argv)
{
	if (!gbaram_apps::isSuiteMode(argc, argv)) return runMicrobenchmarks(argc, argv);
	gbaram_apps::BenchApp app;
	return gbaram_apps::runApp(app, argc, argv);
}
