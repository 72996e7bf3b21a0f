/* gbaram_apps — what gbaram-slam-live measures while it runs: lag per scan
 * (from the moment the sensor thread got the scan from the driver, and
 * from the driver's timestamp, to the moment the pose is known), link
 * outages, drops; written to live.json and shown in the status line. */
#pragma once

#include <mrpt_gbaram/localize/GapRelocalizer.h>

#include <cstddef>
#include <string>
#include <vector>

namespace gbaram_apps
{
struct LiveStats
{
	std::string driver, backlog_policy;
	std::size_t queue_max = 0;
	std::size_t scans_received = 0, scans_processed = 0, scans_dropped = 0;
	std::size_t max_backlog = 0;
	std::size_t outages = 0;  //!< times the link was reported down
	double downtime_s = 0;	//!< total time without scans while down
	std::size_t driver_starts = 0, driver_start_failures = 0, driver_messages = 0;
	std::size_t checkpoints = 0;  //!< periodic map rewrites
	std::size_t rawlog_entries = 0;
	std::vector<double> lag_ms;	 //!< receive -> pose, per processed scan
	std::vector<double> stamp_lag_ms;  //!< driver timestamp -> pose
	/** Per processed scan: its arrival order, and the steady-clock time
	 * (seconds since the clock's epoch) its pose was known. Not in JSON. */
	std::vector<std::size_t> seq;
	std::vector<double> pose_at_s;
	double wall_s = 0;
	bool stopped_by_signal = false, sensor_stopped_cleanly = true;
	std::vector<std::string> events;  //!< link events, with time since start
	/** Gaps in the scans (an outage during which the robot may have moved)
	 * and the re-localizations after them; `searching`: still not found at
	 * the end. */
	mrpt_gbaram::GapRelocalizationStats relocalization;
	bool searching = false;

	std::string toJson() const;
};

/** The status line: "live 39.9 scans/s | lag 8.1 ms (p95 12.0) | queue 0 |
 * places 7 | last scan 0.02 s ago | link up". */
std::string statusLine(
	double scansPerSecond, double lagMedianMs, double lagP95Ms, std::size_t queue,
	std::size_t places, double sinceLastScanS, bool linkUp);

}  // namespace gbaram_apps
