/* mrpt_gbaram — pose algebra and time look-ups. See PoseHelpers.h. */
#include <mrpt_gbaram/eval/PoseHelpers.h>

#include <mrpt/math/wrap2pi.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mrpt_gbaram
{
using mrpt::math::TPose2D;

// Pose algebra written out explicitly (rather than TPose2D's operator-) so the
// convention is visible here.
TPose2D composePose(const TPose2D& a, const TPose2D& b)
{
	const double c = std::cos(a.phi), s = std::sin(a.phi);
	return TPose2D(
		a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, mrpt::math::wrapToPi(a.phi + b.phi));
}

TPose2D relativePose(const TPose2D& a, const TPose2D& b)
{
	const double c = std::cos(a.phi), s = std::sin(a.phi);
	const double dx = b.x - a.x, dy = b.y - a.y;
	return TPose2D(c * dx + s * dy, -s * dx + c * dy, mrpt::math::wrapToPi(b.phi - a.phi));
}

void requireSortedByTime(const Trajectory& traj, const char* what)
{
	for (std::size_t i = 1; i < traj.size(); ++i)
		if (!(traj[i - 1].t <= traj[i].t))
			throw std::invalid_argument(
				std::string(what) + ": trajectory not sorted by time at index " +
				std::to_string(i));
}

std::optional<std::size_t> nearestInTime(const Trajectory& traj, double t, double maxTimeGap)
{
	if (traj.empty()) return std::nullopt;
	// First pose with time >= t; the nearest is it or the one before it.
	const auto it = std::lower_bound(
		traj.begin(), traj.end(), t, [](const TimedPose2D& p, double v) { return p.t < v; });
	std::size_t best;
	if (it == traj.end())
		best = traj.size() - 1;
	else if (it == traj.begin())
		best = 0;
	else
	{
		const auto hi = static_cast<std::size_t>(it - traj.begin());
		best = (t - traj[hi - 1].t <= traj[hi].t - t) ? hi - 1 : hi;
	}
	if (!(std::abs(traj[best].t - t) <= maxTimeGap)) return std::nullopt;
	return best;
}

}  // namespace mrpt_gbaram
