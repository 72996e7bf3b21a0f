/* gbaram_apps — the suite mode of gbaram-bench:
 *   gbaram-bench [--out DIR] [--quick] [--jobs N] SUITE.ini
 * runs every log of the suite with every configuration of this plugin and
 * of MRPT's ICP-SLAM, with and without odometry (BenchSuite.h), each run in
 * its own process (BenchProcess.h), scores it with the Kümmerle relation
 * metric, and writes into DIR:
 *   results.csv, results.md        the tables (BenchReport.h), rewritten
 *                                  atomically after every run
 *   <log>-trajectories.png         every run's path over this plugin's grid
 *   <log>-error.png                relation error over time
 *   runs/<log>_<method>_<config>_odo-<on|off>/   each run's own files
 *                                  (trajectory.txt, run.ini, grid.gridmap.gz) */
#pragma once

#include <gbaram_apps/bench/BenchReport.h>
#include <gbaram_apps/bench/BenchSuite.h>
#include <mrpt/system/COutputLogger.h>

#include <optional>
#include <string>
#include <vector>

namespace gbaram_apps
{
struct BenchArgs
{
	std::string suite, out_dir = "bench_out";
	bool quick = false, help = false;
	std::optional<unsigned> jobs;
	std::vector<std::string> argv;	//!< the command line, for results.md
};

/** Parses the suite-mode arguments; throws std::invalid_argument with a
 * one-line message on bad usage. */
BenchArgs parseBenchArgs(int argc, const char* const* argv);

/** The --help text (suite mode and microbenchmark mode). */
std::string benchUsage();

/** True when the arguments ask for the suite mode: a non-option argument
 * (the suite), or --out / --quick / --jobs. Otherwise gbaram-bench runs
 * its Google Benchmark microbenchmarks. */
bool isSuiteMode(int argc, const char* const* argv);

class BenchApp : public mrpt::system::COutputLogger
{
   public:
	BenchApp();
	/** Parses and loads the suite (throws std::runtime_error, one line, on
	 * bad input). Returns false when there is nothing to run (--help). */
	bool initialize(int argc, const char* const* argv);
	/** Runs the suite; returns the exit code: 0 when every run finished,
	 * 1 when a run failed (its row says why), 130 on SIGINT/SIGTERM (the
	 * tables then hold the runs finished so far). */
	int run();

	const std::vector<BenchRow>& rows() const { return rows_; }
	const BenchSuite& suite() const { return suite_; }

   private:
	void runLog(const BenchLog& log);
	void writeTables() const;

	BenchArgs args_;
	BenchSuite suite_;
	BenchContext ctx_;
	std::vector<BenchRow> rows_;
	bool failed_ = false;
};

}  // namespace gbaram_apps
