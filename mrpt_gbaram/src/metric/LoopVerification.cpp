/* mrpt_gbaram — loop match verification (LoopVerification.h). */
#include "LoopVerification.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrpt_gbaram::detail
{
SubmapCoverage::SubmapCoverage(
	const std::vector<Keyframe>& kfs, std::size_t j0, std::size_t j1, double resolution)
	: res_(resolution)
{
	double xmin = std::numeric_limits<double>::max(), ymin = xmin, xmax = -xmin, ymax = -xmin;
	auto grow = [&](double x, double y) {
		xmin = std::min(xmin, x), xmax = std::max(xmax, x);
		ymin = std::min(ymin, y), ymax = std::max(ymax, y);
	};
	for (std::size_t i = j0; i <= j1 && i < kfs.size(); i++)
	{
		const auto& p = kfs[i].pose;
		const double c = std::cos(p.phi), s = std::sin(p.phi);
		grow(p.x, p.y);
		for (std::size_t k = 0; k < kfs[i].beams.size(); k++)
		{
			px_.push_back(static_cast<float>(p.x + c * kfs[i].beams.x[k] - s * kfs[i].beams.y[k]));
			py_.push_back(static_cast<float>(p.y + s * kfs[i].beams.x[k] + c * kfs[i].beams.y[k]));
			grow(px_.back(), py_.back());
		}
	}
	if (xmin > xmax) return;
	x0_ = xmin - 2 * res_;
	y0_ = ymin - 2 * res_;
	sx_ = static_cast<int>(std::ceil((xmax - x0_) / res_)) + 3;
	sy_ = static_cast<int>(std::ceil((ymax - y0_) / res_)) + 3;
	cells_.assign(static_cast<std::size_t>(sx_) * static_cast<std::size_t>(sy_), 0);
	std::size_t e = 0;
	for (std::size_t i = j0; i <= j1 && i < kfs.size(); i++)
	{
		const auto& p = kfs[i].pose;
		const auto& b = kfs[i].beams;
		const double c = std::cos(p.phi), s = std::sin(p.phi);
		const double ox = p.x + c * b.sensor_x - s * b.sensor_y;
		const double oy = p.y + s * b.sensor_x + c * b.sensor_y;
		for (std::size_t k = 0; k < b.size(); k++, e++)
		{
			const double dx = px_[e] - ox, dy = py_[e] - oy;
			const int n = static_cast<int>(std::hypot(dx, dy) / res_) + 1;
			for (int t = 0; t <= n; t++) mark(ox + dx * t / n, oy + dy * t / n);
			for (int ddx = -1; ddx <= 1; ddx++)
				for (int ddy = -1; ddy <= 1; ddy++) mark(px_[e] + ddx * res_, py_[e] + ddy * res_);
		}
	}
}

void SubmapCoverage::mark(double x, double y)
{
	const int cx = static_cast<int>(std::floor((x - x0_) / res_));
	const int cy = static_cast<int>(std::floor((y - y0_) / res_));
	if (cx < 0 || cy < 0 || cx >= sx_ || cy >= sy_) return;
	cells_[static_cast<std::size_t>(cx + cy * sx_)] = 1;
}

bool SubmapCoverage::covers(double x, double y) const
{
	const int cx = static_cast<int>(std::floor((x - x0_) / res_));
	const int cy = static_cast<int>(std::floor((y - y0_) / res_));
	if (cx < 0 || cy < 0 || cx >= sx_ || cy >= sy_) return false;
	return cells_[static_cast<std::size_t>(cx + cy * sx_)] != 0;
}

double SubmapCoverage::extent(double ux, double uy) const
{
	if (px_.empty()) return 0;
	double lo = std::numeric_limits<double>::max(), hi = -lo;
	for (std::size_t i = 0; i < px_.size(); i++)
	{
		const double d = px_[i] * ux + py_[i] * uy;
		lo = std::min(lo, d), hi = std::max(hi, d);
	}
	return hi - lo;
}

CoveredScore coveredScore(
	const MatchField& f, const SubmapCoverage& cov, const ScanBeams& b,
	const mrpt::math::TPose2D& p)
{
	CoveredScore out;
	const double c = std::cos(p.phi), s = std::sin(p.phi);
	const double res = f.resolution();
	double sum = 0;
	for (std::size_t i = 0; i < b.size(); i++)
	{
		const double x = p.x + c * b.x[i] - s * b.y[i], y = p.y + s * b.x[i] + c * b.y[i];
		if (!cov.covers(x, y)) continue;
		out.covered++;
		if (res > 0)
			sum += f.at(
				static_cast<int>(std::floor((x - f.xMin()) / res)),
				static_cast<int>(std::floor((y - f.yMin()) / res)));
	}
	if (out.covered > 0) out.mean = sum / static_cast<double>(out.covered);
	return out;
}

TranslationAxes translationAxes(
	const MatchField& f, const SubmapCoverage& cov, const ScanBeams& b,
	const mrpt::math::TPose2D& p)
{
	const double c = std::cos(p.phi), s = std::sin(p.phi);
	double a = 0, bb = 0, d = 0;  // [a bb; bb d] = sum g g^T
	for (std::size_t i = 0; i < b.size(); i++)
	{
		const double x = p.x + c * b.x[i] - s * b.y[i], y = p.y + s * b.x[i] + c * b.y[i];
		if (!cov.covers(x, y)) continue;
		double gx = 0, gy = 0;
		f.bilinear(x, y, gx, gy);
		a += gx * gx, bb += gx * gy, d += gy * gy;
	}
	// The larger eigenvalue's direction is at 0.5 atan2(2 bb, a - d).
	const double th = 0.5 * std::atan2(2 * bb, a - d);
	TranslationAxes ax;
	ax.firm_x = std::cos(th), ax.firm_y = std::sin(th);
	ax.flat_x = -std::sin(th), ax.flat_y = std::cos(th);
	return ax;
}

double bestSlidScore(
	const MatchField& f, const SubmapCoverage& cov, const ScanBeams& b,
	const mrpt::math::TPose2D& p, double ux, double uy, double min_offset, double max_offset,
	std::size_t min_covered)
{
	constexpr double kStep = 0.1, kSide = 0.05, kTurn = 0.5 * M_PI / 180;
	double best = 0;
	for (double d = min_offset; d <= max_offset + 1e-9; d += kStep)
		for (const double sign : {-1.0, 1.0})
			for (int side = -2; side <= 2; side++)
				for (int turn = -1; turn <= 1; turn++)
				{
					const mrpt::math::TPose2D q{
						p.x + sign * d * ux - side * kSide * uy,
						p.y + sign * d * uy + side * kSide * ux, p.phi + turn * kTurn};
					const auto sc = coveredScore(f, cov, b, q);
					if (sc.covered >= min_covered) best = std::max(best, sc.mean);
				}
	return best;
}

}  // namespace mrpt_gbaram::detail
