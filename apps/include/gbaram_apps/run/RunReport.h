/* gbaram_apps — the end of a SLAM run, shared by gbaram-slam and
 * gbaram-slam-live: the RunSummary figures taken from the builder and the
 * per-scan times, and gbaram-slam's one-screen summary. */
#pragma once

#include <gbaram_apps/io/RunSummary.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>

#include <string>
#include <vector>

namespace gbaram_apps
{
/** The figures of a run: version, scans (= scanMs.size()), the builder's
 * counts (matched, skipped, wide searches, keyframes, places, links,
 * beams), its seed and odometry setting, the durations, real-time factor
 * and per-scan median and p95 [ms]. The caller adds input, config file,
 * truncated, interrupted and warnings. */
RunSummary summarizeRun(
	const mrpt_gbaram::CMetricMapBuilderGBARAM& builder, const std::vector<double>& scanMs,
	double dataDurationS, double wallS);

/** gbaram-slam's final summary (figures, final pose, the map folder and
 * its pictures), several lines. */
std::string slamSummaryText(
	const std::string& app, const RunSummary& s, const mrpt::math::TPose2D& finalPose,
	const std::string& outDir);

}  // namespace gbaram_apps
