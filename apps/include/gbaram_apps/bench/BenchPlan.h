/* gbaram_apps — the runs gbaram-bench makes of one log (every method
 * configuration of the suite, with and without odometry, once per seed for
 * the methods that take one) and running them a few at a time, each in its
 * own process (BenchProcess.h). */
#pragma once

#include <gbaram_apps/bench/BenchProcess.h>
#include <gbaram_apps/bench/BenchSuite.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace gbaram_apps
{
/** A run of one log: which method/config, and where its files go. */
struct PlannedRun
{
	BenchMethodConfig config;
	bool odometry = false;
	std::optional<uint64_t> seed;  //!< gbaram and rbpf-slam runs
	/** OUT/runs/<log>_<method>_<config>_odo-<on|off>[_seed-<n>] */
	std::string dir;
	std::string label;	//!< "<method> <config> odo <on|off>[ seed <n>]"
	double timeout_s = 0;  //!< suite.run_timeout_s (gbaram) or peer_timeout_s
};

/** Every configuration of the suite with each odometry mode and, for
 * methods that take a seed, each seed, in that order. rbpf-slam runs with
 * odometry on only (its motion model is the odometry), whatever the
 * suite's modes. */
std::vector<PlannedRun> planRuns(
	const BenchSuite& suite, const std::string& outDir, const BenchLog& log);

/** Runs `plan` over `scans`, at most suite.jobs children at a time (each
 * killed after its timeout_s), calling finished(i, result) in the order the runs
 * end; a line on stderr every 30 s names the runs still going. Returns
 * false when stopped by SIGINT/SIGTERM (StopSignals): the running children
 * are killed. */
bool runPlanned(
	const std::vector<ScanRecord>& scans, const std::vector<PlannedRun>& plan,
	const BenchSuite& suite, const std::string& logName,
	const std::function<void(std::size_t, BenchChildResult&&)>& finished);

}  // namespace gbaram_apps
