#include <gbaram_apps/io/JsonText.h>
#include <gbaram_apps/io/RunSummary.h>

#include <cmath>

namespace gbaram_apps
{
namespace
{
/** To 6 significant digits, as the figures were always written. */
double sig6(double v)
{
	return roundedSignificant(v, 6);
}
}  // namespace

std::string RunSummary::toJson() const
{
	Json j;
	j["version"] = version;
	j["input"] = input;
	j["config"] = config_file;
	j["scans"] = scans;
	j["scans_matched"] = scans_matched;
	j["scans_skipped"] = scans_skipped;
	j["wide_searches"] = recoveries;
	j["keyframes"] = keyframes;
	j["degenerate_scans"] = degenerate_scans;
	j["loop_closures"] = {
		{"proposed", loops_proposed},
		{"verified", loops_verified},
		{"rejected", loops_rejected},
		{"switched_off", loops_switched_off},
		{"optimizer_failures", loop_optimizer_failures}};
	j["nodes"] = nodes;
	j["edges"] = edges;
	j["data_duration_s"] = sig6(data_duration_s);
	j["wall_s"] = sig6(wall_s);
	j["realtime_factor"] = sig6(realtime_factor);
	j["scan_ms_median"] = sig6(scan_ms_median);
	j["scan_ms_p95"] = sig6(scan_ms_p95);
	j["seed"] = seed;
	j["odometry"] = odometry;
	j["odometry_rejected"] = odometry_rejected;
	j["odometry_distrusted"] = odometry_distrusted;
	j["odometry_rechecks"] = odometry_rechecks;
	j["odometry_overruled"] = odometry_overruled;
	if (std::isnan(odometry_time_offset_s))
		j["odometry_time_offset_s"] = nullptr;
	else
		j["odometry_time_offset_s"] = sig6(odometry_time_offset_s);
	j["truncated_input"] = truncated;
	j["interrupted"] = interrupted;
	j["beams"] = {
		{"total", beams.total},
		{"valid", beams.valid},
		{"invalid_flag", beams.invalid_flag},
		{"non_finite", beams.non_finite},
		{"non_positive", beams.non_positive},
		{"max_range", beams.max_range},
		{"too_short", beams.too_short}};
	j["skipped_ranges"] = beams.non_finite + beams.non_positive + beams.invalid_flag;
	j["warnings"] = warnings;
	return jsonText(j);
}

}  // namespace gbaram_apps
