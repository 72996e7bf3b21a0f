/* gbaram_apps — the map folder gbaram-slam writes: the hybrid map
 * (trajectory.txt, grid.gridmap.gz, topology.graphml, topology.dot,
 * hybrid.png; see HybridMap.h), grid.png, trajectory.png, map.simplemap,
 * summary.json and config.ini. Every file is written atomically. */
#pragma once

#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>

#include <cstdint>
#include <string>
#include <vector>

namespace gbaram_apps
{
/** The figures of one run, as written to summary.json. */
struct RunSummary
{
	std::string version, input, config_file;
	std::size_t scans = 0;	//!< laser scans read from the input
	std::size_t scans_matched = 0, scans_skipped = 0, recoveries = 0;
	std::size_t keyframes = 0;
	std::size_t nodes = 0, edges = 0;  //!< places and links of the topological map
	double data_duration_s = 0, wall_s = 0, realtime_factor = 0;
	double scan_ms_median = 0, scan_ms_p95 = 0;
	uint64_t seed = 0;
	bool odometry = false, truncated = false, interrupted = false;
	mrpt_gbaram::BeamCounts beams;
	std::vector<std::string> warnings;

	std::string toJson() const;
};

/** Writes the whole folder (created if needed): the hybrid map
 * (saveHybridMap: topology.graphml, topology.dot, grid.gridmap.gz,
 * hybrid.png, trajectory.txt), then map.simplemap, grid.png,
 * trajectory.png, config.ini and summary.json. `configText` is the INI
 * actually used. Returns the paths written. */
std::vector<std::string> writeMapFolder(
	const std::string& dir, const mrpt_gbaram::CMetricMapBuilderGBARAM& builder,
	const RunSummary& summary, const std::string& configText);

}  // namespace gbaram_apps
