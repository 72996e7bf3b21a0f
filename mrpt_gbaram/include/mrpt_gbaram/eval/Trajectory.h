/* mrpt_gbaram — a timestamped 2D trajectory, the common currency of the
 * builder, the outputs and the evaluation code. */
#pragma once

#include <mrpt/math/TPose2D.h>

#include <vector>

namespace mrpt_gbaram
{
/** One pose of a trajectory. `t` is in seconds (mrpt::Clock::toDouble() of
 * the scan's own timestamp, or the CARMEN ipc_timestamp). */
struct TimedPose2D
{
	double t = 0;
	mrpt::math::TPose2D pose;
};

/** Poses in increasing time order. */
using Trajectory = std::vector<TimedPose2D>;

}  // namespace mrpt_gbaram
