/* gbaram_apps — each benchmark run in a process of its own (fork), so that
 * its peak memory is its own, a crash or a hang of one method cannot take
 * the benchmark down, and two runs can go side by side on two cores. The
 * scans are loaded once by the parent and shared copy-on-write.
 *
 * The child writes into its run folder:
 *   trajectory.txt   `t x y theta` per scan (TrajectoryFile.h)
 *   run.ini          [RUN] scans, wall_s, data_s, scan_median_ms,
 *                    scan_p95_ms, nodes, edges (gbaram), note
 *   grid.gridmap.gz  this plugin's grid (gbaram only)
 *   error.txt        the one-line error, when the run failed
 * each atomically, then exits. */
#pragma once

#include <gbaram_apps/bench/BenchRun.h>

#include <sys/types.h>

#include <optional>
#include <string>

namespace gbaram_apps
{
/** A run going on in a child process. */
struct BenchChild
{
	pid_t pid = -1;
	std::string dir;
	double started_s = 0;  //!< steady-clock seconds at start
};

/** Forks a child that runs `spec` over `scans` and writes into `dir`
 * (created). Throws std::runtime_error if fork fails. */
BenchChild startBenchChild(
	const std::vector<ScanRecord>& scans, const BenchRunSpec& spec, const std::string& dir);

/** What a finished child left. */
struct BenchChildResult
{
	std::string status = "ok";	//!< or the error / the signal that ended it
	mrpt_gbaram::Trajectory trajectory;
	std::size_t scans = 0;
	double wall_s = 0, data_s = 0, scan_median_ms = 0, scan_p95_ms = 0;
	double peak_rss_mb = 0;
	std::optional<std::size_t> nodes, edges;
	std::string note;  //!< the run's remark, or why it timed out
};

/** Non-blocking: the result if the child has ended, nullopt if it still
 * runs. A child running longer than `timeout_s` is killed (status
 * "timeout"). */
std::optional<BenchChildResult> pollBenchChild(const BenchChild& child, double timeout_s);

/** Kills a child (SIGKILL) and reaps it. */
void killBenchChild(const BenchChild& child);

/** Seconds of the steady clock (the time base of BenchChild::started_s). */
double steadySeconds();

}  // namespace gbaram_apps
