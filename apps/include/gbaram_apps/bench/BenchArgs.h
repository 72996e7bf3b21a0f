/* gbaram_apps — the command line of gbaram-bench (CLI11):
 *   gbaram-bench [--out DIR] [--quick] [--jobs N] SUITE.ini     suite mode
 *   gbaram-bench [--benchmark_*=...]                            microbenchmarks */
#pragma once

#include <gbaram_apps/run/AppBase.h>

#include <optional>
#include <string>

namespace gbaram_apps
{
struct BenchArgs
{
	std::string suite, out_dir = "bench_out";
	bool quick = false;
	std::optional<unsigned> jobs;
};

/** The --help text besides the options (both modes). */
AppHelp benchHelp();

/** SUITE.ini, --out, --quick, --jobs. */
void addBenchOptions(CLI::App& cli, BenchArgs& a);

/** False when gbaram-bench runs its Google Benchmark microbenchmarks:
 * every argument is a --benchmark_* option (or there is none). */
bool isSuiteMode(int argc, const char* const* argv);

}  // namespace gbaram_apps
