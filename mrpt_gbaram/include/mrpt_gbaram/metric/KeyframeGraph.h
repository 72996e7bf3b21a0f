/* mrpt_gbaram — the keyframe graph: the one owner of the keyframes, of the
 * edges between them (consecutive keyframes from the front end, loop edges
 * from the LoopCloser) and of the policy that says when the map must be
 * re-built.
 *
 * The back end ([LOOP_CLOSURE] robust_back_end) is a pose graph solved with
 * Ceres in which every loop edge is a switchable constraint
 * (src/metric/RobustPoseGraph.h): a loop edge the rest of the graph
 * contradicts is switched off instead of folding the map; or MRPT's
 * Levenberg-Marquardt, which keeps every edge.
 *
 * The builder hands it each new keyframe and gets back a Correction: whether
 * the optimization moved the keyframes, by how much, and whether the grid
 * must be re-built from them. The builder never edits the keyframes. */
#pragma once

#include <mrpt/math/TPose2D.h>
#include <mrpt_gbaram/metric/Keyframe.h>
#include <mrpt_gbaram/metric/LoopCloser.h>

#include <cstddef>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace mrpt_gbaram
{
/** An edge of the keyframe graph: keyframe `to` seen from keyframe `from`. */
struct GraphEdge
{
	std::size_t from = 0, to = 0;
	mrpt::math::TPose2D rel;  //!< pose of `to` in the frame of `from`
	double sigma_xy = 0, sigma_phi = 0;	 //!< [m], [rad]
	bool loop = false;	//!< a loop edge (else consecutive keyframes)
	/** Loop edges: the back end's trust in it, in [0, 1] (the switch of a
	 * switchable constraint); 1 for consecutive edges. */
	double weight = 1;
};

/** One loop-closure search that matched a candidate: what the viewer and
 * the run summary show. `keyframe` is the new keyframe, `candidate` the old
 * one it was matched against (indices into KeyframeGraph::keyframes()). */
struct LoopAttempt
{
	enum class Outcome
	{
		Proposed,  //!< passed the checks, waits for the next keyframe's confirmation
		Accepted,  //!< loop edges were added to the graph
		Rejected,  //!< `reason` says why
		/** Accepted, but the back end switched its loop edges off (weight
		 * < 0.5): the rest of the graph contradicts it. */
		SwitchedOff
	};
	std::size_t keyframe = 0, candidate = 0;
	Outcome outcome = Outcome::Proposed;
	double score = 0;  //!< of the loop match (fitness / beams)
	std::string reason;	 //!< why it was rejected, or what it waits for; empty when accepted
	/** Accepted: the smallest back-end weight of its loop edges after the
	 * latest optimization (1 otherwise). */
	double weight = 1;
};

class KeyframeGraph
{
   public:
	/** What adding a keyframe did to the graph. */
	struct Correction
	{
		LoopCloser::Result loop;  //!< the loop search for the new keyframe
		bool moved = false;	 //!< the optimizer moved the keyframes
		double max_correction = 0;	//!< the largest keyframe move [m]
		bool rebuild = false;  //!< the grid must be re-built (rebuild_min_correction)
		/** Set when the optimization failed (non-finite values, solver
		 * failure): the keyframes kept their last good poses. */
		std::string warning;
	};
	/** Loop-closure counts over the run (summary.json). */
	struct LoopStats
	{
		std::size_t proposed = 0;  //!< loop searches that matched a candidate
		std::size_t verified = 0;  //!< accepted and confirmed: loop edges added
		std::size_t rejected = 0;  //!< matched but refused (LoopAttempt::reason)
		std::size_t switched_off = 0;  //!< closures the back end turned off (weight < 0.5)
		std::size_t failures = 0;  //!< optimizations that failed (estimate kept)
	};

	void setOptions(
		const TLoopClosureOptions& o, const TGridOptions& grid, const TSSGAOptions& ga,
		const TMatcherOptions& m);
	void clear();

	/** Appends `kf` (its front-end pose), links it to the previous one and,
	 * if `search`, looks for a loop; on a loop, optimizes the graph. */
	Correction addKeyframe(Keyframe kf, std::mt19937_64& rng, bool search = true);

	const std::vector<Keyframe>& keyframes() const { return kfs_; }
	const std::vector<GraphEdge>& edges() const { return edges_; }
	bool empty() const { return kfs_.empty(); }
	const Keyframe& newest() const { return kfs_.back(); }
	std::size_t size() const { return kfs_.size(); }
	/** Loop closures accepted (each adds up to two loop edges). */
	std::size_t loopClosures() const { return closures_; }
	/** Every loop search that matched a candidate, oldest first. */
	const std::vector<LoopAttempt>& loopAttempts() const { return attempts_; }
	const LoopStats& loopStats() const { return stats_; }

   private:
	/** Optimizes the graph (RobustPoseGraph.h) and writes the poses into
	 * kfs_ and the loop edges' weights; sets c.max_correction, or
	 * c.warning and returns false when the optimization failed. */
	bool optimize(Correction& c);
	/** The poses MRPT's Levenberg-Marquardt gives (robust_back_end off):
	 * every edge kept, weight 1. */
	std::vector<mrpt::math::TPose2D> optimizeLevmarq() const;
	/** The accepted attempts' weights and outcomes, and the switched-off
	 * count, from the loop edges' weights. */
	void updateSwitches();
	/** Appends the loop search `r` of keyframe k to attempts_. */
	void recordAttempt(std::size_t k, const LoopCloser::Result& r);

	TLoopClosureOptions opts_;
	LoopCloser closer_;
	std::vector<Keyframe> kfs_;
	std::vector<GraphEdge> edges_;
	std::size_t closures_ = 0;
	std::vector<LoopAttempt> attempts_;
	/** For each loop edge (index into edges_), its attempt in attempts_. */
	std::vector<std::pair<std::size_t, std::size_t>> loop_edge_attempt_;
	LoopStats stats_;
};

}  // namespace mrpt_gbaram
