/* mrpt_gbaram — the fitness of eq. 6, the SSGA's hot loop.
 *
 *   fit_k = sum_{i=1..M} map_0(x_{i,L}, y_{i,L})                      (6)
 *
 * the paper value at the endpoint cell of every valid beam, with the scan
 * placed at the candidate pose. The beams come precomputed in the robot
 * frame (ScanBeams), so one candidate costs one sin/cos and M cell reads.
 * Endpoints outside the grid read 0 (unknown). */
#pragma once

#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/math/TPose2D.h>
#include "metric/MatchField.h"
#include <mrpt_gbaram/metric/ScanBeams.h>

namespace mrpt_gbaram
{
/** Eq. 6 literally: v at the endpoint cell, v in {-1, 0, 0.5, 1} on a
 * Table I grid (any value in [-1, 1] on a Bayesian grid). Cell index as
 * Algorithm 1's ceil(alpha_Map u), the same cell insertScanTableI() writes. */
double fitnessPaper(
	const mrpt::maps::COccupancyGridMap2D& grid, const ScanBeams& beams,
	const mrpt::math::TPose2D& pose);

/** Eq. 6 with map_0 replaced by the smoothed match field (values in
 * [0, 1], nearest cell). On a CPU with AVX2 eight beams go at once; the
 * result is bit for bit that of fitnessFieldScalar(). */
double fitnessField(
	const MatchField& field, const ScanBeams& beams, const mrpt::math::TPose2D& pose);

/** fitnessField() one beam after the other, on any CPU: the reference the
 * vector path is tested against. */
double fitnessFieldScalar(
	const MatchField& field, const ScanBeams& beams, const mrpt::math::TPose2D& pose);

/** The same as fitnessField() but bilinear, returning the gradient with
 * respect to (x, y, phi) too; used by the local refinement. */
double fitnessFieldWithGradient(
	const MatchField& field, const ScanBeams& beams, const mrpt::math::TPose2D& pose,
	double grad[3]);

}  // namespace mrpt_gbaram
