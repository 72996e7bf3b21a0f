/* gbaram_apps — the figures of one run, as written to summary.json. */
#pragma once

#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace gbaram_apps
{
struct RunSummary
{
	std::string version, input, config_file;
	std::size_t scans = 0;	//!< laser scans read from the input
	std::size_t scans_matched = 0, scans_skipped = 0, recoveries = 0;
	std::size_t keyframes = 0;
	/** Loop closure (KeyframeGraph::LoopStats): candidates matched, loop
	 * closures verified, candidates rejected, closures switched off by the
	 * back end, failed optimizations. */
	std::size_t loops_proposed = 0, loops_verified = 0, loops_rejected = 0;
	std::size_t loops_switched_off = 0, loop_optimizer_failures = 0;
	/** Scans with a flat fitness direction; odometry increments refused as
	 * jumps; scans matched with the odometry prior weighed down. */
	std::size_t degenerate_scans = 0, odometry_rejected = 0, odometry_distrusted = 0;
	/** Odometry-held matches re-matched without odometry, and of those the
	 * laser-only match kept (OdometryRecheck.h). */
	std::size_t odometry_rechecks = 0, odometry_overruled = 0;
	/** The odometry-scan time offset [s] (positive: odometry lags); NaN
	 * when none was found (null in JSON). */
	double odometry_time_offset_s = std::numeric_limits<double>::quiet_NaN();
	std::size_t nodes = 0, edges = 0;  //!< places and links of the topological map
	double data_duration_s = 0, wall_s = 0, realtime_factor = 0;
	double scan_ms_median = 0, scan_ms_p95 = 0;
	uint64_t seed = 0;
	bool odometry = false, truncated = false, interrupted = false;
	mrpt_gbaram::BeamCounts beams;
	std::vector<std::string> warnings;

	/** summary.json: one `"key": value` per line (nlohmann::json, indent
	 * 2), keys in a fixed order, the durations to 6 significant digits. */
	std::string toJson() const;
};

}  // namespace gbaram_apps
