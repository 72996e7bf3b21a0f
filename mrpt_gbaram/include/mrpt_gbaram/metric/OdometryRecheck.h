/* mrpt_gbaram — odometry as a prior, never a liability (issue #10): a match
 * that the odometry prior holds is matched again without it when its score
 * falls below the recent level, or when the odometry predicts a pose far
 * from the constant-velocity prediction (which follows the laser); the
 * laser-only match is kept when it removes most of the held one's misfit.
 *
 * Why: odometry that is wrong by the same amount scan after scan (FR079's
 * reads forward for 6 s while the robot backs up, 0.2 m per scan off) pulls
 * a quadratic prior a few centimetres per scan. No single scan disagrees
 * much, but the pose walks off the map and the score sinks (0.98 to 0.67
 * there), while the laser alone still fits at 0.99. Along a bare corridor
 * the laser-only match fits no better than the held one, so the prior keeps
 * holding where it should. */
#pragma once

#include <cstddef>

namespace mrpt_gbaram
{
class OdometryRecheck
{
   public:
	/** drop: re-match when the score is this far below the recent level
	 * (0: never); share: see prefer(). Scores are fitness / beams, in
	 * [0, 1]. */
	void configure(double drop, double share, double gap)
	{
		drop_ = drop;
		share_ = share;
		gap_ = gap;
	}
	void reset()
	{
		level_ = -1;
		rechecks_ = taken_ = 0;
	}

	/** Whether a match held by odometry that scored `score` is re-matched:
	 * when the score is `drop` below the recent level, or when the odometry
	 * prediction is `gap` [m] or more from the constant-velocity one, which
	 * follows the laser (`odometry_gap`: that distance [m]). */
	bool needed(double score, double odometry_gap = 0) const
	{
		if (drop_ <= 0 || level_ < 0) return false;
		return score < level_ - drop_ || (gap_ > 0 && odometry_gap >= gap_);
	}

	/** After the re-match: whether the laser-only match (`laser_score`) wins
	 * over the odometry-held one (`held_score`): when it removes at least
	 * the share `share` of the held match's misfit (1 - held_score). Wrong
	 * odometry leaves misfit that the laser alone removes (FR079's reversing
	 * stretch: 81-97% of it); a laser match that is only less bad (another
	 * peak along a corridor, a stretch that changed; ACES: 8-30%) is no
	 * reason to leave the odometry. Counts both. */
	bool prefer(double laser_score, double held_score)
	{
		rechecks_++;
		const bool take = laser_score - held_score > share_ * (1.0 - held_score);
		if (take) taken_++;
		return take;
	}

	/** The score of the match kept for a scan: the recent level follows it
	 * (slowly: about the last 50 scans count, so that a score that sinks
	 * over a few seconds, as a pose walks off, stays below it). */
	void observe(double score) { level_ = level_ < 0 ? score : 0.98 * level_ + 0.02 * score; }

	std::size_t rechecks() const { return rechecks_; }	//!< laser-only re-matches run
	std::size_t taken() const { return taken_; }  //!< ... and kept

   private:
	double drop_ = 0, share_ = 0.5, gap_ = 0;
	double level_ = -1;	 //!< recent score level; < 0: none yet
	std::size_t rechecks_ = 0, taken_ = 0;
};

}  // namespace mrpt_gbaram
