/* mrpt_gbaram — a temporary local map of the last scans, for tracking on a
 * saved map beyond its edge.
 *
 * Localization only never changes the saved map, so where the robot drives
 * into space the map never saw, the scans meet unknown cells and there is
 * nothing to match against. Like the local trajectory of Cartographer's
 * pure localization, the scans posed last are inserted (in the saved map's
 * frame) into a small grid of their own, and a scan the saved map does not
 * cover is matched against that. Two grids overlap: each insertion goes
 * into both, the older one is matched against, and once it holds `span`
 * insertions the younger one (holding span / 2) takes over and a fresh one
 * starts, so the grid matched against always holds the last span / 2 to
 * span insertions and old drift does not pile up. The grids are written
 * only when matched against: while the robot is on the saved map, the
 * insertions wait in a queue (at most span per grid), so tracking on the
 * map pays no grid updates. Never saved. No I/O. */
#pragma once

#include <mrpt/math/TPose2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt_gbaram/metric/GridMapper.h>
#include <mrpt_gbaram/metric/ScanBeams.h>

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

namespace mrpt_gbaram
{
class LocalSubmap
{
   public:
	/** The grid model of the scans (as the map's), the insertions per grid
	 * (`span`, >= 2) and the motion between insertions [m], [rad]. */
	void setOptions(const TGridOptions& grid, unsigned span, double lin, double ang);
	/** Forgets every scan (a new fix, a lost track). */
	void clear();

	/** Inserts a posed scan if the robot moved lin or turned ang since the
	 * last insertion; returns whether it did. */
	bool insert(
		const mrpt::obs::CObservation2DRangeScan& scan, const ScanBeams& beams,
		const mrpt::math::TPose2D& pose);

	/** Whether the grid matched against holds any scan. */
	bool empty() const { return count_[active_] == 0; }
	/** The grid to match against (the older one), with every insertion so
	 * far applied. */
	const GridMapper& grid() const;
	/** Scans in the grid matched against. */
	std::size_t scans() const { return count_[active_]; }

   private:
	/** An insertion not yet applied to its grid. */
	struct Queued
	{
		mrpt::obs::CObservation2DRangeScan scan;
		ScanBeams beams;
		mrpt::math::TPose2D pose;
	};
	/** Grid k starts afresh around `pose` (when next matched against). */
	void restart(std::size_t k, const mrpt::math::TPose2D& pose);

	TGridOptions opts_;
	unsigned span_ = 40;
	double lin_ = 0.1, ang_ = 0.05;
	/** Written lazily by grid(): the restarts and insertions pending. */
	mutable std::array<GridMapper, 2> grids_;
	mutable std::array<std::optional<mrpt::math::TPose2D>, 2> fresh_;
	mutable std::array<std::vector<Queued>, 2> queue_;
	std::array<std::size_t, 2> count_{0, 0};
	std::size_t active_ = 0;
	std::optional<mrpt::math::TPose2D> last_;
};

}  // namespace mrpt_gbaram
