/* mrpt_gbaram — following a localized robot on a saved map, and beyond the
 * map's edge.
 *
 * Each tracked scan is matched against the saved map where the map supports
 * it (the last scan scored at least map_support on the saved map, fitness
 * per beam), else against a LocalSubmap of the last scans in the
 * map's frame; when the robot comes back, the saved map takes over again.
 * Driving into unmapped space does not lose the track: a scan is a bad one
 * (the lost-track test) only when it contradicts the saved map (its rays
 * cross mapped walls, or end in mapped free space: ScanAgreement.h, with at
 * least min_coverage of the beams on known cells), or when it fits neither
 * reference (score below lost_score). Off the map where the saved map has
 * cells again, every few scans the scan is matched on the saved map, and
 * that pose is taken when the map supports it (within hint_radius), so the
 * drift of the local track does not keep it off the map. No I/O. */
#pragma once

#include <mrpt/math/TPose2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt_gbaram/localize/LocalSubmap.h>
#include <mrpt_gbaram/localize/LocalizationOptions.h>
#include <mrpt_gbaram/localize/ScanAgreement.h>
#include <mrpt_gbaram/metric/GridMapper.h>
#include <mrpt_gbaram/metric/ScanBeams.h>

#include <cstddef>

namespace mrpt_gbaram
{
class MapTrack
{
   public:
	/** The localization options, the grid model of the local submap (the
	 * map's) and the motion between its insertions [m], [rad]. */
	void setOptions(
		const TLocalizationOptions& o, const TGridOptions& grid, double lin, double ang);
	/** A new fix or a lost track: the local submap is forgotten and the
	 * saved map is the reference again. */
	void reset();

	/** What the next scan is matched against: `map` (the saved map) or the
	 * local submap. */
	const GridMapper& reference(const GridMapper& map) const;
	/** Whether reference() is the local submap. */
	bool offMap() const;

	/** After a scan was matched (score: against reference()) to `pose`:
	 * checks it against the saved map, remembers the map's support for the
	 * next reference(), and returns whether it is a bad scan. */
	bool badScan(
		const GridMapper& map, const ScanBeams& beams, const mrpt::math::TPose2D& pose,
		double score);
	/** Adds a posed scan to the local submap (when the robot moved). */
	void insert(
		const mrpt::obs::CObservation2DRangeScan& scan, const ScanBeams& beams,
		const mrpt::math::TPose2D& pose);

	/** Whether to try the saved map again now: off it, but with the last
	 * scan's rays on known cells (min_coverage), every few scans, or at
	 * once when the scan was a bad one (`bad`: it contradicts the map). */
	bool rejoinDue(bool bad);

	/** The last check (badScan()) and the saved map's score of that scan. */
	const ScanAgreement& lastAgreement() const { return last_; }
	double lastMapScore() const { return map_score_; }

   private:
	TLocalizationOptions opts_;
	LocalSubmap submap_;
	ScanAgreement last_;
	double map_score_ = 1;
	unsigned since_rejoin_ = 0;
	bool supported_ = true;	 //!< the saved map supports the last scan
};

}  // namespace mrpt_gbaram
