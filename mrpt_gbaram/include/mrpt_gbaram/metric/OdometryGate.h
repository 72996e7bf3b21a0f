/* mrpt_gbaram — odometry as a prior, never a liability: how far the
 * odometry increment is trusted. An increment no robot could drive (a jump)
 * is refused; otherwise the prior's weight follows how well the odometry
 * predictions agreed with the matches lately, so that a slip or a time
 * offset cannot pull the pose off what the laser sees. */
#pragma once

#include <mrpt/math/TPose2D.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt_gbaram/metric/Degeneracy.h>

#include <cstddef>

namespace mrpt_gbaram
{
class OdometryGate
{
   public:
	/** gate_xy [m] and gate_phi [rad]: the disagreement (match - odometry
	 * prediction) per scan at which the trust starts to drop; max_speed
	 * [m/s] and max_turn_rate [rad/s]: faster increments are jumps. */
	void configure(double gate_xy, double gate_phi, double max_speed, double max_turn_rate)
	{
		gate_xy_ = gate_xy;
		gate_phi_ = gate_phi;
		max_speed_ = max_speed;
		max_turn_rate_ = max_turn_rate;
	}
	void reset();

	/** Whether the odometry increment `inc` over dt [s] is one a robot can
	 * drive; counts the refused ones. */
	bool accept(const mrpt::poses::CPose2D& inc, double dt);

	/** Scale in (0, 1] of the odometry prior's weights: 1 while the odometry
	 * agrees with the matches, less after it disagreed. */
	double trust() const { return trust_; }

	/** After a match: `matched` against the odometry's `predicted`, across
	 * the flat axis only when the scan is degenerate (along it, the match
	 * measures nothing). */
	void observe(
		const mrpt::math::TPose2D& matched, const mrpt::math::TPose2D& predicted,
		const Degeneracy& d);

	std::size_t rejected() const { return rejected_; }	//!< increments refused (jumps)
	std::size_t distrusted() const { return distrusted_; }	//!< scans matched with trust < 1

   private:
	double gate_xy_ = 0.05, gate_phi_ = 0.035, max_speed_ = 3.0, max_turn_rate_ = 4.2;
	double ewma_ = 0;  //!< recent normalized squared disagreement
	double trust_ = 1.0;
	std::size_t rejected_ = 0, distrusted_ = 0;
};

}  // namespace mrpt_gbaram
