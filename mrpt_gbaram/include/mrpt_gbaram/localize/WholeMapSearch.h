/* mrpt_gbaram — the whole map searched at every heading, by branch and
 * bound: a candidate source for the global search that needs neither a
 * place signature nor a heading (a robot driving a corridor the other way
 * than when it was mapped sees nothing its places were learnt from).
 *
 * The score is eq. 6 on the match field, quantised up to a byte a cell.
 * Translations go over the map's cells, headings in steps of heading_step.
 * A node of level l covers 2^l x 2^l translations at one heading; its bound
 * sums, over the beams, the largest field value in the 2^l x 2^l window the
 * beam's endpoint sweeps, read from a precomputed max-pyramid, so no pose in
 * the node scores more than its bound (for the quantised score). A node
 * whose bound is below the k-th best distinct pose found so far (or
 * below_best under the best, or min_score) is cut, as is one with no free cell in its window: the
 * robot stands in space the map has seen free. Children go best bound first, so good leaves come
 * early and raise the cut. (The method is that of Hess et al., "Real-time loop closure in 2D LIDAR
 * SLAM", ICRA 2016, applied to the whole map.) No I/O. */
#pragma once

#include <mrpt/math/TPose2D.h>
#include <mrpt_gbaram/metric/GridMapper.h>
#include <mrpt_gbaram/metric/ScanBeams.h>

#include <cstdint>
#include <vector>

namespace mrpt_gbaram
{
/** A pose of the whole-map search: its score is the quantised field sum per
 * beam, in [0, 1]. */
struct WholeMapCandidate
{
	mrpt::math::TPose2D pose;
	double score = 0;
};

/** What one search asked for. */
struct WholeMapQuery
{
	double heading_step = 0.0174533;  //!< [rad]
	double min_score = 0.5;	 //!< per beam
	std::size_t best = 4;  //!< distinct poses returned, best first
	/** ... that score at most this much less than the best one. */
	double below_best = 0.2;
	/** Poses closer than both of these are one (the better kept). */
	double distinct_distance = 0.5;	 //!< [m]
	double distinct_angle = 0.0872665;	//!< [rad]
};

class WholeMapSearch
{
   public:
	/** (Re)builds the pyramids from the map's match field and grid when
	 * they changed since the last call (geometry or stamps); cheap
	 * otherwise. */
	void prepare(const GridMapper& map);

	/** The best distinct poses of `beams` over the prepared map. */
	std::vector<WholeMapCandidate> search(const ScanBeams& beams, const WholeMapQuery& q) const;

	/** Nodes whose bound was computed in the last search (its cost). */
	std::size_t nodesVisited() const { return visited_; }
	int levels() const { return levels_; }

   private:
	struct Node;
	struct Rotated;
	/** Field bound of level l at cell (cx, cy): the largest value in
	 * [cx, cx + 2^l) x [cy, cy + 2^l); 0 off the map. */
	int bound(int l, int cx, int cy) const
	{
		const int x = cx + pad_, y = cy + pad_;
		if (x < 0 || y < 0 || x >= w_ || y >= h_) return 0;
		return value_[static_cast<std::size_t>(l)][static_cast<std::size_t>(x + y * w_)];
	}
	bool anyFree(int l, int cx, int cy) const
	{
		const int x = cx + pad_, y = cy + pad_;
		if (x < 0 || y < 0 || x >= w_ || y >= h_) return false;
		return free_[static_cast<std::size_t>(l)][static_cast<std::size_t>(x + y * w_)] != 0;
	}
	int nodeBound(const Rotated& r, int l, int tx, int ty) const;
	void descend(
		const std::vector<Rotated>& rot, const Node& n, const WholeMapQuery& q, double invBeams,
		std::vector<WholeMapCandidate>& best) const;

	std::vector<std::vector<uint8_t>> value_, free_;  //!< per level
	int levels_ = 0, pad_ = 0, w_ = 0, h_ = 0, sx_ = 0, sy_ = 0;
	double x0_ = 0, y0_ = 0, res_ = 0;
	/** What the pyramids were built from. */
	const void* built_from_ = nullptr;
	std::size_t built_stamps_ = 0, built_erased_ = 0, built_inserted_ = 0;
	mutable std::size_t visited_ = 0;
};

}  // namespace mrpt_gbaram
