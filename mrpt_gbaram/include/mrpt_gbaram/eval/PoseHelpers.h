/* mrpt_gbaram — pose algebra and time look-ups on trajectories, shared by
 * the evaluation code (RelationMetric.h, TrajectoryError.h). */
#pragma once

#include <mrpt/math/TPose2D.h>
#include <mrpt_gbaram/eval/Trajectory.h>

#include <cstddef>
#include <optional>

namespace mrpt_gbaram
{
/** a⁻¹ ⊕ b: pose b expressed in the frame of pose a (phi wrapped to ±π). */
mrpt::math::TPose2D relativePose(const mrpt::math::TPose2D& a, const mrpt::math::TPose2D& b);

/** a ⊕ b: pose b (given in the frame of a) in a's parent frame. */
mrpt::math::TPose2D composePose(const mrpt::math::TPose2D& a, const mrpt::math::TPose2D& b);

/** Index of the pose of `traj` nearest in time to `t` (binary search; on a
 * tie the earlier pose), or nullopt if `traj` is empty or the nearest pose
 * is more than `maxTimeGap` s away. `traj` must be sorted by time (not
 * checked here; see requireSortedByTime). */
std::optional<std::size_t> nearestInTime(const Trajectory& traj, double t, double maxTimeGap);

/** @throws std::invalid_argument (message mentions `what`) unless `traj` is
 * sorted by non-decreasing t. */
void requireSortedByTime(const Trajectory& traj, const char* what);

}  // namespace mrpt_gbaram
