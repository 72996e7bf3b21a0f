/* gbaram_test — people walking in the corridor loop of SimWorld.h (issue
 * #10): discs that the simulated laser sees as well as the walls, and the
 * ground-truth queries needed to count ghost cells in a built map.
 *
 * Every person walks the loop's corridor, i.e. the robot's own corridor:
 *  - person 0 walks clockwise, against the robot, starting a few metres
 *    ahead of it in the same (bottom) corridor, so it walks towards it;
 *  - person 1 walks with the robot at the robot's own speed, a few metres
 *    ahead (it follows the robot's path, shifted in time);
 *  - the others walk counter-clockwise (even index) or clockwise (odd).
 * Walkers follow the loop's rectangle x=1..23, y=1..15 inset by their
 * lateral offset (so they stay off the robot's centre line). Speeds, radii,
 * offsets and start points are drawn from the seed. MRPT only. */
#pragma once

#include "SimWorld.h"

#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/math/TPoint2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt_gbaram/eval/Trajectory.h>

#include <cstdint>
#include <vector>

namespace gbaram_test
{
struct Person
{
	double radius = 0.25;  ///< disc radius [m]
	double speed = 1.0;	 ///< [m/s]; the follower's is the robot's own
	int dir = 1;  ///< +1 counter-clockwise (with the robot), -1 clockwise
	double s0 = 0;	///< start arclength on the inset rectangle [m]
	double offset = 0.5;  ///< inset of the rectangle (> 0: inside the centre line) [m]
	/** Follower: at the robot's pose `lead` seconds later, shifted `offset`
	 * to the left of the robot's heading. */
	bool follower = false;
	double lead = 0;  ///< [s], follower only
};

struct PeopleOptions
{
	unsigned count = 5;	 ///< at least 2 (the two roles above)
	uint32_t seed = 1;	///< draws speeds, radii, offsets and starts
	double minSpeed = 0.5, maxSpeed = 1.5;	///< [m/s]
	double minRadius = 0.2, maxRadius = 0.3;  ///< [m]
};

/** The people of a run whose robot drives `robot` (makeLoopTrajectory()). */
class PeopleWorld
{
   public:
	PeopleWorld(const mrpt_gbaram::Trajectory& robot, const PeopleOptions& o = PeopleOptions());

	const std::vector<Person>& people() const { return people_; }
	/** Centre of person k at robot pose index i (time robot[i].t). */
	mrpt::math::TPoint2D position(std::size_t k, std::size_t i) const;

	/** Cuts every beam of `scans` (one per robot pose, as simulateScans()
	 * makes them) at the nearest person it crosses, with Gaussian range
	 * noise `noiseStd` (seeded by the options' seed) on those beams. A beam
	 * with no wall hit becomes valid when it hits a person. Returns the
	 * number of beams that hit a person. */
	std::size_t addToScans(
		std::vector<mrpt::obs::CObservation2DRangeScan::Ptr>& scans, double noiseStd) const;

   private:
	mrpt_gbaram::Trajectory robot_;
	std::vector<Person> people_;
	uint32_t seed_;
};

/** Ground truth: is every cell of the static `world` within `margin` of
 * (x, y) free? (Walls, pillars and unknown space are not.) */
bool freeInStaticWorld(
	const mrpt::maps::COccupancyGridMap2D& world, double x, double y, double margin);

/** Ghost cells: cells of `map` whose occupancy probability is at least
 * `minOccupied` (1 - MRPT's free probability) and whose centre, taken to
 * the world frame by `mapToWorld`, is freeInStaticWorld() with `margin`. */
std::size_t countGhostCells(
	const mrpt::maps::COccupancyGridMap2D& world, const mrpt::maps::COccupancyGridMap2D& map,
	const mrpt::math::TPose2D& mapToWorld, double margin, double minOccupied);

}  // namespace gbaram_test
