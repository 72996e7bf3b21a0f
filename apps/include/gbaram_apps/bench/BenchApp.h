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

#include <gbaram_apps/bench/BenchArgs.h>
#include <gbaram_apps/bench/BenchReport.h>
#include <gbaram_apps/bench/BenchSuite.h>

#include <optional>
#include <string>
#include <vector>

namespace gbaram_apps
{
/** initialize() (AppBase) parses the arguments and loads the suite:
 * UsageError on a bad command line, std::runtime_error (one line, naming
 * the file, section and key) on a bad suite. */
class BenchApp : public AppBase
{
   public:
	BenchApp();
	/** Runs the suite; returns the exit code: 0 when every run finished,
	 * 1 when a run failed (its row says why), 130 on SIGINT/SIGTERM (the
	 * tables then hold the runs finished so far). */
	int run() override;

	const std::vector<BenchRow>& rows() const { return rows_; }
	const BenchSuite& suite() const { return suite_; }

   private:
	void addOptions(CLI::App& cli) override;
	void configure() override;
	void runLog(const BenchLog& log);
	void writeTables() const;

	BenchArgs args_;
	BenchSuite suite_;
	BenchContext ctx_;
	std::vector<BenchRow> rows_;
	bool failed_ = false;
};

}  // namespace gbaram_apps
