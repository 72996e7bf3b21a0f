/* gbaram_apps — the input log written back as an MRPT rawlog with each
 * scan's estimated pose beside it (gbaram-slam --out-rawlog FILE).
 *
 * Beside each processed scan: an mrpt::obs::CObservationRobotPose with
 * sensorLabel "GBARAM", the scan's timestamp and the pose as a
 * CPose3DPDFGaussian (x, y, yaw from the trajectory; z, pitch, roll 0) whose
 * (x, y, yaw) covariance block is the builder's per-scan covariance
 * (CMetricMapBuilderGBARAM::scanCovariances()); z, pitch and roll, not
 * estimated, have a variance of 1e-8, so the 6x6 matrix is positive
 * definite.
 *
 * Format: a rawlog input keeps its format. Action / sensory-frame pairs:
 * the pose goes into the scan's CSensoryFrame; observations only: the
 * pose follows the scan. Every other object is copied unchanged, except the
 * GBARAM poses of an earlier run, which are replaced. A CARMEN
 * input is written in the observations-only format: per scan a
 * CObservationOdometry (label "ODOMETRY", when the log has odometry), the
 * CObservation2DRangeScan and the pose. The file holds the input up to the
 * last processed scan; scans skipped by rawlog_offset are copied without a
 * pose. Written gzip-compressed (as MRPT writes rawlogs), atomically. */
#pragma once

#include <mrpt/math/CMatrixFixed.h>
#include <mrpt/obs/CObservationRobotPose.h>
#include <mrpt_gbaram/eval/Trajectory.h>

#include <cstddef>
#include <string>
#include <vector>

namespace gbaram_apps
{
/** What the run estimated, one entry per processed scan, in order. */
struct EstimatedPoses
{
	mrpt_gbaram::Trajectory trajectory;
	std::vector<mrpt::math::CMatrixDouble33> cov;  //!< (x, y, phi), as trajectory
};

/** The rawlog observation of one estimated pose (see the file comment). */
mrpt::obs::CObservationRobotPose::Ptr makePoseObservation(
	const mrpt_gbaram::TimedPose2D& pose, const mrpt::math::CMatrixDouble33& cov,
	mrpt::Clock::time_point timestamp);

/** Throws std::runtime_error "cannot write '<path>': <why>" unless a file
 * can be created at `path`: its folder exists and takes a new file, and
 * `path` is not a folder. A folder equal to `createdLater` (the output
 * folder, made by the run) is accepted without looking. */
void checkWritable(const std::string& path, const std::string& createdLater = "");

/** Writes `input` (a rawlog or CARMEN log, read as openScanSource() reads
 * it, laser `sensorLabel`) back to `path` with the poses: the scans from
 * number `offset` on get poses.trajectory[0], [1], ... Throws
 * std::runtime_error naming the file on failure, std::logic_error when a
 * scan's time is not its pose's. */
void writeRawlogWithPoses(
	const std::string& path, const std::string& input, const std::string& sensorLabel,
	std::size_t offset, const EstimatedPoses& poses);

}  // namespace gbaram_apps
