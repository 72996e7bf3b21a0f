/* mrpt_gbaram — global (re-)localization on a known map: where is the robot
 * when nobody says so (a cold start, a kidnapping, a lost track)?
 *
 * A global search ranks the map's places by the Bayesian ARAM's laser
 * channel alone (the pose channel says nothing yet), takes the best
 * candidate_places, and around poses of the map's trajectory that those
 * places won scores the scan on a coarse grid of offsets and every heading;
 * the best distinct coarse poses are refined by the SSGA (ScanMatcher) and
 * become hypotheses. At a cold start, with whole_map_poses > 0, each round
 * also adds the best poses of a search of the whole map at every heading
 * (WholeMapSearch), which needs no place. Each later scan is matched
 * around every hypothesis moved by its own motion since (or by odometry when given); a hypothesis
 * that scores poorly or whose match jumps away from its prediction is
 * dropped. A fix is declared only when one hypothesis scored well on the
 * last fix_scans scans, moved fix_distance (or turned fix_turn) over them,
 * few of its beams contradict the map (ScanAgreement.h: seen through a
 * wall, ending in free space; a look-alike corridor fits the walls but not
 * the open space), and every other live hypothesis far from it scores
 * clearly less unless the map contradicts that one several times more: in
 * a symmetric building two hypotheses stay alike and the search waits
 * rather than guesses. At a cold start (not after a lost track) a
 * hypothesis that leads every other one by decisive_margin needs no
 * travel: a robot standing still in a distinctive spot. No I/O. */
#pragma once

#include <mrpt/math/TPose2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt_gbaram/eval/Trajectory.h>
#include <mrpt_gbaram/localize/LocalizationOptions.h>
#include <mrpt_gbaram/localize/WholeMapSearch.h>
#include <mrpt_gbaram/metric/GridMapper.h>
#include <mrpt_gbaram/metric/ScanBeams.h>
#include <mrpt_gbaram/metric/ScanMatcher.h>
#include <mrpt_gbaram/topology/PlaceLayer.h>

#include <deque>
#include <optional>
#include <random>
#include <vector>

namespace mrpt_gbaram
{
/** One pose hypothesis of the global search. */
struct LocalizationHypothesis
{
	mrpt::math::TPose2D pose;
	double t = 0;  //!< time of the last scan matched
	double vel[3] = {0, 0, 0};	//!< motion per second, robot frame
	bool has_vel = false;
	std::optional<mrpt::poses::CPose2D> odometry;  //!< at t
	std::deque<double> scores;	//!< the last fix_scans scores, newest last
	/** The last fix_scans contradictions (ScanAgreement), newest last. */
	std::deque<double> contradictions;
	unsigned streak = 0;  //!< consecutive scans with score >= fix_min_score
	/** Distance [m] and turn [rad] travelled over the streak. */
	double travelled = 0, turned = 0;

	double meanScore() const;
	double meanContradiction() const;
};

/** What the search made of one scan. */
struct LocalizationStep
{
	std::optional<mrpt::math::TPose2D> fix;	 //!< declared on this scan
	bool searched = false;	//!< a global search ran on this scan
	std::size_t hypotheses = 0;	 //!< alive after this scan
};

class GlobalLocalizer
{
   public:
	void setOptions(const TLocalizationOptions& o);
	const TLocalizationOptions& options() const { return opts_; }

	/** The search centres: each pose of the map's trajectory with the place
	 * that won it (scan_places[i], -1: none), thinned to seed_spacing per
	 * place; a place with no pose keeps its own (topology). Resets. */
	void setSearchCentres(
		const Trajectory& traj, const std::vector<long>& scanPlaces, const TopologicalMap& topo);
	/** Drops every hypothesis: the next step() searches. `afterLostTrack`:
	 * the robot was localized and lost its track, so a fix needs travel
	 * (no decisive_margin rule) until the next reset(). */
	void reset(bool afterLostTrack = false);
	/** After reset(true): where and when the track was lost. A re-fix
	 * farther from there than refix_radius + refix_speed x (time since)
	 * needs decisive_margin of lead (the robot cannot have gone there; a
	 * look-alike elsewhere in the map is likelier). */
	void lostAt(const mrpt::math::TPose2D& pose, double t);

