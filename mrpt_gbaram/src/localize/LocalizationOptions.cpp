/* mrpt_gbaram — [LOCALIZATION] options. See LocalizationOptions.h. */
#include <mrpt/config/CConfigFileBase.h>
#include <mrpt_gbaram/localize/LocalizationOptions.h>

#include "OptionRead.h"

namespace mrpt_gbaram
{
namespace
{
const char* const kSec = "LOCALIZATION";
}

void TLocalizationOptions::loadFromConfigFile(
	const mrpt::config::CConfigFileBase& c, const std::string& s)
{
	using options::readNumber;
	using options::readWhole;
	candidate_places = static_cast<unsigned>(readWhole(c, s, "candidate_places", candidate_places));
	seeds_per_place = static_cast<unsigned>(readWhole(c, s, "seeds_per_place", seeds_per_place));
	seed_spacing = readNumber(c, s, "seed_spacing", seed_spacing);
	coarse_offset = readNumber(c, s, "coarse_offset", coarse_offset);
	coarse_heading_step = mrpt::DEG2RAD(
		readNumber(c, s, "coarse_heading_step_deg", mrpt::RAD2DEG(coarse_heading_step)));
	whole_map_poses = static_cast<unsigned>(readWhole(c, s, "whole_map_poses", whole_map_poses));
	whole_map_heading_step = mrpt::DEG2RAD(
		readNumber(c, s, "whole_map_heading_step_deg", mrpt::RAD2DEG(whole_map_heading_step)));
	whole_map_min_score = readNumber(c, s, "whole_map_min_score", whole_map_min_score);
	hypotheses = static_cast<unsigned>(readWhole(c, s, "hypotheses", hypotheses));
	fix_scans = static_cast<unsigned>(readWhole(c, s, "fix_scans", fix_scans));
	fix_min_score = readNumber(c, s, "fix_min_score", fix_min_score);
	ambiguity_margin = readNumber(c, s, "ambiguity_margin", ambiguity_margin);
	decisive_margin = readNumber(c, s, "decisive_margin", decisive_margin);
	fix_distance = readNumber(c, s, "fix_distance", fix_distance);
	fix_turn = mrpt::DEG2RAD(readNumber(c, s, "fix_turn_deg", mrpt::RAD2DEG(fix_turn)));
	max_contradiction = readNumber(c, s, "max_contradiction", max_contradiction);
	rival_contradiction_ratio = readNumber(
		c, s, "rival_contradiction_ratio", rival_contradiction_ratio);
	rival_contradiction_gap = readNumber(c, s, "rival_contradiction_gap", rival_contradiction_gap);
	drop_contradiction = readNumber(c, s, "drop_contradiction", drop_contradiction);
	min_coverage = readNumber(c, s, "min_coverage", min_coverage);
	agreement_margin = readNumber(c, s, "agreement_margin", agreement_margin);
	distinct_distance = readNumber(c, s, "distinct_distance", distinct_distance);
	distinct_angle = mrpt::DEG2RAD(
		readNumber(c, s, "distinct_angle_deg", mrpt::RAD2DEG(distinct_angle)));
	max_jump = readNumber(c, s, "max_jump", max_jump);
	max_jump_angle = mrpt::DEG2RAD(
		readNumber(c, s, "max_jump_angle_deg", mrpt::RAD2DEG(max_jump_angle)));
	drop_score = readNumber(c, s, "drop_score", drop_score);
	hint_radius = readNumber(c, s, "hint_radius", hint_radius);
	hint_angle = mrpt::DEG2RAD(readNumber(c, s, "hint_angle_deg", mrpt::RAD2DEG(hint_angle)));
	search_interval = static_cast<unsigned>(readWhole(c, s, "search_interval", search_interval));
	refix_radius = readNumber(c, s, "refix_radius", refix_radius);
	refix_speed = readNumber(c, s, "refix_speed", refix_speed);
	lost_score = readNumber(c, s, "lost_score", lost_score);
	lost_contradiction = readNumber(c, s, "lost_contradiction", lost_contradiction);
	lost_scans = static_cast<unsigned>(readWhole(c, s, "lost_scans", lost_scans));
	search_budget = static_cast<unsigned>(readWhole(c, s, "search_budget", search_budget));
	offmap_tracking = c.read_bool(s, "offmap_tracking", offmap_tracking);
	map_support = readNumber(c, s, "map_support", map_support);
	submap_scans = static_cast<unsigned>(readWhole(c, s, "submap_scans", submap_scans));
	validate();
}

void TLocalizationOptions::saveToConfigFile(
	mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	const int np = mrpt::config::MRPT_SAVE_NAME_PADDING();
	const int vp = mrpt::config::MRPT_SAVE_VALUE_PADDING();
	c.write(s, "candidate_places", candidate_places, np, vp, "Places the global search tries");
	c.write(s, "seeds_per_place", seeds_per_place, np, vp, "Search centres per place");
	c.write(s, "seed_spacing", seed_spacing, np, vp, "Min. distance between centres [m]");
	c.write(s, "coarse_offset", coarse_offset, np, vp, "Coarse search offsets, x and y [m]");
	c.write(
		s, "coarse_heading_step_deg", mrpt::RAD2DEG(coarse_heading_step), np, vp,
		"Coarse search heading step [deg]");
	c.write(s, "whole_map_poses", whole_map_poses, np, vp, "Whole-map poses a round (0: off)");
	c.write(
		s, "whole_map_heading_step_deg", mrpt::RAD2DEG(whole_map_heading_step), np, vp,
		"Whole-map search heading step [deg]");
	c.write(s, "whole_map_min_score", whole_map_min_score, np, vp, "... min. score per beam");
	c.write(s, "hypotheses", hypotheses, np, vp, "Hypotheses tracked");
	c.write(s, "fix_scans", fix_scans, np, vp, "Scans that must agree before a fix");
	c.write(s, "fix_min_score", fix_min_score, np, vp, "Score (fitness/beams) a fix needs");
	c.write(s, "ambiguity_margin", ambiguity_margin, np, vp, "Lead over any other hypothesis");
	c.write(s, "decisive_margin", decisive_margin, np, vp, "Lead that needs no travel (0: none)");
	c.write(s, "fix_distance", fix_distance, np, vp, "A fix needs this travel [m] ...");
	c.write(s, "fix_turn_deg", mrpt::RAD2DEG(fix_turn), np, vp, "... or this turn [deg]");
	c.write(s, "max_contradiction", max_contradiction, np, vp, "Max. beams contradicting the map");
	c.write(
		s, "rival_contradiction_ratio", rival_contradiction_ratio, np, vp,
		"A rival contradicted above ratio x the fix's ...");
	c.write(s, "rival_contradiction_gap", rival_contradiction_gap, np, vp, "... + gap is none");
	c.write(s, "drop_contradiction", drop_contradiction, np, vp, "Drop hypotheses above this");
	c.write(s, "min_coverage", min_coverage, np, vp, "Min. beams meeting known cells");
	c.write(
		s, "agreement_margin", agreement_margin, np, vp, "Endpoint slack for contradictions [m]");
	c.write(s, "distinct_distance", distinct_distance, np, vp, "Other hypothesis: this far [m]");
	c.write(s, "distinct_angle_deg", mrpt::RAD2DEG(distinct_angle), np, vp, "... or turned [deg]");
	c.write(s, "max_jump", max_jump, np, vp, "Max. match jump from the prediction [m]");
	c.write(s, "max_jump_angle_deg", mrpt::RAD2DEG(max_jump_angle), np, vp, "... and turn [deg]");
	c.write(s, "drop_score", drop_score, np, vp, "Hypotheses below this score are dropped");
	c.write(s, "hint_radius", hint_radius, np, vp, "A given pose may be this far off [m]");
	c.write(s, "hint_angle_deg", mrpt::RAD2DEG(hint_angle), np, vp, "... and turned [deg]");
	c.write(s, "search_interval", search_interval, np, vp, "Scans between global searches");
	c.write(s, "refix_radius", refix_radius, np, vp, "Re-fix beyond this from the loss [m] ...");
	c.write(s, "refix_speed", refix_speed, np, vp, "... + speed x time since [m/s]: far ahead");
	c.write(s, "lost_score", lost_score, np, vp, "Track lost below this score ...");
	c.write(s, "lost_contradiction", lost_contradiction, np, vp, "... or contradicted above this");
	c.write(s, "lost_scans", lost_scans, np, vp, "... for this many scans");
	c.write(s, "search_budget", search_budget, np, vp, "Search centres per scan");
	c.write(s, "offmap_tracking", offmap_tracking, np, vp, "Track beyond the map's edge");
	c.write(s, "map_support", map_support, np, vp, "Map score to match on the map, else submap");
	c.write(s, "submap_scans", submap_scans, np, vp, "Scans per local submap (off the map)");
}

void TLocalizationOptions::validate() const
{
	using options::requireIn;
	requireIn(kSec, "candidate_places", candidate_places, 1, 1000);
	requireIn(kSec, "seeds_per_place", seeds_per_place, 1, 1000);
	requireIn(kSec, "seed_spacing", seed_spacing, 0, 100, "m");
	requireIn(kSec, "coarse_offset", coarse_offset, 0, 10, "m");
	requireIn(
		kSec, "coarse_heading_step_deg", coarse_heading_step, M_PI / 180, M_PI, "deg", M_PI / 180);
	requireIn(kSec, "whole_map_poses", whole_map_poses, 0, 100);
	requireIn(
		kSec, "whole_map_heading_step_deg", whole_map_heading_step, M_PI / 1800, M_PI / 4, "deg",
		M_PI / 180);
	requireIn(kSec, "whole_map_min_score", whole_map_min_score, 0, 1);
	requireIn(kSec, "hypotheses", hypotheses, 1, 100);
	requireIn(kSec, "fix_scans", fix_scans, 1, 1000);
	requireIn(kSec, "fix_min_score", fix_min_score, 0, 1);
	requireIn(kSec, "ambiguity_margin", ambiguity_margin, 0, 1);
	requireIn(kSec, "decisive_margin", decisive_margin, 0, 1);
	requireIn(kSec, "fix_distance", fix_distance, 0, 100, "m");
	requireIn(kSec, "fix_turn_deg", fix_turn, 0, 2 * M_PI, "deg", M_PI / 180);
	requireIn(kSec, "max_contradiction", max_contradiction, 0, 1);
	requireIn(kSec, "rival_contradiction_ratio", rival_contradiction_ratio, 1, 100);
	requireIn(kSec, "rival_contradiction_gap", rival_contradiction_gap, 0, 1);
	requireIn(kSec, "drop_contradiction", drop_contradiction, 0, 1);
	requireIn(kSec, "min_coverage", min_coverage, 0, 1);
	requireIn(kSec, "agreement_margin", agreement_margin, 0, 10, "m");
	requireIn(kSec, "distinct_distance", distinct_distance, 0, 100, "m");
	requireIn(kSec, "distinct_angle_deg", distinct_angle, 0, M_PI, "deg", M_PI / 180);
	requireIn(kSec, "max_jump", max_jump, 0, 100, "m");
	requireIn(kSec, "max_jump_angle_deg", max_jump_angle, 0, M_PI, "deg", M_PI / 180);
	requireIn(kSec, "drop_score", drop_score, 0, 1);
	requireIn(kSec, "hint_radius", hint_radius, 0, 100, "m");
	requireIn(kSec, "hint_angle_deg", hint_angle, 0, M_PI, "deg", M_PI / 180);
	requireIn(kSec, "search_interval", search_interval, 1, 100000);
	requireIn(kSec, "refix_radius", refix_radius, 0, 1000, "m");
	requireIn(kSec, "refix_speed", refix_speed, 0, 100, "m/s");
	requireIn(kSec, "lost_score", lost_score, 0, 1);
	requireIn(kSec, "lost_contradiction", lost_contradiction, 0, 1);
	requireIn(kSec, "lost_scans", lost_scans, 1, 100000);
	requireIn(kSec, "search_budget", search_budget, 1, 100000);
	requireIn(kSec, "map_support", map_support, 0, 1);
	requireIn(kSec, "submap_scans", submap_scans, 2, 100000);
}

}  // namespace mrpt_gbaram
