/* mrpt_gbaram — the relation metric of Kümmerle et al., "On measuring the
 * accuracy of SLAM algorithms", Autonomous Robots 27(4), 2009.
 *
 * Algorithm only: reading relation files lives in the app layer
 * (gbaram_apps/io/RelationsFile.h); the pose helpers it uses are in
 * PoseHelpers.h. */
#pragma once

#include <mrpt_gbaram/eval/PoseHelpers.h>  // relativePose, nearestInTime, ...
#include <mrpt_gbaram/eval/Trajectory.h>

#include <cstddef>
#include <optional>
#include <vector>

namespace mrpt_gbaram
{
/** A ground-truth relation: `delta` is the robot pose at time t2 expressed
 * in the frame of the robot pose at time t1 (metres, radians). */
struct Relation
{
	double t1 = 0, t2 = 0;
	mrpt::math::TPose2D delta;
};

/** Summary of a set of non-negative errors. `std` is the POPULATION standard
 * deviation (divide by count, not count-1), as in Kümmerle's tables. All
 * zero when count == 0. */
struct ErrorStats
{
	double mean = 0, std = 0, max = 0;
	std::size_t count = 0;
};

struct RelationReport
{
	ErrorStats trans_m;	 ///< translational error, metres
	ErrorStats rot_deg;	 ///< absolute rotational error, degrees
	std::size_t relations = 0;	///< relations given (scored + missing)
	std::size_t missing = 0;  ///< relations with no estimate near t1 or t2
	/** One entry per SCORED relation, in input order (missing ones skipped).*/
	std::vector<double> per_relation_trans, per_relation_rot_deg;
	std::vector<double> per_relation_t2;  ///< t2 of each scored relation
};

/** Scores `est` against `rels`.
 *
 * For each relation, the poses of `est` nearest in time to t1 and t2 are
 * used; if either is more than `maxTimeGap` seconds away the relation is
 * counted in `missing` and not scored.
 *
 * Error convention (Kümmerle's ε = δ_est ⊖ δ_gt):
 *   est_rel = est(t1)⁻¹ ⊕ est(t2)
 *   e       = delta⁻¹ ⊕ est_rel
 *   trans   = sqrt(e.x² + e.y²)            [m]   (= |t_est − t_gt|)
 *   rot     = |wrapToPi(e.phi)| · 180/π    [deg]
 *
 * @throws std::invalid_argument if `est` is not sorted by time
 *         (non-decreasing t) or maxTimeGap is negative / NaN. */
RelationReport evaluateRelations(
	const Trajectory& est, const std::vector<Relation>& rels, double maxTimeGap = 0.05);

/** Mean, population std and max of `values` (zeros if empty). Finite for
 * finite values, even near DBL_MAX (the sums do not overflow). */
ErrorStats computeErrorStats(const std::vector<double>& values);

}  // namespace mrpt_gbaram
