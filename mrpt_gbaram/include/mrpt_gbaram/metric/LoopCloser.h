/* mrpt_gbaram — global consistency, the front end: loop closures between
 * keyframes found by the SSGA (the pose graph is KeyframeGraph.h).
 *
 * Scan-to-map matching drifts; when the robot comes back to a place mapped
 * long ago, the old walls and the drifted new ones disagree and the match
 * slips. Each new keyframe is therefore also matched (wide SSGA search)
 * against a submap made of an old keyframe and its neighbours; an accepted
 * and confirmed match proposes loop edges, which KeyframeGraph adds to its
 * pose graph and optimizes. The paper lists
 * loop closing as future work; this is that extension. */
#pragma once

#include <mrpt/config/CLoadableOptions.h>
#include <mrpt/math/TPose2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt_gbaram/metric/GridMapper.h>
#include <mrpt_gbaram/metric/Keyframe.h>
#include <mrpt_gbaram/metric/ScanBeams.h>
#include <mrpt_gbaram/metric/ScanMatcher.h>

#include <optional>
#include <random>
#include <string>
#include <vector>

namespace mrpt_gbaram
{
/** Loop-closure options. INI section [LOOP_CLOSURE]; angles in degrees in
 * the file. */
struct TLoopClosureOptions : public mrpt::config::CLoadableOptions
{
	bool enabled = false;  //!< on in config/gbaram-slam-loops.ini (see docs/BENCHMARKS.md)
	/** Candidates are at least this many keyframes older than the new one. */
	unsigned min_keyframe_gap = 30;
	/** ... and within the pose uncertainty of its current estimate: a
	 * radius of search_radius [m] right after an accepted closure (or at
	 * the start), growing by search_radius_growth [m per m] of path driven
	 * since, up to max_search_radius [m]. */
	double search_radius = 4.0;
	double search_radius_growth = 0;
	double max_search_radius = 15.0;
	/** A candidate's submap holds it and this many keyframes on each side. */
	unsigned submap_keyframes = 5;
	/** Accept a loop match scoring at least this (fitness / beams). */
	double min_score = 0.75;
	/** ... whose translation is constrained in both directions (see
	 * ScanMatcher::translationConditioning): rejects corridor matches. */
	double min_conditioning = 0.3;
	/** Verification on the beams the submap covers (its scans' rays and
	 * endpoints; LoopVerification.h): at least this fraction of the scan's
	 * beams is covered at the matched pose [0, 1]. */
	double min_coverage = 0;
	/** ... the match scores (field mean over covered beams) at least this
	 * much better than the front end's estimate, for corrections above
	 * 0.1 m: a correction the submap does not prefer is no evidence
	 * [-1, 1]; 0: not worse than the estimate; -1: no check. 0 refuses
	 * the corridor ring's slides (test_builder_loops: ATE 1.07 -> 0.084 m);
	 * -0.1 lets one through (0.41 m). */
	double min_score_gain = 0;
	/** ... and is a unique peak: the scan slid along either principal axis
	 * of its translation information or their diagonals, by 0.5 m up to
	 * the submap's extent (at most max_slide), scores below this fraction
	 * of the match (1: no check) [0, 1]. */
	double max_slide_ratio = 1.0;
	double max_slide = 6.0;
	/** ... whose correction (matched vs estimated position) is at most
	 * 0.1 m + this fraction of the path driven since the old keyframe: the
	 * front end cannot have drifted more (0: no limit). */
	double max_drift_ratio = 0;
	/** ... and confirmed by the next keyframe's match: both corrections
	 * (matched (-) estimated) agree within these [m], [rad]. */
	double confirm_xy = 0.3;
	double confirm_phi = mrpt::DEG2RAD(3.0);
	/** Spread of the loop search around the current estimate [m], [rad]. */
	double search_sigma_xy = 0.5;
	double search_sigma_phi = mrpt::DEG2RAD(5.0);
	/** Edge uncertainties: consecutive keyframes (front end) and loops. */
	double odom_sigma_xy = 0.05;
	double odom_sigma_phi = mrpt::DEG2RAD(1.0);
	/** Loop edges are stiffer than consecutive ones: a closure is one edge
	 * per keyframe (issue #11 removed the duplicate that consecutive
	 * closures added), and at the consecutive edges' 0.05 m / 1 deg ACES
	 * with loops lost its closures (seeds 1-5: 0.19-0.55 m; 0.047-0.050 m
	 * at these values). */
	double loop_sigma_xy = 0.035;
	double loop_sigma_phi = mrpt::DEG2RAD(0.7);
	/** Back end (KeyframeGraph): true, a Ceres pose graph whose loop edges
	 * are switchable constraints; false, MRPT's Levenberg-Marquardt
	 * (graphslam::optimize_graph_spa_levmarq), every edge kept. Off: on
	 * Intel and ACES with loops the Ceres graph measured worse (issue #11). */
	bool robust_back_end = false;
	/** Back end (robust_back_end): the std of a loop edge's switch
	 * prior; a loop edge stays on while its error costs less than being off. */
	double switch_sigma = 0.1;
	/** Back end: solver iterations per optimization. */
	unsigned max_iterations = 50;
	/** Re-build the grid when the optimization moved a keyframe this far [m]. */
	double rebuild_min_correction = 0.05;
	/** A re-built grid holds keyframes only (fewer hits per wall cell than
	 * the front end's insertions): its match field stamps cells from this
	 * paper value on. */
	double rebuild_field_min_value = 0.25;

