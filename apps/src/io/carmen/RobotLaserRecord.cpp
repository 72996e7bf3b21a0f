/* gbaram_apps — the ROBOTLASER1 record of a CARMEN log. */
#include "CarmenRecords.h"
#include "../ScanLimits.h"

#include <mrpt/core/Clock.h>
#include <mrpt/poses/CPose3D.h>

#include <array>
#include <cmath>

namespace gbaram_apps::carmen
{
namespace
{
const char* const kMsg = "ROBOTLASER1";
/** Yaw offsets of a scan below this (rad) are below the print precision of
 * CLF files (6 decimals on start_angle and on the resolution, times N/2
 * beams) and are taken as zero, so Intel's laser stays centred. */
constexpr double kYawOffsetEpsilon = 1e-4;

/** The numbers of a ROBOTLASER1 line. */
struct RobotLaserLine
{
	std::size_t n = 0;	//!< readings, fields 9 .. 8+n
	double start = 0, fov = 0, res = 0, maxRange = 0, accuracy = 0;
	/** laser pose(3) robot pose(3) tv rv fwd_safety side_safety turn_axis
	 * ipc_timestamp (ipc_hostname: 0) logger_timestamp. */
	std::array<double, 14> tail{};
};

/** Checks the field counts and parses every number of the line but the
 * readings. Layout: name, 7 config fields, n, n ranges, m, m remissions,
 * then the 14 fields of RobotLaserLine::tail. */
RobotLaserLine readRobotLaserLine(const Tokens& tok)
{
	if (tok.size() < 10)
		throw LineError(std::string(kMsg) + ": only " + std::to_string(tok.size()) + " fields");
	RobotLaserLine l;
	l.n = count(tok, 8, kMsg, "num_readings");
	const std::size_t n = l.n;
	if (tok.size() < 10 + n)
		throw LineError(
			std::string(kMsg) + ": " + std::to_string(tok.size()) + " fields, too few for " +
			std::to_string(n) + " readings");
	const std::size_t m = count(tok, 9 + n, kMsg, "num_remissions");
	requireFields(
		tok, n + m + 24, kMsg,
		" for " + std::to_string(n) + " readings and " + std::to_string(m) + " remissions");

	num(tok, 1, kMsg, "laser_type");
	l.start = num(tok, 2, kMsg, "start_angle");
	l.fov = num(tok, 3, kMsg, "field_of_view");
	l.res = num(tok, 4, kMsg, "angular_resolution");
	l.maxRange = num(tok, 5, kMsg, "maximum_range");
	l.accuracy = num(tok, 6, kMsg, "accuracy");
	num(tok, 7, kMsg, "remission_mode");
	for (std::size_t i = 0; i < m; ++i)
		num(tok, 10 + n + i, kMsg, "remission " + std::to_string(i));
	static const std::array<const char*, 14> kTail = {
		"laser_x",
		"laser_y",
		"laser_theta",
		"robot_x",
		"robot_y",
		"robot_theta",
		"tv",
		"rv",
		"forward_safety_dist",
		"side_safety_dist",
		"turn_axis",
		"ipc_timestamp",
		nullptr,
		"logger_timestamp"};
	l.tail = numbers(tok, 10 + n + m, kMsg, kTail);
	return l;
}

/** Skips (SkipRecord) a line whose numbers cannot make a scan: see
 * ScanLimits.h for the bounds. */
void checkNumbers(const RobotLaserLine& l)
{
	using namespace gbaram_apps::limits;
	skipIf(badMaxRange(l.maxRange), kMsg, "maximum_range");
	skipIf(badAngle(l.start), kMsg, "start_angle");
	if (l.n > kMaxBeams)
		skipIf(
			std::to_string(l.n) + " readings, over " + std::to_string(kMaxBeams), kMsg,
			"num_readings");
	static const std::array<const char*, 6> kPose = {"laser_x", "laser_y", "laser_theta",
													 "robot_x", "robot_y", "robot_theta"};
	checkPose(&l.tail[0], &kPose[0], kMsg);
	checkPose(&l.tail[3], &kPose[3], kMsg);
	checkTimestamp(l.tail[11], kMsg, "ipc_timestamp");
}

/** The scan of a checked line: `res` the resolution used, `aperture`
 * (n-1)*|res|; the readings are parsed here. */
mrpt::obs::CObservation2DRangeScan::Ptr makeScan(
	const Tokens& tok, const RobotLaserLine& l, double res, double aperture, ScanSourceStats& st)
{
	auto scan = mrpt::obs::CObservation2DRangeScan::Create();
	scan->sensorLabel = "LASER";
	scan->timestamp = mrpt::Clock::fromDouble(l.tail[11]);
	scan->maxRange = static_cast<float>(l.maxRange);
	if (l.accuracy > 0 && l.accuracy <= limits::kMaxRange)
		scan->stdError = static_cast<float>(l.accuracy);
	scan->aperture = static_cast<float>(aperture);
	scan->rightToLeft = res > 0;
	st.invalid_ranges += fillRanges(tok, 9, l.n, l.maxRange, kMsg, *scan);

	// MRPT puts beam 0 at -aperture/2 (rightToLeft) or +aperture/2; the
	// difference to start_angle is a rotation of the scan frame.
	const double start = wrappedAngle(l.start);
	double yawOffset = res > 0 ? start + aperture / 2 : start - aperture / 2;
	if (std::abs(yawOffset) < kYawOffsetEpsilon) yawOffset = 0;
	const auto& v = l.tail;
	const mrpt::poses::CPose2D laser(v[0], v[1], wrappedAngle(v[2]));
	const mrpt::poses::CPose2D robot(v[3], v[4], wrappedAngle(v[5]));
	const mrpt::poses::CPose2D mount = laser - robot;  // robot⁻¹ ⊕ laser
	scan->sensorPose = mrpt::poses::CPose3D(mount + mrpt::poses::CPose2D(0, 0, yawOffset));
	return scan;
}
}  // namespace

bool parseRobotLaser1(
	const Tokens& tok, const LinePlace& at, bool& warnedFov, ScanRecord& out, ScanSourceStats& st)
{
	const RobotLaserLine l = readRobotLaserLine(tok);
	checkNumbers(l);
	if (l.n < 2)
	{
		st.warnings.push_back(
			at.str() + ": ROBOTLASER1 with " + std::to_string(l.n) + " readings skipped");
		++st.skipped_records;
		return false;
	}
	double res = l.res;
	if (!(std::isfinite(res) && res != 0))
	{
		// No usable resolution: from the field of view, if that is usable.
		skipIf(limits::badAperture(l.fov), kMsg, "field_of_view (angular_resolution unusable)");
		res = l.fov / double(l.n - 1);
	}
	const double aperture = double(l.n - 1) * std::abs(res);
	skipIf(limits::badAperture(aperture), kMsg, "angular_resolution (times num_readings-1)");
	if (!warnedFov && std::abs(aperture - l.fov) > 0.5 * std::abs(res))
	{
		warnedFov = true;
		st.warnings.push_back(
			at.str() + ": field_of_view " + std::to_string(l.fov) +
			" differs from (num_readings-1)*angular_resolution " + std::to_string(aperture) +
			"; using the latter (first such line)");
	}
	out.scan = makeScan(tok, l, res, aperture, st);
	out.odometry = mrpt::poses::CPose2D(l.tail[3], l.tail[4], wrappedAngle(l.tail[5]));
	out.where = at.str();
	return true;
}

}  // namespace gbaram_apps::carmen
