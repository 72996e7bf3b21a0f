/* mrpt_gbaram — the odometry's time offset. See OdometryTimeOffset.h. */
#include <mrpt/math/wrap2pi.h>
#include <mrpt_gbaram/metric/OdometryTimeOffset.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrpt_gbaram
{
namespace
{
constexpr double kWindow = 0.5;	 // headings compared over this span [s]
constexpr double kStep = 0.01;	// offset resolution [s]
constexpr std::size_t kMaxSamples = 4000;  // window starts used, at most

/** v at time x, linear between the samples (t sorted, x inside). */
double interp(const std::vector<double>& t, const std::vector<double>& v, double x)
{
	const auto it = std::lower_bound(t.begin(), t.end(), x);
	const std::size_t j = static_cast<std::size_t>(it - t.begin());
	if (j == 0) return v.front();
	if (j >= t.size()) return v.back();
	const double dt = t[j] - t[j - 1];
	return dt > 0 ? v[j - 1] + (v[j] - v[j - 1]) * (x - t[j - 1]) / dt : v[j];
}

/** Appends phi to an unwrapped series. */
void pushUnwrapped(std::vector<double>& s, double phi)
{
	s.push_back(s.empty() ? phi : s.back() + mrpt::math::wrapToPi(phi - s.back()));
}
}  // namespace

void OdometryTimeOffset::reset()
{
	t_.clear();
	scan_.clear();
	odo_.clear();
}

void OdometryTimeOffset::add(
	double t, double scanPhi, const std::optional<mrpt::poses::CPose2D>& odo)
{
	if (!odo || (!t_.empty() && t <= t_.back())) return;
	t_.push_back(t);
	pushUnwrapped(scan_, scanPhi);
	pushUnwrapped(odo_, odo->phi());
}

std::optional<double> OdometryTimeOffset::estimate() const
{
	if (t_.size() < 20) return std::nullopt;
	double turned = 0;
	for (std::size_t i = 1; i < scan_.size(); i++) turned += std::abs(scan_[i] - scan_[i - 1]);
	if (turned < 2 * M_PI) return std::nullopt;
	const std::size_t stride = std::max<std::size_t>(1, t_.size() / kMaxSamples);
	const double t0 = t_.front(), t1 = t_.back();
	const int k = static_cast<int>(std::floor(max_offset_ / kStep));
	double best = std::numeric_limits<double>::infinity(), bestTau = 0;
	for (int j = -k; j <= k; j++)
	{
		// Mean absolute difference of the turns over kWindow (absolute:
		// a loop closure's one jump must not decide it).
		const double tau = j * kStep;
		double sum = 0;
		std::size_t n = 0;
		for (std::size_t i = 0; i < t_.size(); i += stride)
		{
			const double a = t_[i];
			if (a + kWindow > t1 || a + tau < t0 || a + tau + kWindow > t1) continue;
			const double ds = interp(t_, scan_, a + kWindow) - scan_[i];
			const double dd = interp(t_, odo_, a + tau + kWindow) - interp(t_, odo_, a + tau);
			sum += std::abs(ds - dd);
			n++;
		}
		if (n < t_.size() / stride / 2) continue;
		const double cost = sum / static_cast<double>(n);
		// Ties (a robot that never turns quickly): the smaller offset.
		if (cost < best - 1e-12 ||
			(std::abs(cost - best) <= 1e-12 && std::abs(tau) < std::abs(bestTau)))
		{
			best = cost;
			bestTau = tau;
		}
	}
	if (!std::isfinite(best)) return std::nullopt;
	return bestTau;
}

}  // namespace mrpt_gbaram