	void loadFromConfigFile(const mrpt::config::CConfigFileBase& c, const std::string& s) override;
	void saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const override;
	void validate() const;

   private:
	/** saveToConfigFile()'s second half (from max_drift_ratio on). */
	void saveMoreToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const;
};

/** A loop edge found by the LoopCloser: where keyframe `to` sits in the
 * frame of the older keyframe `from`, as the loop match measured it. */
struct LoopEdge
{
	std::size_t from = 0, to = 0;
	mrpt::math::TPose2D rel;
};

/** The loop-closure front end: for the newest keyframe, finds an old
 * keyframe to match against, matches, verifies, and proposes loop edges.
 * It does not touch the keyframes or the graph (KeyframeGraph.h owns
 * them). */
class LoopCloser
{
   public:
	struct Result
	{
		bool tried = false;	 //!< a candidate was matched
		bool closed = false;  //!< loop edges are proposed (`edges`)
		/** The match passed its checks and waits for the next keyframe's
		 * confirmation (neither closed nor rejected). */
		bool pending = false;
		double score = 0;  //!< of the loop match
		double conditioning = 0;  //!< of the loop match
		std::size_t candidate = 0;
		std::vector<LoopEdge> edges;  //!< to add to the graph
		/** Why the candidate was rejected, or what it waits for (pending);
		 * empty when closed. */
		std::string reason;
	};

	void setOptions(
		const TLoopClosureOptions& o, const TGridOptions& grid, const TSSGAOptions& ga,
		const TMatcherOptions& m);
	void clear();

	/** Looks for a loop of keyframe k = kfs.size() - 1 (the newest). */
	Result search(const std::vector<Keyframe>& kfs, std::mt19937_64& rng);

   private:
	/** A match waiting for confirmation by the next keyframe. */
	struct Pending
	{
		std::size_t k = 0, j = 0;
		mrpt::math::TPose2D matched, estimated;
		bool added = false;	 //!< its loop edge is in the graph (it closed a loop)
	};

	/** The search radius for keyframe k (search_radius, growing with the
	 * path since the last closure). */
	double searchRadius(const std::vector<Keyframe>& kfs, std::size_t k) const;
	/** The keyframe nearest to keyframe k, at least min_keyframe_gap older
	 * and within searchRadius(); nullopt if none. */
	std::optional<std::size_t> nearestOldKeyframe(
		const std::vector<Keyframe>& kfs, std::size_t k) const;
	/** The loop match m of keyframe k on the submap of keyframe j passes
	 * min_score, searchRadius(), min_conditioning (sets r.conditioning),
	 * max_drift_ratio and the covered-beam checks (verifyCovered);
	 * otherwise sets r.reason. */
	bool acceptMatch(
		const std::vector<Keyframe>& kfs, std::size_t k, std::size_t j, const GridMapper& submap,
		const MatchResult& m, Result& r) const;
	/** min_coverage, min_score_gain and max_slide_ratio on the beams the
	 * submap of keyframes j0..j1 covers (LoopVerification.h). */
	bool verifyCovered(
		const std::vector<Keyframe>& kfs, std::size_t k, const GridMapper& submap,
		const MatchResult& m, Result& r) const;
	/** The pending match is the previous keyframe's and its correction
	 * agrees with `now`'s (confirm_xy, confirm_phi). */
	bool confirms(const Pending& now) const;

	TLoopClosureOptions opts_;
	TGridOptions grid_;
	ScanMatcher matcher_;
	std::optional<Pending> pending_;
	std::size_t last_closure_ = 0;	//!< newest keyframe of the last accepted closure
	std::size_t j0_ = 0, j1_ = 0;  //!< the submap of the current search
};

}  // namespace mrpt_gbaram
