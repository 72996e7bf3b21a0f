/* gbaram_test — a long, bare building: a rectangular ring of 2 m wide
 * corridors, 64 m along x and 14 m along y, with only a few door recesses,
 * driven once around (a closed loop) at 1 m/s, with wheel odometry that lags
 * the scans by a constant time offset, slips (says the robot drives on while
 * it stands still) and jumps once. MRPT only; the ray casting is SimWorld's.
 *
 * Layout (metres, map frame): outer walls x = 0..64, y = 0..14; inner block
 * x = 2..62, y = 2..12; the path's centre line is the rectangle x = 1..63,
 * y = 1..13 with rounded corners (radius 1 m), counter-clockwise, starting at
 * (4, 1) heading +x. Door recesses (1 x 0.3 m) every 8 m or so, alternating
 * between the walls, are the only features. */
#pragma once

#include "SimWorld.h"

#include <mrpt/poses/CPose2D.h>

#include <cstdint>
#include <vector>

namespace gbaram_test
{
struct CorridorRunOptions
{
	double v = 1.0;	 ///< speed [m/s] (corners: min(v, 0.4 rad/s x 1 m))
	double hz = 10.0;  ///< scan (and odometry) rate [Hz]
	/** The robot stands still for stopSeconds when it has driven stopAtS
	 * metres; meanwhile the wheels slip (odometry drives on at v). */
	double stopAtS = 118.0;
	double stopSeconds = 2.0;
	/** Odometry jumps by (jumpXY, 0, jumpPhi) in the robot frame once, after
	 * jumpAtS metres. */
	double jumpAtS = 40.0;
	double jumpXY = 1.0;
	double jumpPhi = mrpt::DEG2RAD(4.0);
	/** Odometry reads the robot's pose of timeOffset seconds earlier
	 * (rounded to whole scan periods). */
	double timeOffset = 0.3;
	double odoScaleError = 0.02;  ///< odometry distance = true x (1 + this)
	double odoHeadingBias = mrpt::DEG2RAD(0.5);	 ///< odometry heading error [rad/m]
	ScanSimOptions scans = defaultScans();

	/** 1081 beams over 270 deg, 30 m max range, 1.5 cm noise, seed 3. */
	static ScanSimOptions defaultScans()
	{
		ScanSimOptions s;
		s.beams = 1081;
		s.maxRange = 30.0;
		s.rangeNoiseStd = 0.015;
		s.seed = 3;
		return s;
	}
};

struct CorridorRun
{
	mrpt_gbaram::Trajectory gt;	 ///< one pose per scan
	std::vector<double> pathS;	///< distance driven at each pose [m]
	std::vector<mrpt::poses::CPose2D> odometry;	 ///< odometry reading per scan
	std::vector<mrpt::obs::CObservation2DRangeScan::Ptr> scans;
	double length = 0;	///< [m] the whole path
};

/** The ground-truth grid of the long-corridor building (free 1, wall 0). */
mrpt::maps::COccupancyGridMap2D makeLongCorridorWorld(double resolution = 0.05);

/** One lap around makeLongCorridorWorld(), its scans and its odometry. */
CorridorRun simulateCorridorRun(const CorridorRunOptions& o = CorridorRunOptions());

/** Least-squares slope of the heading error (estimate - truth, unwrapped)
 * against the distance driven, in radians per 100 m; `est` and `gt` pose by
 * pose (same length and times). */
double headingDriftPer100m(
	const mrpt_gbaram::Trajectory& est, const mrpt_gbaram::Trajectory& gt,
	const std::vector<double>& pathS);

}  // namespace gbaram_test
