/* mrpt_gbaram — degenerate geometry. See Degeneracy.h. */
#include <mrpt_gbaram/metric/Degeneracy.h>

#include <algorithm>
#include <cmath>

namespace mrpt_gbaram
{
Degeneracy measureDegeneracy(
	const GridMapper& map, const ScanBeams& beams, const mrpt::math::TPose2D& p, double h,
	double threshold)
{
	Degeneracy d;
	if (threshold <= 0 || beams.empty() || !(h > 0)) return d;
	const auto f = [&](double dx, double dy) {
		return map.fitness(beams, {p.x + dx, p.y + dy, p.phi});
	};
	const double f0 = f(0, 0);
	// The negated Hessian [a b; b c]: positive definite at a sharp peak.
	const double a = -(f(h, 0) + f(-h, 0) - 2 * f0) / (h * h);
	const double c = -(f(0, h) + f(0, -h) - 2 * f0) / (h * h);
	const double b = -(f(h, h) + f(-h, -h) - f(h, -h) - f(-h, h)) / (4 * h * h);
	const double tr = a + c, disc = std::sqrt(std::max(0.0, 0.25 * (a - c) * (a - c) + b * b));
	const double l1 = 0.5 * tr + disc, l2 = 0.5 * tr - disc;
	if (!(l1 > 0)) return d;
	d.ratio = std::max(0.0, l2) / l1;
	// The larger eigenvalue's direction is at 0.5 atan2(2b, a - c); the flat
	// one is perpendicular to it.
	const double th = 0.5 * std::atan2(2 * b, a - c);
	d.axis_x = -std::sin(th);
	d.axis_y = std::cos(th);
	d.degenerate = d.ratio < threshold;
	return d;
}

mrpt::math::TPose2D keepConstrained(
	const mrpt::math::TPose2D& m, const mrpt::math::TPose2D& pred, const Degeneracy& d)
{
	if (!d.degenerate) return m;
	const double along = (m.x - pred.x) * d.axis_x + (m.y - pred.y) * d.axis_y;
	return {m.x - along * d.axis_x, m.y - along * d.axis_y, m.phi};
}

}  // namespace mrpt_gbaram
