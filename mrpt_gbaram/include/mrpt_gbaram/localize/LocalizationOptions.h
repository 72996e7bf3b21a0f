/* mrpt_gbaram — options of localization on a saved map and of global
 * re-localization (CMetricMapBuilderGBARAM::loadMap, GlobalLocalizer).
 * INI section [LOCALIZATION]; not part of TGBARAMParams, so a mapping run's
 * options and outputs do not change. */
#pragma once

#include <mrpt/config/CLoadableOptions.h>
#include <mrpt/core/bits_math.h>

namespace mrpt_gbaram
{
struct TLocalizationOptions : public mrpt::config::CLoadableOptions
{
	/** Places ranked by the ARAM's laser channel that the global search
	 * looks at (the best ones). */
	unsigned candidate_places = 8;
	/** Poses of the map's trajectory per candidate place used as search
	 * centres (spread over the place, at least seed_spacing apart). */
	unsigned seeds_per_place = 12;
	double seed_spacing = 0.5;	//!< [m]
	/** Coarse search around each centre: offsets of +-offset [m] in x and y
	 * (3 x 3) and every heading_step [rad] over the full turn. */
	double coarse_offset = 0.5;
	double coarse_heading_step = mrpt::DEG2RAD(10.0);
	/** At a cold start (not after a lost track), each search round also
	 * searches the whole map at every heading (WholeMapSearch.h: branch and
	 * bound on the match field) and adds its best whole_map_poses distinct
	 * poses, refined by the SSGA, as hypotheses: a robot driving a
	 * corridor the other way than when it was mapped is not among the
	 * candidate places, whose laser signature is in the robot's frame.
	 * Headings in steps of whole_map_heading_step [rad]; a pose scoring
	 * below whole_map_min_score (per beam, on the coarse scan) is not
	 * taken. 0 (the default): off, the places only. 4 fixes far more
	 * kidnapped starts within 5 s (docs/ACCURACY.md, "The whole map at
	 * every heading"), but is not the default yet: in the simulated run
	 * through an unmapped part and back it changes the first fix by 2.5 cm,
	 * and the track later lost at the map's edge is re-fixed in the
	 * mirror-image corner (test_localize_beyond_map). */
	unsigned whole_map_poses = 0;
	double whole_map_heading_step = mrpt::DEG2RAD(2.0);
	double whole_map_min_score = 0.5;
	/** Hypotheses refined by the SSGA and tracked over the next scans. */
	unsigned hypotheses = 8;
	/** A fix needs fix_scans consecutive scans on which the hypothesis
	 * scores (fitness / beams) at least fix_min_score ... */
	unsigned fix_scans = 5;
	double fix_min_score = 0.6;
	/** ... and every other live hypothesis that is far from it (more than
	 * distinct_distance [m] or distinct_angle [rad]) scores at least
	 * ambiguity_margin less on average over those scans. */
	double ambiguity_margin = 0.08;
	/** At a cold start (GlobalLocalizer::reset() without afterLostTrack),
	 * a hypothesis whose mean score is ahead of every other distinct one
	 * (contradicted or not) by at least this much is declared without
	 * fix_distance / fix_turn: a robot standing still in a distinctive
	 * spot. 0: never. */
	double decisive_margin = 0.25;
	/** ... and the hypothesis moved at least fix_distance [m] or turned at
	 * least fix_turn [rad] over those scans (alike corridors agree with a
	 * few scans taken in one spot) ... */
	double fix_distance = 1.0;
	double fix_turn = mrpt::DEG2RAD(45.0);
	/** ... and on average over them at most max_contradiction of its beams
	 * that meet known cells contradict the map (ScanAgreement.h: seen
	 * through a wall, or ending in free space), with at least min_coverage
	 * of its beams meeting known cells. A hypothesis averaging more than
	 * drop_contradiction is dropped. agreement_margin [m]: the slack around
	 * an endpoint. */
	double max_contradiction = 0.15;
	/** A close-scoring rival whose mean contradiction is above
	 * rival_contradiction_ratio x the fix's + rival_contradiction_gap is
	 * no rival (the map rules it out). */
	double rival_contradiction_ratio = 3.0;
	double rival_contradiction_gap = 0.1;
	double drop_contradiction = 0.4;
	double min_coverage = 0.5;
	double agreement_margin = 0.3;
	double distinct_distance = 0.5;
	double distinct_angle = mrpt::DEG2RAD(5.0);
	/** Motion consistency: a hypothesis whose match lands further than this
	 * from its prediction (its motion since, or odometry) is dropped. */
	double max_jump = 0.4;	//!< [m]
	double max_jump_angle = mrpt::DEG2RAD(15.0);
	/** A hypothesis below this score is dropped. */
	double drop_score = 0.35;
	/** A given pose (relocalize(pose)) may be this far off [m] and turned
	 * [rad]: the first scan is searched within it. */
	double hint_radius = 1.0;
	double hint_angle = mrpt::DEG2RAD(20.0);
	/** While not localized, a new global search every this many scans
	 * (when no hypothesis is close to a fix). */
	unsigned search_interval = 10;
	/** After a lost track, a fix farther than refix_radius [m] +
	 * refix_speed [m/s] x (time since the loss) from the pose where the
	 * track was lost needs decisive_margin of lead, not ambiguity_margin.
	 * refix_radius 0: off. */
	double refix_radius = 2.0;
	double refix_speed = 1.0;
	/** Lost track: this many consecutive scans below lost_score. */
	double lost_score = 0.35;
	/** ... or above lost_contradiction contradicting beams (with at least
	 * min_coverage of the beams on known cells). 1: off. */
	double lost_contradiction = 0.5;
	unsigned lost_scans = 10;
	/** The global search is spread over scans: each scan scores at most
	 * this many search centres (of the candidate places' centres), so no
	 * scan waits for a whole search; no fix is declared before a round of
	 * the search has seen all its centres. */
	unsigned search_budget = 16;
	/** Once localized, keep tracking beyond the saved map's edge: after a
	 * scan that scored less than map_support (fitness per beam) on the
	 * saved map, the next one is matched against a temporary local
	 * submap of the last scans (submap_scans insertions per grid, two
	 * overlapping; in the map's frame, never saved). The lost-track test
	 * then is about contradicting the map, not about leaving it. false:
	 * the saved map only (a scan off the map scores low, the track is
	 * lost). map_support is also for a changed or blurred part of the
	 * map: there the last scans fit better than the saved map, and the
	 * submap track is steadier (0.55 -> 0.7: FR079 posed 72-100% -> 95-100%
	 * of its second half, Intel cross error 1.06 -> 0.18 m; docs/ACCURACY.md,
	 * "Where the saved map fits poorly"). */
	bool offmap_tracking = true;
	double map_support = 0.7;
	unsigned submap_scans = 40;

	void loadFromConfigFile(const mrpt::config::CConfigFileBase& c, const std::string& s) override;
	void saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const override;
	/** Throws std::invalid_argument("[LOCALIZATION] key: why"). */
	void validate() const;
};

}  // namespace mrpt_gbaram
