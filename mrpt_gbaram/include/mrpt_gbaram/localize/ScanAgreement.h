/* mrpt_gbaram — negative evidence for a pose hypothesis on a known grid.
 *
 * The match score (mean match field at the beam endpoints) only rewards
 * endpoints near walls; in a building of alike corridors a wrong place
 * scores as well as the right one, because the side walls fit either way.
 * What tells them apart is what the scan says is NOT there: a beam whose
 * ray crosses a cell the map holds occupied well before its endpoint (a
 * wall the robot sees through), or whose endpoint falls in known free space
 * with no wall near (a wall the map does not have). Beams over unknown
 * cells say nothing and are not counted, so a robot at the map's edge is
 * not punished for what the map never saw. No I/O. */
#pragma once

#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/math/TPose2D.h>
#include <mrpt_gbaram/metric/ScanBeams.h>

#include <cstddef>

namespace mrpt_gbaram
{
struct ScanAgreement
{
	std::size_t beams = 0;	//!< beams checked
	/** Beams whose ray or endpoint meets known (free or occupied) cells. */
	std::size_t covered = 0;
	std::size_t hits = 0;  //!< endpoint within the margin of an occupied cell
	std::size_t through = 0;  //!< ray crosses an occupied cell before the endpoint
	std::size_t in_free = 0;  //!< endpoint in known free space, no wall near

	/** Contradicting beams per covered beam (0 when none is covered). */
	double contradiction() const
	{
		return covered ? static_cast<double>(through + in_free) / static_cast<double>(covered)
					   : 0.0;
	}
	/** Covered beams per checked beam. */
	double coverage() const
	{
		return beams ? static_cast<double>(covered) / static_cast<double>(beams) : 0.0;
	}
};

/** The beams a localization check looks at (an evenly spread subset). */
constexpr std::size_t kAgreementBeams = 90;

/** Checks at most `max_beams` beams (evenly spread) of `beams` at `pose`:
 * a cell of free probability below 0.35 is occupied, above 0.65 free;
 * `margin` [m] is the slack around the endpoint (pose and map error). */
ScanAgreement scanAgreement(
	const mrpt::maps::COccupancyGridMap2D& grid, const ScanBeams& beams,
	const mrpt::math::TPose2D& pose, double margin, std::size_t max_beams);

}  // namespace mrpt_gbaram
