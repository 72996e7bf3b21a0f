/* gbaram_apps — the FLASER record of a CARMEN log. */
#include "../ScanLimits.h"
#include "CarmenRecords.h"

#include <mrpt/core/Clock.h>

#include <array>
#include <cmath>

namespace gbaram_apps::carmen
{
bool parseFLaser(
	const Tokens& tok, const LinePlace& at, double maxRange, ScanRecord& out, ScanSourceStats& st)
{
	static const char* msg = "FLASER";
	// Layout: name, n, n ranges, x y theta odom_x odom_y odom_theta
	// ipc_timestamp ipc_hostname logger_timestamp.
	if (tok.size() < 2) throw LineError("FLASER: no num_readings field");
	const std::size_t n = count(tok, 1, msg, "num_readings");
	requireFields(tok, n + 11, msg, " for " + std::to_string(n) + " readings");
	static const std::array<const char*, 9> kTail = {"x",
													 "y",
													 "theta",
													 "odom_x",
													 "odom_y",
													 "odom_theta",
													 "ipc_timestamp",
													 nullptr,
													 "logger_timestamp"};
	const auto v = numbers(tok, 2 + n, msg, kTail);
	checkPose(&v[0], &kTail[0], msg);
	checkPose(&v[3], &kTail[3], msg);
	checkTimestamp(v[6], msg, kTail[6]);
	if (n > limits::kMaxBeams)
		skipIf(
			std::to_string(n) + " readings, over " + std::to_string(limits::kMaxBeams), msg,
			"num_readings");
	if (n < 2)
	{
		st.warnings.push_back(
			at.str() + ": FLASER with " + std::to_string(n) + " readings skipped");
		++st.skipped_records;
		return false;
	}

	auto scan = mrpt::obs::CObservation2DRangeScan::Create();
	scan->sensorLabel = "FLASER";
	scan->timestamp = mrpt::Clock::fromDouble(v[6]);
	scan->maxRange = static_cast<float>(maxRange);
	scan->aperture = static_cast<float>(M_PI);	// -90°..+90°, both included
	scan->rightToLeft = true;
	st.invalid_ranges += fillRanges(tok, 2, n, maxRange, msg, *scan);
	// sensorPose stays zero: see CarmenLogReader.h.
	out.scan = scan;
	out.odometry = mrpt::poses::CPose2D(v[3], v[4], wrappedAngle(v[5]));
	out.where = at.str();
	return true;
}

}  // namespace gbaram_apps::carmen
