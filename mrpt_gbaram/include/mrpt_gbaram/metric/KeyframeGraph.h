/* mrpt_gbaram — the keyframe graph: the one owner of the keyframes, of the
 * edges between them (consecutive keyframes from the front end, loop edges
 * from the LoopCloser) and of the policy that says when the map must be
 * re-built.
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
		Rejected  //!< `reason` says why
	};
	std::size_t keyframe = 0, candidate = 0;
	Outcome outcome = Outcome::Proposed;
	double score = 0;  //!< of the loop match (fitness / beams)
	std::string reason;	 //!< why it was rejected, or what it waits for; empty when accepted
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

   private:
	/** Optimizes the graph and writes the poses into kfs_; returns the
	 * largest keyframe move [m]. */
	double optimize();
	/** Appends the loop search `r` of keyframe k to attempts_. */
	void recordAttempt(std::size_t k, const LoopCloser::Result& r);

	TLoopClosureOptions opts_;
	LoopCloser closer_;
	std::vector<Keyframe> kfs_;
	std::vector<GraphEdge> edges_;
	std::size_t closures_ = 0;
	std::vector<LoopAttempt> attempts_;
};

}  // namespace mrpt_gbaram
