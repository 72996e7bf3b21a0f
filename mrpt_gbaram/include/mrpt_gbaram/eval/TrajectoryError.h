/* mrpt_gbaram — absolute trajectory error (ATE) against a full ground-truth
 * path, after the best rigid SE(2) alignment (no scale). */
#pragma once

#include <mrpt_gbaram/eval/Trajectory.h>

#include <cstddef>

namespace mrpt_gbaram
{
struct ATEReport
{
	double rmse_m = 0, mean_m = 0, max_m = 0;  ///< position errors, metres
	std::size_t matched = 0;  ///< estimated poses with a gt pose in time
	std::size_t missing = 0;  ///< estimated poses without one
	/** Rigid transform applied to the estimate: aligned = alignment ⊕ est.
	 * Identity when matched == 0. */
	mrpt::math::TPose2D alignment;
};

/** Each pose of `est` is matched with the pose of `gt` nearest in time (at
 * most `maxTimeGap` s away, else counted as missing). The rigid transform
 * (R, t) minimising Σ |R·p_est + t − p_gt|² over the matched positions is
 * found in closed form (Horn/Umeyama in 2D, no scale: centroids, then
 * θ = atan2 of the cross-covariance), and the errors |R·p_est + t − p_gt|
 * are summarised. Headings do not enter the alignment or the error.
 * With no match, everything is zero. `est` may be in any order.
 * @throws std::invalid_argument if `gt` is not sorted by time or maxTimeGap
 *         is negative / NaN. */
ATEReport absoluteTrajectoryError(
	const Trajectory& est, const Trajectory& gt, double maxTimeGap = 0.05);

/** Returns `traj` with every pose replaced by alignment ⊕ pose (times kept).*/
Trajectory alignTrajectory(const Trajectory& traj, const mrpt::math::TPose2D& alignment);

}  // namespace mrpt_gbaram
