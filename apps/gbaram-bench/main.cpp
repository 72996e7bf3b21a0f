// gbaram-bench: the benchmark suite against MRPT's ICP-SLAM (SUITE.ini), or
// the Google Benchmark microbenchmarks (no suite given). See --help.
#include <gbaram_apps/bench/BenchApp.h>

#include <cstdio>
#include <exception>
#include <string>

#include "micro.h"

int main(int argc, char** argv)
{
	try
	{
		if (argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h"))
			return std::printf("%s", gbaram_apps::benchUsage().c_str()) < 0;
		if (!gbaram_apps::isSuiteMode(argc, argv)) return runMicrobenchmarks(argc, argv);
		gbaram_apps::BenchApp app;
		if (!app.initialize(argc, argv)) return 0;
		return app.run();
	}
	catch (const std::exception& e)
	{
		std::fprintf(stderr, "gbaram-bench: error: %s\n", e.what());
		return 2;
	}
}
