/* mrpt_gbaram — degenerate geometry: a scan whose fitness is flat along one
 * direction (a bare corridor's axis). Detected from the fitness's curvature
 * at the match; along the flat direction the motion prior is trusted instead
 * of the SSGA's noise. */
#pragma once

#include <mrpt/math/TPose2D.h>
#include <mrpt_gbaram/metric/GridMapper.h>
#include <mrpt_gbaram/metric/ScanBeams.h>

namespace mrpt_gbaram
{
/** The translation curvature of the fitness at a pose. */
struct Degeneracy
{
	/** Smaller over larger eigenvalue of the (negated) 2x2 Hessian of the
	 * fitness in (x, y): near 0 in a bare corridor, near 1 in a corner. 1
	 * when the fitness is not curved downwards at all (not at a peak). */
	double ratio = 1.0;
	/** Unit vector of the flat direction (the smaller eigenvalue's). */
	double axis_x = 1.0, axis_y = 0.0;
	bool degenerate = false;  //!< ratio < the threshold
};

/** The fitness's curvature at `pose` from central differences over `step`
 * [m] (9 fitness evaluations); `degenerate` when ratio < threshold
 * (threshold 0: never). */
Degeneracy measureDegeneracy(
	const GridMapper& map, const ScanBeams& beams, const mrpt::math::TPose2D& pose, double step,
	double threshold);

/** `matched` with its translation from `predicted` kept only across the
 * flat axis: along it, the prediction's. The heading is the match's. */
mrpt::math::TPose2D keepConstrained(
	const mrpt::math::TPose2D& matched, const mrpt::math::TPose2D& predicted, const Degeneracy& d);

}  // namespace mrpt_gbaram
