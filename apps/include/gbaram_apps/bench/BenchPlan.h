/* gbaram_apps — the runs gbaram-bench makes of one log (every method
 * configuration of the suite, with and without odometry) and running them
 * a few at a time, each in its own process (BenchProcess.h). */
#pragma once

#include <gbaram_apps/bench/BenchProcess.h>
#include <gbaram_apps/bench/BenchSuite.h>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace gbaram_apps
{
/** A run of one log: which method/config, and where its files go. */
struct PlannedRun
{
	BenchMethodConfig config;
	bool odometry = false;
	std::string dir;  //!< OUT/runs/<log>_<method>_<config>_odo-<on|off>
	std::string label;	//!< "<method> <config> odo <on|off>"
};

/** Every configuration of the suite with each odometry mode, in that
 * order. */
std::vector<PlannedRun> planRuns(
	const BenchSuite& suite, const std::string& outDir, const BenchLog& log);

/** Runs `plan` over `scans`, at most suite.jobs children at a time (timeout
 * suite.run_timeout_s), calling finished(i, result) in the order the runs
 * end; a line on stderr every 30 s names the runs still going. Returns
 * false when stopped by SIGINT/SIGTERM (StopSignals): the running children
 * are killed. */
bool runPlanned(
	const std::vector<ScanRecord>& scans, const std::vector<PlannedRun>& plan,
	const BenchSuite& suite, const std::string& logName,
	const std::function<void(std::size_t, BenchChildResult&&)>& finished);

}  // namespace gbaram_apps
