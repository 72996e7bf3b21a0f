/* mrpt_gbaram — a laser scan prepared for the hot loops: the valid beam
 * endpoints in the robot frame, computed once per scan (docs/DESIGN.md §3, eq. 6:
 * "precompute beam endpoints in the sensor frame"). */
#pragma once

#include <mrpt/maps/CPointsMap.h>
#include <mrpt/obs/CObservation2DRangeScan.h>

#include <cstddef>
#include <vector>

namespace mrpt_gbaram
{
/** Why beams were dropped when a scan was prepared. */
struct BeamCounts
{
	std::size_t total = 0;	//!< beams in the scan
	std::size_t valid = 0;	//!< beams kept
	std::size_t invalid_flag = 0;  //!< marked invalid by the driver/reader
	std::size_t non_finite = 0;	 //!< NaN or inf range
	std::size_t non_positive = 0;  //!< zero or negative range
	std::size_t max_range = 0;	//!< at or beyond maxRange (no return)
	std::size_t too_short = 0;	//!< shorter than the min_range option
	BeamCounts& operator+=(const BeamCounts& o);
};

/** Valid beams of one scan. Endpoints (x, y) are in the ROBOT frame (the
 * sensor's mounting pose applied), `range` and `angle` are the raw polar
 * reading in the sensor frame (for Algorithm 1, which walks the beam). */
struct ScanBeams
{
	std::vector<float> x, y;  //!< endpoint in the robot frame [m]
	std::vector<float> range;  //!< d_i [m]
	std::vector<float> angle;  //!< theta_i, in the robot frame [rad]
	float sensor_x = 0, sensor_y = 0;  //!< sensor origin in the robot frame [m]
	float max_range = 0;  //!< the scan's maxRange [m]
	BeamCounts counts;

	std::size_t size() const { return x.size(); }
	bool empty() const { return x.empty(); }

	/** Keeps every `step`-th beam (step >= 1); used by the SSGA to score on a
	 * decimated scan. */
	ScanBeams decimated(std::size_t step) const;
};

/** Prepares a scan: drops invalid, non-finite, non-positive and max-range
 * beams (counted), and drops beams shorter than `min_range` [m]. The
 * sensor's pose is projected to the plane (x, y, yaw). */
ScanBeams makeScanBeams(const mrpt::obs::CObservation2DRangeScan& scan, float min_range = 0.0f);

/** Beams from a points map (used by CSSGAMatcher, whose input is a points
 * map): every point is an endpoint, the sensor at the origin. */
ScanBeams makeScanBeams(const mrpt::maps::CPointsMap& points);

}  // namespace mrpt_gbaram
