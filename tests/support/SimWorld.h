/* gbaram_test — a simulated office floor, a ground-truth path through it and
 * the laser scans a robot driving that path would record; and a small room
 * for single-scan matching. MRPT only.
 *
 * Layout (metres, map frame; see SimWorld.cpp for every room and pillar):
 *  - a rectangular corridor loop: outer walls x=0..24, y=0..16, inner block
 *    x=2..22, y=2..14, so the corridor is 2 m wide everywhere;
 *  - the loop's centre line is the rectangle x=1..23, y=1..15;
 *  - rooms, doorways and alcoves off both sides of the corridor, pillars and
 *    random clutter (boxes) along the walls; no two corridors look alike.
 *  - everything not reachable is unknown (0.5); walls are occupied (0.0).
 */
#pragma once

#include <mrpt/core/bits_math.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt_gbaram/eval/Trajectory.h>

#include <cstdint>
#include <vector>

namespace gbaram_test
{
struct WorldOptions
{
	double resolution = 0.05;  ///< cell size [m]
	double wallThickness = 0.20;  ///< walls grown around the free space [m]
	unsigned clutterCount = 60;	 ///< random boxes stuck to the corridor walls
	uint32_t clutterSeed = 1;  ///< seed of the clutter placement
};

/** Ground-truth grid of the corridor-loop floor (free = 1, occupied = 0). */
mrpt::maps::COccupancyGridMap2D makeCorridorLoopWorld(const WorldOptions& opts = WorldOptions());

struct TrajectoryOptions
{
	unsigned loops = 1;	 ///< times around the loop
	double v = 0.5;	 ///< speed on straight parts [m/s]
	double hz = 10.0;  ///< pose (= scan) rate [Hz]
	double t0 = 0.0;  ///< time of the first pose [s]
	double cornerRadius = 1.0;	///< radius of the rounded corners [m]
	/** Max angular speed [rad/s]: in the corners the speed drops to
	 * min(v, maxOmega * cornerRadius). */
	double maxOmega = 0.4;
	/** Start point on the bottom corridor's centre line (y = 1), heading +x;
	 * the path runs counter-clockwise and ends back at the start. */
	double startX = 12.0;
};

/** Ground-truth path along the loop's centre line, sampled every 1/hz s:
 * the first pose is at t0 (the start pose), the last one at the last sample
 * time <= the end of the last loop (so at most v/hz short of the start).
 * Times are rounded through mrpt::Clock, so they equal exactly
 * mrpt::Clock::toDouble() of the simulated scans' timestamps. */
mrpt_gbaram::Trajectory makeLoopTrajectory(const TrajectoryOptions& opts = TrajectoryOptions());

/** Length [m] of one loop of the path makeLoopTrajectory() drives. */
double loopLength(const TrajectoryOptions& opts = TrajectoryOptions());

struct ScanSimOptions
{
	size_t beams = 1081;
	double aperture = mrpt::DEG2RAD(270.0);	 ///< 270 deg field of view [rad]
	double maxRange = 30.0;	 ///< [m]; beams with no hit within it are invalid
	double rangeNoiseStd = 0.01;  ///< Gaussian noise added to ranges [m]
	uint32_t seed = 1;	///< noise seed: same seed, same scans
	/** Worker threads for ray casting (0 = hardware concurrency). Results do
	 * not depend on it: noise is added afterwards in scan order. */
	unsigned threads = 0;
};

/** One scan per pose of `gt`: label "LASER", timestamp
 * mrpt::Clock::fromDouble(pose.t), sensor pose zero, right-to-left. */
std::vector<mrpt::obs::CObservation2DRangeScan::Ptr> simulateScans(
	const mrpt::maps::COccupancyGridMap2D& world, const mrpt_gbaram::Trajectory& gt,
	const ScanSimOptions& opts = ScanSimOptions());

/** A 6 x 5 m room (x = 0..6, y = 0..5) with an alcove, an L-shaped box, a
 * pillar and a box on the south wall: nothing symmetric, so a scan has one
 * best pose. Walls are occupied (0), the room free (1), the rest unknown. */
mrpt::maps::COccupancyGridMap2D makeRoomWorld(float resolution = 0.05f);

/** One scan of `world` taken at `pose` (time 0): 541 beams over 270 deg,
 * 12 m max range, 1 cm range noise drawn with `seed`, one thread. */
mrpt::obs::CObservation2DRangeScan::Ptr simulateScanAt(
	const mrpt::maps::COccupancyGridMap2D& world, const mrpt::math::TPose2D& pose,
	uint32_t seed = 1);

}  // namespace gbaram_test
