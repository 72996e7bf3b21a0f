/* mrpt_gbaram — where the SSGA starts looking: the predicted pose.
 * Constant velocity by default (the paper's claim is odometry-free); the
 * odometry increment only when odometry is present AND enabled. */
#pragma once

#include <mrpt/math/TPose2D.h>
#include <mrpt/poses/CPose2D.h>

#include <optional>

namespace mrpt_gbaram
{
class MotionPrior
{
   public:
	/** damping in [0, 1] scales the constant-velocity step; max_dt [s] caps
	 * the extrapolation after a gap in the data. */
	MotionPrior(bool use_odometry = false, double damping = 1.0, double max_dt = 1.0)
		: use_odo_(use_odometry), damping_(damping), max_dt_(max_dt)
	{
	}
	void configure(bool use_odometry, double damping, double max_dt)
	{
		use_odo_ = use_odometry;
		damping_ = damping;
		max_dt_ = max_dt;
	}
	void reset();

	/** Predicted pose at time t. `odo` is the odometry pose at t if known. */
	mrpt::math::TPose2D predict(
		double t, const std::optional<mrpt::poses::CPose2D>& odo) const;
	/** Records the estimated pose at t (and the odometry reading then). */
	void update(
		double t, const mrpt::math::TPose2D& pose,
		const std::optional<mrpt::poses::CPose2D>& odo);

	bool hasPose() const { return n_ > 0; }
	const mrpt::math::TPose2D& lastPose() const { return last_; }
	/** Whether the last prediction used odometry. */
	bool usesOdometry(const std::optional<mrpt::poses::CPose2D>& odo) const
	{
		return use_odo_ && odo && last_odo_;
	}

   private:
	bool use_odo_;
	double damping_, max_dt_;
	int n_ = 0;
	double t_last_ = 0, t_prev_ = 0;
	mrpt::math::TPose2D last_, prev_;
	std::optional<mrpt::poses::CPose2D> last_odo_;
};

}  // namespace mrpt_gbaram
