/* mrpt_gbaram — internal: verification of a loop match against the
 * candidate's submap, fair to both poses and blind to no slide.
 *
 * A submap holds only a short stretch of the world. A beam whose endpoint
 * falls outside what the submap's scans saw scores 0 wherever the scan is
 * put, so comparing the match with the front end's estimate over all beams
 * favours whichever pose puts more endpoints on the submap, which is how a
 * scan slides along a corridor. Here both are scored on the covered beams
 * only (SubmapCoverage: the submap scans' rays and endpoints), and the
 * match must be a unique peak: the scan slid along the principal axes of
 * the match's translation information (and their diagonals), by more than
 * the basin and up to the submap's extent, must score clearly less. */
#pragma once

#include <mrpt/math/TPose2D.h>
#include <mrpt_gbaram/metric/Keyframe.h>
#include <mrpt_gbaram/metric/ScanBeams.h>

#include "metric/MatchField.h"

#include <cstdint>
#include <vector>

namespace mrpt_gbaram::detail
{
/** The cells (world frame) the scans of keyframes j0..j1 saw: along their
 * rays (free space) and at their endpoints (dilated by one cell). */
class SubmapCoverage
{
   public:
	SubmapCoverage(
		const std::vector<Keyframe>& kfs, std::size_t j0, std::size_t j1, double resolution);
	bool covers(double x, double y) const;
	/** Extent of the submap's endpoints along the unit direction (ux, uy) [m]. */
	double extent(double ux, double uy) const;

   private:
	void mark(double x, double y);
	double x0_ = 0, y0_ = 0, res_ = 0.1;
	int sx_ = 0, sy_ = 0;
	std::vector<uint8_t> cells_;
	std::vector<float> px_, py_;  //!< the endpoints (world)
};

/** The match field averaged over the beams whose endpoints the coverage
 * holds, at `pose` (nearest cell, as the fitness). */
struct CoveredScore
{
	double mean = 0;
	std::size_t covered = 0;
};
CoveredScore coveredScore(
	const MatchField& f, const SubmapCoverage& cov, const ScanBeams& b,
	const mrpt::math::TPose2D& pose);

/** The principal axes of the translation information (sum of g g^T of the
 * field gradient over covered beams) at `pose`: the flat one first. */
struct TranslationAxes
{
	double flat_x = 1, flat_y = 0, firm_x = 0, firm_y = 1;
};
TranslationAxes translationAxes(
	const MatchField& f, const SubmapCoverage& cov, const ScanBeams& b,
	const mrpt::math::TPose2D& pose);

/** The best covered score of the scan moved from `pose` along (ux, uy) by
 * min_offset <= |d| <= max_offset (with small sideways and heading
 * jitter), among offsets that keep at least `min_covered` beams covered;
 * 0 if none does. */
double bestSlidScore(
	const MatchField& f, const SubmapCoverage& cov, const ScanBeams& b,
	const mrpt::math::TPose2D& pose, double ux, double uy, double min_offset, double max_offset,
	std::size_t min_covered);

}  // namespace mrpt_gbaram::detail
