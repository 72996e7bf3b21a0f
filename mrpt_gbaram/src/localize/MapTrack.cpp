/* mrpt_gbaram — tracking on a saved map and beyond its edge. See MapTrack.h. */
#include <mrpt_gbaram/localize/MapTrack.h>

namespace mrpt_gbaram
{
namespace
{
/** Off the map, the saved map is tried again every this many scans. */
constexpr unsigned kRejoinEvery = 5;
}  // namespace

void MapTrack::setOptions(
	const TLocalizationOptions& o, const TGridOptions& grid, double lin, double ang)
{
	opts_ = o;
	submap_.setOptions(grid, o.submap_scans, lin, ang);
	reset();
}

void MapTrack::reset()
{
	submap_.clear();
	last_ = ScanAgreement();
	map_score_ = 1;
	since_rejoin_ = 0;
	supported_ = true;
}

bool MapTrack::offMap() const
{
	return opts_.offmap_tracking && !supported_ && !submap_.empty();
}

const GridMapper& MapTrack::reference(const GridMapper& map) const
{
	return offMap() ? submap_.grid() : map;
}

bool MapTrack::badScan(
	const GridMapper& map, const ScanBeams& beams, const mrpt::math::TPose2D& pose, double score)
{
	last_ = scanAgreement(map.grid(), beams, pose, opts_.agreement_margin, kAgreementBeams);
	// The saved map's own score of the scan (the match's, if it was on it).
	map_score_ = offMap() && !beams.empty()
		? map.fitness(beams, pose) / static_cast<double>(beams.size())
		: score;
	supported_ = map_score_ >= opts_.map_support;
	if (score < opts_.lost_score) return true;
	if (opts_.lost_contradiction >= 1) return false;
	return last_.coverage() >= opts_.min_coverage &&
		last_.contradiction() > opts_.lost_contradiction;
}

bool MapTrack::rejoinDue(bool bad)
{
	if (!offMap() || last_.coverage() < opts_.min_coverage) return false;
	if (++since_rejoin_ < kRejoinEvery && !bad) return false;
	since_rejoin_ = 0;
	return true;
}

void MapTrack::insert(
	const mrpt::obs::CObservation2DRangeScan& scan, const ScanBeams& beams,
	const mrpt::math::TPose2D& pose)
{
	if (opts_.offmap_tracking) submap_.insert(scan, beams, pose);
}

}  // namespace mrpt_gbaram
