#include <mrpt/poses/CPose2D.h>
#include <mrpt_gbaram/MotionPrior.h>

#include <algorithm>

namespace mrpt_gbaram
{
void MotionPrior::reset()
{
	n_ = 0;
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
	if (n_ < 2) return last_;
	const double dtLast = t_last_ - t_prev_;
	if (!(dtLast > 1e-6)) return last_;
	const double dt = std::clamp(t - t_last_, 0.0, max_dt_);
	const double k = damping_ * dt / dtLast;
	const CPose2D inc = CPose2D(last_) - CPose2D(prev_);  // in prev's frame
	const CPose2D step(k * inc.x(), k * inc.y(), k * inc.phi());
	return (CPose2D(last_) + step).asTPose();
}

void MotionPrior::update(
	double t, const mrpt::math::TPose2D& pose,
	const std::optional<mrpt::poses::CPose2D>& odo)
{
	prev_ = last_;
	t_prev_ = t_last_;
	last_ = pose;
	t_last_ = t;
	n_ = std::min(n_ + 1, 2);
	if (odo) last_odo_ = odo;
}

}  // namespace mrpt_gbaram
