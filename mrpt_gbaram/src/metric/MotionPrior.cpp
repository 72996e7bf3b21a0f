#include <mrpt/poses/CPose2D.h>
#include <mrpt_gbaram/metric/MotionPrior.h>

#include <algorithm>
#include <cmath>

namespace mrpt_gbaram
{
void MotionPrior::reset()
{
	n_ = 0;
	steps_n_ = 0;
	has_vel_ = false;
	last_odo_.reset();
}

mrpt::math::TPose2D MotionPrior::predict(
	double t, const std::optional<mrpt::poses::CPose2D>& odo) const
{
	using mrpt::poses::CPose2D;
	if (n_ == 0) return {0, 0, 0};
	if (usesOdometry(odo))
	{
		const CPose2D inc = *odo - *last_odo_;	// odo_last^-1 (+) odo_now
		return (CPose2D(last_) + inc).asTPose();
	}
	if (!has_vel_) return last_;
	// Constant velocity: last (+) velocity * dt, dt capped after gaps.
	const double k = damping_ * std::clamp(t - t_last_, 0.0, max_dt_);
	const CPose2D step(k * vel_[0], k * vel_[1], k * vel_[2]);
	return (CPose2D(last_) + step).asTPose();
}

void MotionPrior::update(
	double t, const mrpt::math::TPose2D& pose, const std::optional<mrpt::poses::CPose2D>& odo)
{
	last_ = pose;
	t_last_ = t;
	if (n_ == 0)
	{
		ref_ = pose;
		t_ref_ = t;
	}
	else if (t - t_ref_ >= kMinDt)
	{
		const mrpt::poses::CPose2D inc = mrpt::poses::CPose2D(pose) - mrpt::poses::CPose2D(ref_);
		const double dt = t - t_ref_;
		vel_[0] = inc.x() / dt;
		vel_[1] = inc.y() / dt;
		vel_[2] = inc.phi() / dt;
		const double v = std::hypot(vel_[0], vel_[1]);
		if (v > max_speed_)
		{
			vel_[0] *= max_speed_ / v;
			vel_[1] *= max_speed_ / v;
		}
		vel_[2] = std::clamp(vel_[2], -max_turn_rate_, max_turn_rate_);
		if (median_steps_ > 1) medianOfSteps();
		has_vel_ = true;
		ref_ = pose;
		t_ref_ = t;
	}
	n_ = 1;
	if (odo) last_odo_ = odo;
}

void MotionPrior::medianOfSteps()
{
	const unsigned n = median_steps_;
	for (unsigned k = n - 1; k > 0; k--)
	{
		steps_[k][0] = steps_[k - 1][0];
		steps_[k][1] = steps_[k - 1][1];
	}
	steps_[0][0] = vel_[0];
	steps_[0][1] = vel_[1];
	if (steps_n_ < n) steps_n_++;
	if (steps_n_ < n) return;
	for (int j = 0; j < 2; j++)
	{
		// Insertion sort: n <= 9 (std::sort on a small array trips GCC's
		// -Warray-bounds).
		double v[kMaxMedianSteps];
		for (unsigned k = 0; k < n; k++)
		{
			unsigned i = k;
			for (; i > 0 && v[i - 1] > steps_[k][j]; i--) v[i] = v[i - 1];
			v[i] = steps_[k][j];
		}
		vel_[j] = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
	}
}

void MotionPrior::relocate(const mrpt::math::TPose2D& from, const mrpt::math::TPose2D& to)
{
	using mrpt::poses::CPose2D;
	const CPose2D T = CPose2D(to) + (-CPose2D(from));
	last_ = (T + CPose2D(last_)).asTPose();
	ref_ = (T + CPose2D(ref_)).asTPose();
}

}  // namespace mrpt_gbaram
