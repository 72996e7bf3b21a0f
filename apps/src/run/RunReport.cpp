#include <gbaram_apps/run/Percentile.h>
#include <gbaram_apps/run/RunReport.h>
#include <mrpt/core/bits_math.h>
#include <mrpt_gbaram/version.h>

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <vector>

namespace gbaram_apps
{
namespace
{
/** printf into a string of any length. */
__attribute__((format(printf, 1, 2))) std::string strprintf(const char* fmt, ...)
{
	va_list a, b;
	va_start(a, fmt);
	va_copy(b, a);
	const int n = std::vsnprintf(nullptr, 0, fmt, a);
	va_end(a);
	std::vector<char> buf(static_cast<std::size_t>(n > 0 ? n : 0) + 1);
	std::vsnprintf(buf.data(), buf.size(), fmt, b);
	va_end(b);
	return buf.data();
}

/** What the odometry gate did, when the odometry is on. */
std::string odometryLine(const RunSummary& s)
{
	if (!s.odometry) return "";
	const std::string off = std::isnan(s.odometry_time_offset_s)
		? std::string("not found")
		: strprintf("%+.2f s", s.odometry_time_offset_s);
	return strprintf(
		"  odometry: %zu jumps refused, %zu scans weighed down, %zu overruled by the laser (of "
		"%zu rechecked); time offset %s\n",
		s.odometry_rejected, s.odometry_distrusted, s.odometry_overruled, s.odometry_rechecks,
		off.c_str());
}
}  // namespace

RunSummary summarizeRun(
	const mrpt_gbaram::CMetricMapBuilderGBARAM& builder, const std::vector<double>& scanMs,
	double dataDurationS, double wallS)
{
	RunSummary s;
	s.version = MRPT_GBARAM_VERSION;
	s.scans = scanMs.size();
	s.scans_matched = builder.trajectory().size() - builder.scansSkipped();
	s.scans_skipped = builder.scansSkipped();
	s.recoveries = builder.recoveries();
	s.keyframes = builder.keyframes().size();
	const auto& loops = builder.keyframeGraph().loopStats();
	s.loops_proposed = loops.proposed;
	s.loops_verified = loops.verified;
	s.loops_rejected = loops.rejected;
	s.loops_switched_off = loops.switched_off;
	s.loop_optimizer_failures = loops.failures;
	s.degenerate_scans = builder.degenerateScans();
	s.odometry_rejected = builder.odometryGate().rejected();
	s.odometry_distrusted = builder.odometryGate().distrusted();
	s.odometry_rechecks = builder.odometryRecheck().rechecks();
	s.odometry_overruled = builder.odometryRecheck().taken();
	if (const auto off = builder.odometryTimeOffset(); off) s.odometry_time_offset_s = *off;
	s.nodes = builder.places().topology().numPlaces();
	s.edges = builder.places().topology().numEdges();
	s.data_duration_s = dataDurationS;
	s.wall_s = wallS;
	s.realtime_factor = wallS > 0 ? dataDurationS / wallS : 0;
	s.scan_ms_median = percentile(scanMs, 0.5);
	s.scan_ms_p95 = percentile(scanMs, 0.95);
	s.seed = builder.params().builder.seed;
	s.odometry = builder.params().builder.use_odometry;
	s.beams = builder.beamCounts();
	return s;
}

std::string slamSummaryText(
	const std::string& app, const RunSummary& s, const mrpt::math::TPose2D& p,
	const std::string& outDir)
{
	namespace fs = std::filesystem;
	return strprintf(
		"%s %s: %zu scans of %s\n"
		"  data %.1f s, processed in %.1f s: %.1fx real time; per scan %.2f ms median, "
		"%.2f ms p95\n"
		"  matched %zu, skipped %zu (too few beams), wide searches %zu, keyframes %zu, "
		"degenerate %zu\n%s"
		"  topological map: %zu places, %zu links\n"
		"  beams dropped: %zu invalid, %zu NaN/inf, %zu <= 0, %zu max range\n"
		"  final pose: x=%.3f y=%.3f theta=%.2f deg; odometry %s; seed %llu%s%s\n"
		"  map folder: %s\n  grid picture: %s\n  hybrid map picture: %s\n",
		app.c_str(), s.version.c_str(), s.scans, s.input.c_str(), s.data_duration_s, s.wall_s,
		s.realtime_factor, s.scan_ms_median, s.scan_ms_p95, s.scans_matched, s.scans_skipped,
		s.recoveries, s.keyframes, s.degenerate_scans, odometryLine(s).c_str(), s.nodes, s.edges,
		s.beams.invalid_flag, s.beams.non_finite, s.beams.non_positive, s.beams.max_range, p.x, p.y,
		mrpt::RAD2DEG(p.phi), s.odometry ? "on" : "off", static_cast<unsigned long long>(s.seed),
		s.truncated ? "; INPUT TRUNCATED" : "", s.interrupted ? "; INTERRUPTED" : "",
		outDir.c_str(), (fs::path(outDir) / "grid.png").c_str(),
		(fs::path(outDir) / "hybrid.png").c_str());
}

}  // namespace gbaram_apps
