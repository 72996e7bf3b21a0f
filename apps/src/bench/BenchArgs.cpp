#include <gbaram_apps/bench/BenchArgs.h>
#include <gbaram_apps/run/CliOptions.h>

namespace gbaram_apps
{
AppHelp benchHelp()
{
	AppHelp h;
	h.synopsis =
		"gbaram-bench [options] SUITE.ini\n"
		"gbaram-bench [--benchmark_filter=REGEX] [other --benchmark_* options]";
	h.description =
		"Suite mode: runs this plugin (once per seed), MRPT's ICP-SLAM and MRPT's RBPF\n"
		"grid mapping (once per seed, with odometry) on the suite's logs, with and\n"
		"without odometry, each run in its own process, and scores them with the\n"
		"Kuemmerle relation metric (or the ATE against a ground-truth path).";
	h.footer = R"(SUITE.ini: [BENCH] logs, gbaram, icp_slam, rbpf_slam, headline, odometry,
seeds, jobs, quick_max_scans, run_timeout_s, peer_timeout_s; per log
[LOG_<name>] file, relations, ground_truth, sensor_label; per configuration
[GBARAM_<name>], [ICP_<name>] and [RBPF_<name>] config.
See config/bench-radish.ini.
Writes into DIR (atomically, the tables after every run): results.csv (one
row per run, with its seed), results.md (the headline: mean and worst seed),
<log>-trajectories.png, <log>-error.png, and each run's trajectory.txt,
run.ini and grid.gridmap.gz in
runs/<log>_<method>_<config>_odo-<on|off>[_seed-<n>]/.
Exit code: 0 every run finished, 1 bad suite or a run failed (its row says
why), 2 bad command line, 130 interrupted (the tables hold the runs done).

Microbenchmark mode (no suite given, only --benchmark_* options): Google
Benchmark timings of the hot paths on a simulated room: fitness, one SSGA
scan (180, 361, 1081 beams), a grid update, one ARAM step (10 .. 10000
places).)";
	return h;
}

void addBenchOptions(CLI::App& cli, BenchArgs& a)
{
	cli.add_option("SUITE.ini", a.suite, "the benchmark suite (sections below)")
		->required()
		->type_name("");
	addTextOption(cli, "--out", a.out_dir, "DIR", "output folder (default bench_out)");
	cli.add_flag("--quick", a.quick, "only the first quick_max_scans scans of each log");
	addParsedOption(
		cli, "--jobs", a.jobs, "N", "runs at a time, 1..64 (default: [BENCH] jobs)",
		[](const std::string& v) {
		const uint64_t n = parseUnsignedArg(v, "--jobs");
		if (n < 1 || n > 64)
			throw std::invalid_argument("--jobs: expected an integer 1..64, got '" + v + "'");
		return static_cast<unsigned>(n);
		});
}

bool isSuiteMode(int argc, const char* const* argv)
{
	for (int i = 1; i < argc; i++)
		if (std::string(argv[i]).rfind("--benchmark_", 0) != 0) return true;
	return false;
}

}  // namespace gbaram_apps
