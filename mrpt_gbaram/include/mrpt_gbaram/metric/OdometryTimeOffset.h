/* mrpt_gbaram — a constant time offset between odometry and scans, found
 * by comparing how the matched heading and the odometry heading turn: the
 * shift of the odometry's time that makes them turn together. */
#pragma once

#include <mrpt/poses/CPose2D.h>

#include <optional>
#include <vector>

namespace mrpt_gbaram
{
class OdometryTimeOffset
{
   public:
	/** Offsets are searched in [-max_offset, +max_offset] [s]. */
	void configure(double max_offset) { max_offset_ = max_offset; }
	void reset();

	/** One scan at time t [s]: its matched heading, and the odometry then. */
	void add(double t, double scanPhi, const std::optional<mrpt::poses::CPose2D>& odo);

	/** The offset [s], positive when the odometry lags the scans (its
	 * reading at t is the robot's pose at t - offset), to 0.01 s; none
	 * while the robot has turned less than a full turn in total or without
	 * odometry. Costs O(scans x offsets): call it at the end of a run. */
	std::optional<double> estimate() const;

   private:
	double max_offset_ = 1.0;
	std::vector<double> t_, scan_, odo_;  //!< headings unwrapped
};

}  // namespace mrpt_gbaram
