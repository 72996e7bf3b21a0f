/* mrpt_gbaram — how far the odometry is trusted. See OdometryGate.h. */
#include <mrpt/math/wrap2pi.h>
#include <mrpt_gbaram/metric/OdometryGate.h>

#include <algorithm>
#include <cmath>

namespace mrpt_gbaram
{
namespace
{
/** Weight of the newest scan in the running disagreement: about the last
 * five scans count. */
constexpr double kNewest = 0.2;
}  // namespace

void OdometryGate::reset()
{
	ewma_ = 0;
	trust_ = 1.0;
	rejected_ = distrusted_ = 0;
}

bool OdometryGate::accept(const mrpt::poses::CPose2D& inc, double dt)
{
	// Scans a few ms apart: allow what the robot drives in 50 ms.
	const double t = std::max(dt, 0.05);
	const bool ok = std::hypot(inc.x(), inc.y()) <= max_speed_ * t &&
		std::abs(mrpt::math::wrapToPi(inc.phi())) <= max_turn_rate_ * t;
	if (!ok) rejected_++;
	return ok;
}

void OdometryGate::observe(
	const mrpt::math::TPose2D& m, const mrpt::math::TPose2D& pred, const Degeneracy& d)
{
	if (trust_ < 1.0) distrusted_++;
	double dx = m.x - pred.x, dy = m.y - pred.y;
	if (d.degenerate)
	{
		const double along = dx * d.axis_x + dy * d.axis_y;
		dx -= along * d.axis_x;
		dy -= along * d.axis_y;
	}
	const double dphi = mrpt::math::wrapToPi(m.phi - pred.phi);
	const double q = (dx * dx + dy * dy) / (gate_xy_ * gate_xy_) +
		dphi * dphi / (gate_phi_ * gate_phi_);
	ewma_ = (1 - kNewest) * ewma_ + kNewest * q;
	// Full trust while the disagreement stays within the gate; beyond it,
	// the weight falls as 1 / disagreement^2.
	trust_ = ewma_ <= 1.0 ? 1.0 : 1.0 / ewma_;
}

}  // namespace mrpt_gbaram
