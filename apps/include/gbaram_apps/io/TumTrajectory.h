/* gbaram_apps — the trajectory in the TUM RGB-D format, for evo
 * (`evo_traj tum trajectory.tum --plot`) and other SLAM benchmark tools:
 * a '#' header line, then one line per pose
 *   timestamp tx ty tz qx qy qz qw
 * seconds and metres, tz = 0, the unit quaternion of a rotation by theta
 * about z (qx = qy = 0, qz = sin(theta/2), qw = cos(theta/2)); every value
 * printed with the shortest text that reads back to the same double. */
#pragma once

#include <mrpt_gbaram/eval/Trajectory.h>

#include <string>

namespace gbaram_apps
{
/** The text of trajectory.tum. */
std::string tumTrajectoryText(const mrpt_gbaram::Trajectory& traj);

/** Writes tumTrajectoryText(traj) to `path` atomically. */
void writeTumTrajectory(const std::string& path, const mrpt_gbaram::Trajectory& traj);

}  // namespace gbaram_apps
