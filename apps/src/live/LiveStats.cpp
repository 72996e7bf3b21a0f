#include <gbaram_apps/live/LiveStats.h>
#include <gbaram_apps/run/Percentile.h>

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace gbaram_apps
{
namespace
{
std::string str(const std::string& s)
{
	std::string o = "\"";
	for (const char c : s)
	{
		if (c == '"' || c == '\\') o += '\\';
		if (static_cast<unsigned char>(c) < 0x20)
		{
			char b[8];
			std::snprintf(b, sizeof b, "\\u%04x", c);
			o += b;
			continue;
		}
		o += c;
	}
	return o + "\"";
}
std::string num(double v)
{
	char b[32];
	std::snprintf(b, sizeof b, "%.3f", v);
	return b;
}
}  // namespace

std::string LiveStats::toJson() const
{
	std::ostringstream o;
	const double mx = lag_ms.empty() ? 0 : *std::max_element(lag_ms.begin(), lag_ms.end());
	o << "{\n"
	  << "  \"driver\": " << str(driver) << ",\n"
	  << "  \"backlog_policy\": " << str(backlog_policy) << ",\n"
	  << "  \"queue_max\": " << queue_max << ",\n"
	  << "  \"scans_received\": " << scans_received << ",\n"
	  << "  \"scans_processed\": " << scans_processed << ",\n"
	  << "  \"scans_dropped\": " << scans_dropped << ",\n"
	  << "  \"max_backlog\": " << max_backlog << ",\n"
	  << "  \"lag_ms\": {\"median\": " << num(percentile(lag_ms, 0.5)) << ", \"p95\": "
	  << num(percentile(lag_ms, 0.95)) << ", \"max\": " << num(mx) << "},\n"
	  << "  \"stamp_lag_ms\": {\"median\": " << num(percentile(stamp_lag_ms, 0.5)) << ", \"p95\": "
	  << num(percentile(stamp_lag_ms, 0.95)) << "},\n"
	  << "  \"outages\": " << outages << ",\n"
	  << "  \"downtime_s\": " << num(downtime_s) << ",\n"
	  << "  \"driver_starts\": " << driver_starts << ",\n"
	  << "  \"driver_start_failures\": " << driver_start_failures << ",\n"
	  << "  \"driver_messages\": " << driver_messages << ",\n"
	  << "  \"checkpoints\": " << checkpoints << ",\n"
	  << "  \"rawlog_entries\": " << rawlog_entries << ",\n"
	  << "  \"wall_s\": " << num(wall_s) << ",\n"
	  << "  \"stopped_by_signal\": " << (stopped_by_signal ? "true" : "false") << ",\n"
	  << "  \"sensor_stopped_cleanly\": " << (sensor_stopped_cleanly ? "true" : "false") << ",\n"
	  << "  \"events\": [";
	for (std::size_t i = 0; i < events.size(); i++) o << (i ? ",\n    " : "\n    ") << str(events[i]);
	o << (events.empty() ? "]\n" : "\n  ]\n") << "}\n";
	return o.str();
}

std::string statusLine(
	double scansPerSecond, double lagMedianMs, double lagP95Ms, std::size_t queue, std::size_t places,
	double sinceLastScanS, bool linkUp)
{
	char b[200];
	std::snprintf(b, sizeof b,
		"live %.1f scans/s | lag %.1f ms (p95 %.1f) | queue %zu | places %zu | last scan %.2f s ago | link %s",
		scansPerSecond, lagMedianMs, lagP95Ms, queue, places, sinceLastScanS, linkUp ? "up" : "DOWN");
	return b;
}

}  // namespace gbaram_apps
