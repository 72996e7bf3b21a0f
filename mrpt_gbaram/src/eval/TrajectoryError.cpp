/* mrpt_gbaram — absolute trajectory error. See TrajectoryError.h. */
#include <mrpt_gbaram/eval/PoseHelpers.h>
#include <mrpt_gbaram/eval/TrajectoryError.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

namespace mrpt_gbaram
{
using mrpt::math::TPose2D;

Trajectory alignTrajectory(const Trajectory& traj, const TPose2D& alignment)
{
	Trajectory out;
	out.reserve(traj.size());
	for (const TimedPose2D& p : traj) out.push_back({p.t, composePose(alignment, p.pose)});
	return out;
}

ATEReport absoluteTrajectoryError(const Trajectory& est, const Trajectory& gt, double maxTimeGap)
{
	if (!(maxTimeGap >= 0))
		throw std::invalid_argument("absoluteTrajectoryError: maxTimeGap must be >= 0");
	requireSortedByTime(gt, "absoluteTrajectoryError (gt)");

	ATEReport r;
	// Matched pairs (estimate pose, ground-truth pose).
	std::vector<std::pair<const TPose2D*, const TPose2D*>> pairs;
	for (const TimedPose2D& e : est)
	{
		const auto j = nearestInTime(gt, e.t, maxTimeGap);
		if (j)
			pairs.emplace_back(&e.pose, &gt[*j].pose);
		else
			++r.missing;
	}
	r.matched = pairs.size();
	if (pairs.empty()) return r;

	// Centroids.
	const double n = static_cast<double>(pairs.size());
	double ex = 0, ey = 0, gx = 0, gy = 0;
	for (const auto& [e, g] : pairs)
	{
		ex += e->x, ey += e->y, gx += g->x, gy += g->y;
	}
	ex /= n, ey /= n, gx /= n, gy /= n;

	// Cross-covariance of the centred point sets: the rotation maximising
	// Σ g'·(R e') has θ = atan2(Σ e'×g', Σ e'·g').
	double sdot = 0, scross = 0;
	for (const auto& [e, g] : pairs)
	{
		const double ax = e->x - ex, ay = e->y - ey;
		const double bx = g->x - gx, by = g->y - gy;
		sdot += ax * bx + ay * by;
		scross += ax * by - ay * bx;
	}
	const double th = std::atan2(scross, sdot);	 // 0 when all points coincide
	const double c = std::cos(th), s = std::sin(th);
	r.alignment = TPose2D(gx - (c * ex - s * ey), gy - (s * ex + c * ey), th);

	double sumSq = 0, sum = 0;
	for (const auto& [e, g] : pairs)
	{
		const TPose2D a = composePose(r.alignment, *e);
		const double d = std::hypot(a.x - g->x, a.y - g->y);
		sumSq += d * d;
		sum += d;
		r.max_m = std::max(r.max_m, d);
	}
	r.rmse_m = std::sqrt(sumSq / n);
	r.mean_m = sum / n;
	return r;
}

}  // namespace mrpt_gbaram
