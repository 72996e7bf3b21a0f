/* mrpt_gbaram — the paper's map update: Algorithm 1 with the state
 * transitions of Table I, written into an MRPT COccupancyGridMap2D through
 * the cell convention of GridValues.h. */
#pragma once

#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/math/TPose2D.h>
#include "metric/GridValues.h"
#include <mrpt_gbaram/metric/ScanBeams.h>

namespace mrpt_gbaram
{
/** Table I, as read in docs/DESIGN.md §3. A sample before the endpoint (j < L)
 * turns unknown into empty and occupied into partially occupied; the
 * endpoint (j = L) turns unknown into occupied and empty into partially
 * occupied; every other case keeps its value. */
constexpr CellState tableITransition(CellState s, bool endpoint)
{
	if (!endpoint)
	{
		if (s == CellState::Unknown) return CellState::Empty;
		if (s == CellState::Occupied) return CellState::Partial;
		return s;
	}
	if (s == CellState::Unknown) return CellState::Occupied;
	if (s == CellState::Empty) return CellState::Partial;
	return s;
}

/** Cell index of Algorithm 1, x_{i,j} = ceil(alpha_Map * u), expressed in
 * the grid's own indices: the cell whose upper edge is the first grid line
 * at or above u. It equals MRPT's x2idx() except on exact cell borders. */
inline int paperCellIndex(double u, double origin, double resolution)
{
	return static_cast<int>(std::ceil((u - origin) / resolution)) - 1;
}

/** World-frame bounding box of a scan: its endpoints and the robot. */
struct ScanExtent
{
	double x0, x1, y0, y1;
};

/** The extent of the endpoints of `beams` seen from `robotPose`. */
ScanExtent scanExtent(const ScanBeams& beams, const mrpt::math::TPose2D& robotPose);

/** Algorithm 1: inserts the valid beams of a scan taken at `robotPose`.
 * Beam i is walked in L_i = ceil(alpha_res * d_i) samples (alpha_res in
 * samples per metre); each sample's cell goes through Table I. Samples
 * j < L_i that fall in the endpoint's own cell are skipped, otherwise a
 * fresh endpoint would turn empty and then partial within one beam.
 * The grid grows (new cells unknown) to hold the scan. Returns the number
 * of cells visited. */
std::size_t insertScanTableI(
	mrpt::maps::COccupancyGridMap2D& grid, const ScanBeams& beams,
	const mrpt::math::TPose2D& robotPose, double alpha_res);

/** The same, with the scan's extent already known (scanExtent()). */
std::size_t insertScanTableI(
	mrpt::maps::COccupancyGridMap2D& grid, const ScanBeams& beams,
	const mrpt::math::TPose2D& robotPose, double alpha_res, const ScanExtent& extent);

/** Grows `grid` (new cells unknown, v = 0) so that it holds `extent` plus
 * `margin` metres on each side. */
void growGridToFit(mrpt::maps::COccupancyGridMap2D& grid, const ScanExtent& extent, double margin);

}  // namespace mrpt_gbaram
