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
	MotionPrior() = default;
	/** Most steps median_steps may name. */
	static constexpr unsigned kMaxMedianSteps = 9;

	/** max_speed [m/s] and max_turn_rate [rad/s] cap the velocity estimate:
	 * one bad match must not throw the next prediction metres away. The
	 * translation velocity is the median (per axis, robot frame) of the
	 * last `median_steps` measured steps' ([GBARAM]
	 * cv_velocity_median_steps; 1: the last step's), so a single slid
	 * match is not extrapolated; the turn rate is always the last step's,
	 * so a turn is predicted from its first step. median_steps is clamped
	 * to [1, kMaxMedianSteps]. */
	void configure(
		bool use_odometry, double damping, double max_dt, double max_speed, double max_turn_rate,
		unsigned median_steps = 1)
	{
		use_odo_ = use_odometry;
		damping_ = damping;
		max_dt_ = max_dt;
		max_speed_ = max_speed;
		max_turn_rate_ = max_turn_rate;
		median_steps_ = median_steps < 1	 ? 1
			: median_steps > kMaxMedianSteps ? kMaxMedianSteps
											 : median_steps;
	}
	void reset();

	/** Predicted pose at time t. `odo` is the odometry pose at t if known. */
	mrpt::math::TPose2D predict(double t, const std::optional<mrpt::poses::CPose2D>& odo) const;
	/** Records the estimated pose at t (and the odometry reading then). */
	void update(
		double t, const mrpt::math::TPose2D& pose, const std::optional<mrpt::poses::CPose2D>& odo);

	/** The map frame moved under the robot (loop closure): the last pose
	 * `from` is now `to`; the stored poses move rigidly with it. */
	void relocate(const mrpt::math::TPose2D& from, const mrpt::math::TPose2D& to);

	bool hasPose() const { return n_ > 0; }
	const mrpt::math::TPose2D& lastPose() const { return last_; }
	double lastTime() const { return t_last_; }
	/** The odometry reading at the last update, if any. */
	const std::optional<mrpt::poses::CPose2D>& lastOdometry() const { return last_odo_; }
	/** Whether the last prediction used odometry. */
	bool usesOdometry(const std::optional<mrpt::poses::CPose2D>& odo) const
	{
		return use_odo_ && odo && last_odo_;
	}

   private:
	/** Records the new step (vel_) and, once there are median_steps_ of
	 * them, replaces vel_'s translation by their median. */
	void medianOfSteps();

	bool use_odo_ = false;
	double damping_ = 1.0, max_dt_ = 1.0, max_speed_ = 2.0, max_turn_rate_ = M_PI;
	int n_ = 0;
	double t_last_ = 0;
	mrpt::math::TPose2D last_;
	/** Velocity: the increment per second in the robot frame, measured
	 * between poses at least kMinDt apart (logs repeat scans a few ms apart;
	 * a velocity from such a pair would be noise times a huge factor). */
	static constexpr double kMinDt = 0.05;
	double t_ref_ = 0;
	mrpt::math::TPose2D ref_;
	double vel_[3] = {0, 0, 0};
	bool has_vel_ = false;
	unsigned median_steps_ = 1;
	/** The last measured translation velocities (newest first). */
	double steps_[kMaxMedianSteps][2] = {};
	unsigned steps_n_ = 0;
	std::optional<mrpt::poses::CPose2D> last_odo_;
};

}  // namespace mrpt_gbaram
