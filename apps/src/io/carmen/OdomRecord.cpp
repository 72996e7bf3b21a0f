/* gbaram_apps — the ODOM record of a CARMEN log. */
#include "CarmenRecords.h"

#include <array>

namespace gbaram_apps::carmen
{
mrpt::poses::CPose2D parseOdom(const Tokens& tok)
{
	static const char* msg = "ODOM";
	// ODOM x y theta tv rv accel ipc_timestamp ipc_hostname logger_timestamp
	requireFields(tok, 10, msg, "");
	static const std::array<const char*, 9> kNames = {
		"x", "y", "theta", "tv", "rv", "accel", "ipc_timestamp", nullptr, "logger_timestamp"};
	const auto v = numbers(tok, 1, msg, kNames);
	checkPose(&v[0], &kNames[0], msg);
	checkTimestamp(v[6], msg, kNames[6]);
	return mrpt::poses::CPose2D(v[0], v[1], wrappedAngle(v[2]));
}

}  // namespace gbaram_apps::carmen
