#include <gbaram_apps/live/LinkWatchdog.h>

#include <cstdio>

namespace gbaram_apps
{
std::optional<std::string> LinkWatchdog::update(
	time_point now, time_point lastScan, const std::string& sensor)
{
	const double quiet = std::chrono::duration<double>(now - lastScan).count();
	char b[256];
	if (up_ && quiet > timeout_s_)
	{
		up_ = false;
		down_since_ = lastScan;
		outages_++;
		std::snprintf(
			b, sizeof b,
			"LIDAR_SENSOR: no scan from %s for %.1f s: link down; reconnecting with backoff (the map is kept)",
			sensor.c_str(), quiet);
		return std::string(b);
	}
	if (!up_ && lastScan > down_since_)
	{
		up_ = true;
		const double d = std::chrono::duration<double>(lastScan - down_since_).count();
		downtime_s_ += d;
		std::snprintf(
			b, sizeof b,
			"LIDAR_SENSOR: scans again after %.1f s; mapping resumes (SSGA re-localizes on the existing grid)",
			d);
		return std::string(b);
	}
	return std::nullopt;
}

}  // namespace gbaram_apps
