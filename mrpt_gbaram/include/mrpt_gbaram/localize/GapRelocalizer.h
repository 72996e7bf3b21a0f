/* mrpt_gbaram — finding the robot again after a gap in the scans (a link
 * outage during which the robot kept moving): the motion prior says nothing
 * then, so the map builder stops mapping and searches its own map.
 *
 * First locally: around the last pose, within a radius that grows with the
 * gap (gap x the builder's speed cap), on a lattice of search centres over
 * the map's known free cells; then, after `local_scans` scans without a
 * fix, the whole map by the global search (the ARAM ranks the places, as
 * gbaram-localize does). Both phases are a GlobalLocalizer: hypotheses
 * refined by the SSGA, tracked over the next scans, and a fix only when the
 * next scans agree (fix_scans good scores, few contradicting beams, no
 * close rival). The local phase drops the travel condition (fix_distance,
 * fix_turn): it is there for alike corridors far apart, which the radius
 * already excludes, and a robot standing still after the gap would never
 * meet it. No I/O. */
#pragma once

#include <mrpt_gbaram/eval/Trajectory.h>
#include <mrpt_gbaram/localize/GlobalLocalizer.h>

#include <cstddef>
#include <optional>
#include <vector>

namespace mrpt_gbaram
{
/** What the gap re-localizations of a builder did. */
struct GapRelocalizationStats
{
	std::size_t gaps = 0;  //!< gaps longer than relocalize_after_gap_s
	std::size_t local_fixes = 0;  //!< fixes found near the last pose
	std::size_t global_fixes = 0;  //!< fixes found by the whole-map search
	/** Scans between a gap and its fix: no pose, not mapped. */
	std::size_t unposed_scans = 0;
	std::vector<double> gap_s;	//!< each gap's length [s]
	/** Per fix: data time [s] from the first scan after the gap to the fix. */
	std::vector<double> time_to_fix_s;

	std::size_t fixes() const { return local_fixes + global_fixes; }
};

class GapRelocalizer
{
   public:
	/** `o`: the [LOCALIZATION] options; `localScans`: scans searched near
	 * the last pose before the whole map is. Validates `o`. */
	void setOptions(const TLocalizationOptions& o, unsigned localScans);

	/** A gap of `gap` s ends with the scan at t: the robot is within
	 * `radius` [m] of `last`; `predicted`: where it would be had it kept its
	 * speed (only a tie-break between look-alikes near the last pose). The
	 * map's trajectory, its places and the place of each pose are the
	 * whole-map search's centres (as GlobalLocalizer::setSearchCentres). */
	void start(
		const GridMapper& map, const mrpt::math::TPose2D& last,
		const mrpt::math::TPose2D& predicted, double radius, double t, double gap,
		const Trajectory& traj, const std::vector<long>& scanPlaces, const TopologicalMap& topo);
	/** Searching (between start() and a fix). */
	bool active() const { return phase_ != Phase::Idle; }
	/** Searching near the last pose (not yet the whole map). */
	bool local() const { return phase_ == Phase::Local; }

	/** One scan while active (as GlobalLocalizer::step); a fix ends the
	 * search. A scan with too few beams: call skipped() instead. */
	LocalizationStep step(
		const GridMapper& map, const ScanMatcher& matcher, const PlaceLayer& places,
		const mrpt::obs::CObservation2DRangeScan& scan, const ScanBeams& beams, double t,
		std::mt19937_64& rng);
	void skipped() { stats_.unposed_scans++; }

	const GapRelocalizationStats& stats() const { return stats_; }
	/** Stops the search (the statistics stay). */
	void stop();
	/** Stops any search and forgets the statistics. */
	void clear();
	/** The search of the current phase (its hypotheses, for tests). */
	const GlobalLocalizer& localizer() const { return phase_ == Phase::Local ? local_ : global_; }
	/** The search centres of the local phase (for tests). */
	const std::vector<mrpt::math::TPose2D>& localCentres() const { return local_centres_; }

   private:
	enum class Phase
	{
		Idle,
		Local,
		Global
	};
	/** The local fix with the prior's tie-break (see start()). */
	std::optional<mrpt::math::TPose2D> nearFix() const;

	GlobalLocalizer local_, global_;
	mrpt::math::TPose2D predicted_;
	unsigned local_scans_ = 20;
	Phase phase_ = Phase::Idle;
	unsigned scans_ = 0;  //!< scans of the current phase
	double t_start_ = 0;
	std::vector<mrpt::math::TPose2D> local_centres_;
	GapRelocalizationStats stats_;
};

}  // namespace mrpt_gbaram
