/* gbaram_apps — one benchmark run: a SLAM method over scans already in
 * memory, timed per scan. The method is this plugin
 * (CMetricMapBuilderGBARAM, configured by a gbaram-slam INI), MRPT's
 * ICP-SLAM (mrpt::slam::CMetricMapBuilderICP, configured by an icp-slam
 * INI, sections [MappingApplication] and [ICP], exactly as MRPT's icp-slam
 * application reads them) or MRPT's RBPF grid mapping (BenchRbpf.h). All
 * get the same scans; with odometry on, each scan's odometry goes first, as
 * a CObservationOdometry for ICP-SLAM. */
#pragma once

#include <gbaram_apps/io/ScanSource.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt_gbaram/eval/Trajectory.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace gbaram_apps
{
struct BenchRunSpec
{
	std::string method;	 //!< "gbaram", "icp-slam" or "rbpf-slam"
	std::string config_file;
	bool odometry = false;
	uint64_t seed = 1;	//!< gbaram and rbpf-slam
};

struct BenchRunOutput
{
	mrpt_gbaram::Trajectory trajectory;	 //!< one pose per scan, scan time stamps
	std::vector<double> scan_ms;  //!< processing time of each scan
	double wall_s = 0;	//!< total processing time (reading excluded)
	double data_s = 0;	//!< time stamp of the last scan minus the first
	std::optional<std::size_t> nodes, edges;  //!< places and links (gbaram)
	std::optional<mrpt::maps::COccupancyGridMap2D> grid;  //!< gbaram's grid
	std::string note;  //!< a remark on how the run went (results.csv `note`)
};

/** Sets wall_s (the sum of scan_ms) and data_s (the trajectory's time
 * span). */
void finishBenchTiming(BenchRunOutput& out);

/** Reads every scan of `file` (at most `maxScans`, 0 = all) into memory. */
std::vector<ScanRecord> loadScans(
	const std::string& file, const std::string& sensorLabel, std::size_t maxScans);

/** Runs `spec` over `scans`. Throws std::runtime_error naming the config
 * file on a bad config. */
BenchRunOutput runBench(const std::vector<ScanRecord>& scans, const BenchRunSpec& spec);

}  // namespace gbaram_apps