	/** One scan (its valid beams, time t, odometry if known). */
	LocalizationStep step(
		const GridMapper& map, const ScanMatcher& matcher, const PlaceLayer& places,
		const mrpt::obs::CObservation2DRangeScan& scan, const ScanBeams& beams, double t,
		const std::optional<mrpt::poses::CPose2D>& odometry, std::mt19937_64& rng);

	/** A rough given pose (e.g. --initial-pose): the best pose within
	 * hint_radius [m] and hint_angle [rad] of it, a coarse grid of offsets
	 * scored on the map, its best refined by the SSGA (twice). */
	MatchResult searchNear(
		const GridMapper& map, const ScanMatcher& matcher, const ScanBeams& beams,
		const mrpt::math::TPose2D& hint, std::mt19937_64& rng) const;

	const std::vector<LocalizationHypothesis>& hypotheses() const { return hyps_; }
	std::size_t searches() const { return searches_; }

   private:
	/** Centres of the candidate places, best-ranked first. */
	std::vector<mrpt::math::TPose2D> candidateCentres(
		const PlaceLayer& places, const mrpt::obs::CObservation2DRangeScan& scan) const;
	/** A new round of the global search: the candidate places' centres,
	 * ranked on this scan. */
	void startRound(const PlaceLayer& places, const mrpt::obs::CObservation2DRangeScan& scan);
	/** This scan's share of the round (search_budget centres): scored on a
	 * coarse grid, the best refined by the SSGA into hypotheses. */
	void searchSlice(
		const GridMapper& map, const ScanMatcher& matcher, const ScanBeams& beams, double t,
		const std::optional<mrpt::poses::CPose2D>& odometry, std::mt19937_64& rng);
	/** The whole map at every heading (whole_map_poses > 0, at a cold
	 * start): its best distinct poses refined by the SSGA into hypotheses. */
	void searchWholeMap(
		const GridMapper& map, const ScanMatcher& matcher, const ScanBeams& beams, double t,
		const std::optional<mrpt::poses::CPose2D>& odometry, std::mt19937_64& rng);
	/** A hypothesis from a coarse pose: refined by the SSGA (twice: the
	 * coarse pose can be a quarter of a step off), kept unless it scores
	 * below drop_score. */
	void addRefined(
		const GridMapper& map, const ScanMatcher& matcher, const ScanBeams& beams,
		const mrpt::math::TPose2D& coarse, double t,
		const std::optional<mrpt::poses::CPose2D>& odometry, std::mt19937_64& rng);
	void track(
		const GridMapper& map, const ScanMatcher& matcher, const ScanBeams& beams, double t,
		const std::optional<mrpt::poses::CPose2D>& odometry, std::mt19937_64& rng);
	/** Appends a scan's score and the contradiction of its beams at the
	 * hypothesis's (new) pose on the map. */
	void addScore(
		LocalizationHypothesis& h, double score, const GridMapper& map,
		const ScanBeams& beams) const;
	/** Whether h may be declared: streak, no contradiction, and (`moved`)
	 * the travel or turn over the streak. */
	bool confirmed(const LocalizationHypothesis& h, bool moved) const;
	/** How far h's mean score is ahead of its closest rival (1: none); a
	 * rival the map contradicts much more than h counts only with `all`. */
	double lead(const LocalizationHypothesis& h, bool all) const;
	/** Keeps the better of two hypotheses that are not distinct, then the
	 * best `hypotheses` ones. */
	void prune();
	bool distinct(const mrpt::math::TPose2D& a, const mrpt::math::TPose2D& b) const;
	std::optional<mrpt::math::TPose2D> checkFix() const;

	TLocalizationOptions opts_;
	std::vector<std::vector<mrpt::math::TPose2D>> centres_;	 //!< per place
	std::vector<mrpt::math::TPose2D> unplaced_;	 //!< poses with no place
	std::vector<LocalizationHypothesis> hyps_;
	WholeMapSearch whole_;
	std::vector<mrpt::math::TPose2D> round_;  //!< centres of the search round
	std::size_t round_next_ = 0;  //!< the next centre of round_ to score
	unsigned since_search_ = 0;
	bool searched_once_ = false;
	bool after_lost_ = false;
	std::optional<mrpt::math::TPose2D> lost_pose_;
	double lost_t_ = 0;
	std::size_t searches_ = 0;
};

}  // namespace mrpt_gbaram
