/* mrpt_gbaram — [LOOP_CLOSURE] options (LoopCloser.h): read, written, checked. */
#include <mrpt/config/CConfigFileBase.h>
#include "OptionRead.h"
#include <mrpt_gbaram/metric/LoopCloser.h>

#include <cmath>
#include <stdexcept>

namespace mrpt_gbaram
{
void TLoopClosureOptions::loadFromConfigFile(
	const mrpt::config::CConfigFileBase& c, const std::string& s)
{
	enabled = c.read_bool(s, "enabled", enabled);
	min_keyframe_gap = options::readWhole(c, s, "min_keyframe_gap", min_keyframe_gap);
	search_radius = options::readNumber(c, s, "search_radius", search_radius);
	search_radius_growth = options::readNumber(c, s, "search_radius_growth", search_radius_growth);
	max_search_radius = options::readNumber(c, s, "max_search_radius", max_search_radius);
	submap_keyframes = options::readWhole(c, s, "submap_keyframes", submap_keyframes);
	min_score = options::readNumber(c, s, "min_score", min_score);
	min_conditioning = options::readNumber(c, s, "min_conditioning", min_conditioning);
	min_coverage = options::readNumber(c, s, "min_coverage", min_coverage);
	min_score_gain = options::readNumber(c, s, "min_score_gain", min_score_gain);
	max_slide_ratio = options::readNumber(c, s, "max_slide_ratio", max_slide_ratio);
	max_slide = options::readNumber(c, s, "max_slide", max_slide);
	max_drift_ratio = options::readNumber(c, s, "max_drift_ratio", max_drift_ratio);
	confirm_xy = options::readNumber(c, s, "confirm_xy", confirm_xy);
	confirm_phi = mrpt::DEG2RAD(
		options::readNumber(c, s, "confirm_phi_deg", mrpt::RAD2DEG(confirm_phi)));
	search_sigma_xy = options::readNumber(c, s, "search_sigma_xy", search_sigma_xy);
	search_sigma_phi = mrpt::DEG2RAD(
		options::readNumber(c, s, "search_sigma_phi_deg", mrpt::RAD2DEG(search_sigma_phi)));
	odom_sigma_xy = options::readNumber(c, s, "odom_sigma_xy", odom_sigma_xy);
	odom_sigma_phi = mrpt::DEG2RAD(
		options::readNumber(c, s, "odom_sigma_phi_deg", mrpt::RAD2DEG(odom_sigma_phi)));
	loop_sigma_xy = options::readNumber(c, s, "loop_sigma_xy", loop_sigma_xy);
	loop_sigma_phi = mrpt::DEG2RAD(
		options::readNumber(c, s, "loop_sigma_phi_deg", mrpt::RAD2DEG(loop_sigma_phi)));
	robust_back_end = c.read_bool(s, "robust_back_end", robust_back_end);
	switch_sigma = options::readNumber(c, s, "switch_sigma", switch_sigma);
	max_iterations = options::readWhole(c, s, "max_iterations", max_iterations);
	rebuild_min_correction = options::readNumber(
		c, s, "rebuild_min_correction", rebuild_min_correction);
	rebuild_field_min_value = options::readNumber(
		c, s, "rebuild_field_min_value", rebuild_field_min_value);
	validate();
}

void TLoopClosureOptions::saveToConfigFile(
	mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	const int np = mrpt::config::MRPT_SAVE_NAME_PADDING();
	const int vp = mrpt::config::MRPT_SAVE_VALUE_PADDING();
	c.write(s, "enabled", enabled, np, vp, "Pose graph with loop closures (false: front end only)");
	c.write(
		s, "min_keyframe_gap", min_keyframe_gap, np, vp,
		"Loop candidates are at least this many keyframes old");
	c.write(
		s, "search_radius", search_radius, np, vp,
		"... and within this distance of the current estimate, after a closure [m]");
	c.write(
		s, "search_radius_growth", search_radius_growth, np, vp,
		"... growing by this per metre driven since the last closure [m/m]");
	c.write(s, "max_search_radius", max_search_radius, np, vp, "... up to this [m]");
	c.write(
		s, "submap_keyframes", submap_keyframes, np, vp,
		"Keyframes on each side of a candidate in its submap");
	c.write(
		s, "min_score", min_score, np, vp,
		"Accept a loop match at this fitness/beams on the submap [0,1]");
	c.write(
		s, "min_conditioning", min_conditioning, np, vp,
		"... constrained in both directions (eigenvalue ratio) [0,1]");
	c.write(
		s, "min_coverage", min_coverage, np, vp,
		"... with this fraction of its beams in what the submap saw [0,1]");
	c.write(
		s, "min_score_gain", min_score_gain, np, vp,
		"... scoring this much above the estimate on those beams (corrections > 0.1 m; -1: off)");
	c.write(
		s, "max_slide_ratio", max_slide_ratio, np, vp,
		"... a unique peak: slid >= 0.5 m it scores below this x the match (1: no check)");
	c.write(s, "max_slide", max_slide, np, vp, "... slid up to the submap's extent or this [m]");
	saveMoreToConfigFile(c, s);
}

void TLoopClosureOptions::saveMoreToConfigFile(
	mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	const int np = mrpt::config::MRPT_SAVE_NAME_PADDING();
	const int vp = mrpt::config::MRPT_SAVE_VALUE_PADDING();
	c.write(
		s, "max_drift_ratio", max_drift_ratio, np, vp,
		"... correcting at most 0.1 m + this x the path since the old keyframe (0: no limit)");
	c.write(
		s, "confirm_xy", confirm_xy, np, vp, "... confirmed by the next keyframe within this [m]");
	c.write(s, "confirm_phi_deg", mrpt::RAD2DEG(confirm_phi), np, vp, "... and this [deg]");
	c.write(
		s, "search_sigma_xy", search_sigma_xy, np, vp,
		"Loop search: initial population spread [m]");
	c.write(
		s, "search_sigma_phi_deg", mrpt::RAD2DEG(search_sigma_phi), np, vp,
		"Loop search: initial population spread [deg]");
	c.write(
		s, "odom_sigma_xy", odom_sigma_xy, np, vp,
		"Std of a consecutive-keyframe edge, translation [m]");
	c.write(
		s, "odom_sigma_phi_deg", mrpt::RAD2DEG(odom_sigma_phi), np, vp,
		"Std of a consecutive-keyframe edge, rotation [deg]");
	c.write(s, "loop_sigma_xy", loop_sigma_xy, np, vp, "Std of a loop edge, translation [m]");
	c.write(
		s, "loop_sigma_phi_deg", mrpt::RAD2DEG(loop_sigma_phi), np, vp,
		"Std of a loop edge, rotation [deg]");
	c.write(
		s, "robust_back_end", robust_back_end, np, vp,
		"Back end: Ceres, switchable loop edges (false: MRPT levmarq, all edges kept)");
	c.write(
		s, "switch_sigma", switch_sigma, np, vp,
		"Std of a loop edge's switch prior (switchable constraints)");
	c.write(s, "max_iterations", max_iterations, np, vp, "Pose graph: solver iterations per loop");
	c.write(
		s, "rebuild_min_correction", rebuild_min_correction, np, vp,
		"Re-build the grid when a keyframe moved this far [m]");
	c.write(
		s, "rebuild_field_min_value", rebuild_field_min_value, np, vp,
		"Re-built grid: paper value at which a cell stamps the field (0,1]");
}

void TLoopClosureOptions::validate() const
{
	using options::requireIn;
	const std::string S = "LOOP_CLOSURE";
	const double deg = M_PI / 180;
	auto positive = [&](const char* key, double v, double hi, const char* unit, double sc = 1) {
		options::requirePositive(S, key, v, hi, unit, sc);
	};
	requireIn(S, "min_keyframe_gap", min_keyframe_gap, 2, 1e6);
	positive("search_radius", search_radius, 1000, "m");
	requireIn(S, "search_radius_growth", search_radius_growth, 0, 10);
	requireIn(S, "max_search_radius", max_search_radius, search_radius, 1000, "m");
	requireIn(S, "submap_keyframes", submap_keyframes, 0, 1000);
	if (!(min_score > 0 && min_score <= 1))
		throw std::invalid_argument("[LOOP_CLOSURE] min_score: must be in (0, 1]");
	requireIn(S, "min_conditioning", min_conditioning, 0, 1);
	requireIn(S, "min_coverage", min_coverage, 0, 1);
	requireIn(S, "min_score_gain", min_score_gain, -1, 1);
	requireIn(S, "max_slide_ratio", max_slide_ratio, 0, 1);
	positive("max_slide", max_slide, 1000, "m");
	requireIn(S, "max_drift_ratio", max_drift_ratio, 0, 1000);
	positive("confirm_xy", confirm_xy, 1000, "m");
	positive("confirm_phi_deg", confirm_phi, M_PI, "deg", deg);
	requireIn(S, "search_sigma_xy", search_sigma_xy, 0, 1000, "m");
	requireIn(S, "search_sigma_phi_deg", search_sigma_phi, 0, M_PI, "deg", deg);
	positive("odom_sigma_xy", odom_sigma_xy, 1000, "m");
	positive("odom_sigma_phi_deg", odom_sigma_phi, M_PI, "deg", deg);
	positive("loop_sigma_xy", loop_sigma_xy, 1000, "m");
	positive("loop_sigma_phi_deg", loop_sigma_phi, M_PI, "deg", deg);
	positive("switch_sigma", switch_sigma, 1000, "");
	requireIn(S, "max_iterations", max_iterations, 1, 10000);
	requireIn(S, "rebuild_min_correction", rebuild_min_correction, 0, 1000, "m");
	if (!(rebuild_field_min_value > 0 && rebuild_field_min_value <= 1))
		throw std::invalid_argument("[LOOP_CLOSURE] rebuild_field_min_value: must be in (0, 1]");
}

}  // namespace mrpt_gbaram
