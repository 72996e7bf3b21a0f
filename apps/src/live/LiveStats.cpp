#include <gbaram_apps/io/JsonText.h>
#include <gbaram_apps/live/LiveStats.h>
#include <gbaram_apps/run/Percentile.h>

#include <algorithm>
#include <cstdio>

namespace gbaram_apps
{
namespace
{
/** A lag or a duration to the microsecond [ms] / millisecond [s]. */
double ms3(double v)
{
	return roundedFixed(v, 3);
}
}  // namespace

std::string LiveStats::toJson() const
{
	const double mx = lag_ms.empty() ? 0 : *std::max_element(lag_ms.begin(), lag_ms.end());
	Json j;
	j["driver"] = driver;
	j["backlog_policy"] = backlog_policy;
	j["queue_max"] = queue_max;
	j["scans_received"] = scans_received;
	j["scans_processed"] = scans_processed;
	j["scans_dropped"] = scans_dropped;
	j["max_backlog"] = max_backlog;
	j["lag_ms"] = {
		{"median", ms3(percentile(lag_ms, 0.5))},
		{"p95", ms3(percentile(lag_ms, 0.95))},
		{"max", ms3(mx)}};
	j["stamp_lag_ms"] = {
		{"median", ms3(percentile(stamp_lag_ms, 0.5))},
		{"p95", ms3(percentile(stamp_lag_ms, 0.95))}};
	j["outages"] = outages;
	j["downtime_s"] = ms3(downtime_s);
	j["driver_starts"] = driver_starts;
	j["driver_start_failures"] = driver_start_failures;
	j["driver_messages"] = driver_messages;
	j["checkpoints"] = checkpoints;
	j["rawlog_entries"] = rawlog_entries;
	j["wall_s"] = ms3(wall_s);
	j["stopped_by_signal"] = stopped_by_signal;
	j["sensor_stopped_cleanly"] = sensor_stopped_cleanly;
	const auto& r = relocalization;
	std::vector<double> gaps, fixes;
	for (const double v : r.gap_s) gaps.push_back(ms3(v));
	for (const double v : r.time_to_fix_s) fixes.push_back(ms3(v));
	j["gap_relocalization"] = {
		{"gaps", r.gaps},
		{"fixes", r.fixes()},
		{"near_last_pose", r.local_fixes},
		{"whole_map", r.global_fixes},
		{"unposed_scans", r.unposed_scans},
		{"searching", searching},
		{"gap_s", gaps},
		{"time_to_fix_s", fixes}};
	j["events"] = events;
	return jsonText(j);
}

std::string statusLine(
	double scansPerSecond, double lagMedianMs, double lagP95Ms, std::size_t queue,
	std::size_t places, double sinceLastScanS, bool linkUp)
{
	char b[200];
	std::snprintf(
		b, sizeof b,
		"live %.1f scans/s | lag %.1f ms (p95 %.1f) | queue %zu | places %zu | last scan %.2f s ago | link %s",
		scansPerSecond, lagMedianMs, lagP95Ms, queue, places, sinceLastScanS,
		linkUp ? "up" : "DOWN");
	return b;
}

}  // namespace gbaram_apps
