/* mrpt_gbaram — beams that hit something moving (issue #10).
 *
 * A beam whose endpoint falls where the map has repeatedly seen free space
 * hits an object that was not there before: a person, a door, a cart. It is
 * evidence of a moving object, not of a pose error, so it must not pull the
 * pose. The test reads the grid's own log-odds (MRPT's Bayesian insertion
 * or Table I): the endpoint's cell and every cell within a margin must be
 * free with at least a given probability. The margin keeps the beams on a
 * wall when the candidate pose is a little off (the cells just in front of
 * a wall are seen free by every beam that hits it). */
#pragma once

#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/math/TPose2D.h>
#include <mrpt_gbaram/metric/ScanBeams.h>

#include <cstdint>
#include <vector>

namespace mrpt_gbaram
{
/** One flag per beam of `beams` placed at `pose`: 1 when its endpoint cell
 * and every cell within `margin_cells` (a square window) are free with
 * probability >= min_free (in (0.5, 1)); 0 otherwise (also off the grid).
 * Returns the number of flagged beams. */
std::size_t flagDynamicBeams(
	const mrpt::maps::COccupancyGridMap2D& grid, const ScanBeams& beams,
	const mrpt::math::TPose2D& pose, double min_free, int margin_cells,
	std::vector<uint8_t>& flags);

/** The beams whose flag is 0, in order (sensor data and counts kept). */
ScanBeams keepUnflagged(const ScanBeams& beams, const std::vector<uint8_t>& flags);

}  // namespace mrpt_gbaram
