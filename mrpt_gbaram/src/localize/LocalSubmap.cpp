/* mrpt_gbaram — the local submap beyond a saved map's edge. See LocalSubmap.h. */
#include <mrpt/math/wrap2pi.h>
#include <mrpt_gbaram/localize/LocalSubmap.h>

#include <cmath>
#include <stdexcept>

namespace mrpt_gbaram
{
namespace
{
/** Half the side of a fresh grid [m]; MRPT grows it when a scan reaches
 * further. */
constexpr float kHalfSide = 10.0f;
}  // namespace

void LocalSubmap::setOptions(const TGridOptions& grid, unsigned span, double lin, double ang)
{
	if (span < 2) throw std::invalid_argument("LocalSubmap: span must be at least 2");
	opts_ = grid;
	span_ = span;
	lin_ = lin;
	ang_ = ang;
	for (auto& g : grids_) g.setOptions(opts_);
	clear();
}

void LocalSubmap::clear()
{
	for (auto& q : queue_) q.clear();
	fresh_ = {};
	count_ = {0, 0};
	active_ = 0;
	last_.reset();
}

void LocalSubmap::restart(std::size_t k, const mrpt::math::TPose2D& pose)
{
	fresh_[k] = pose;
	queue_[k].clear();
	count_[k] = 0;
}

const GridMapper& LocalSubmap::grid() const
{
	const std::size_t k = active_;
	if (fresh_[k])
	{
		const float x = static_cast<float>(fresh_[k]->x), y = static_cast<float>(fresh_[k]->y);
		grids_[k].resetEmpty(x - kHalfSide, x + kHalfSide, y - kHalfSide, y + kHalfSide);
		fresh_[k].reset();
	}
	for (const auto& q : queue_[k]) grids_[k].insert(q.scan, q.beams, q.pose);
	queue_[k].clear();
	return grids_[k];
}

bool LocalSubmap::insert(
	const mrpt::obs::CObservation2DRangeScan& scan, const ScanBeams& beams,
	const mrpt::math::TPose2D& pose)
{
	if (last_ && std::hypot(pose.x - last_->x, pose.y - last_->y) < lin_ &&
		std::abs(mrpt::math::wrapToPi(pose.phi - last_->phi)) < ang_)
		return false;
	last_ = pose;
	const std::size_t other = 1 - active_;
	if (count_[active_] == 0) restart(active_, pose);
	// The younger grid runs from half a span on.
	const bool both = count_[active_] >= span_ / 2;
	if (both && count_[other] == 0) restart(other, pose);
	queue_[active_].push_back({scan, beams, pose});
	count_[active_]++;
	if (both)
	{
		queue_[other].push_back({scan, beams, pose});
		count_[other]++;
	}
	if (count_[active_] >= span_)
	{
		// The younger one takes over; the older one starts afresh.
		count_[active_] = 0;
		active_ = other;
	}
	return true;
}

}  // namespace mrpt_gbaram
