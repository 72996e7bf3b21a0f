/* mrpt_gbaram — the builder after a gap in the scans: mapping paused until
 * the robot is found again on the map built so far (GapRelocalizer.h). See
 * CMetricMapBuilderGBARAM.h. */
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>

#include <algorithm>

namespace mrpt_gbaram
{
using mrpt::math::TPose2D;
using mrpt::poses::CPose2D;

std::optional<ScanOutcome> CMetricMapBuilderGBARAM::afterGap(
	const mrpt::obs::CObservation2DRangeScan& scan, const ScanBeams& beams, double t,
	const std::optional<mrpt::poses::CPose2D>& odometry)
{
	const std::optional<double> before = last_scan_t_;
	last_scan_t_ = t;
	if (!gap_.active())
	{
		const double limit = params_.builder.relocalize_after_gap_s;
		if (limit <= 0 || !before || t - *before <= limit || loc_.frozen || !loc_.localized ||
			!prior_.hasPose())
			return std::nullopt;
		startGapSearch(t, t - *before);
	}
	ScanOutcome out;
	if (beams.size() < params_.builder.min_valid_beams)
	{
		skipped_++;
		gap_.skipped();
		return out;
	}
	const bool near = gap_.local();
	const auto step = gap_.step(mapper_, matcher_, places_, scan, beams, t, rng_);
	loc_.searches += step.searched ? 1 : 0;
	if (!step.fix) return out;
	// Found: the scan goes the usual way, matched around the fix.
	pose_ = *step.fix;
	loc_.localized = true;
	low_score_run_ = 0;
	prior_.reset();
	prior_.update(t, pose_, odometry);
	MRPT_LOG_INFO_FMT(
		"re-localized at t=%.3f, %.3f s after the gap (%s): (%.3f, %.3f, %.1f deg); mapping on", t,
		gap_.stats().time_to_fix_s.back(), near ? "near the last pose" : "whole map", pose_.x,
		pose_.y, mrpt::RAD2DEG(pose_.phi));
	return std::nullopt;
}

void CMetricMapBuilderGBARAM::startGapSearch(double t, double gap)
{
	const double radius = std::max(1.0, gap * params_.builder.cv_max_speed);
	MRPT_LOG_WARN_FMT(
		"%.3f s without scans before t=%.3f: mapping paused, re-localizing within %.1f m of the "
		"last pose, then on the whole map",
		gap, t, radius);
	// The robot's own speed over the last second, continued over the gap.
	std::size_t k = trajectory_.size();
	while (k > 0 && trajectory_.back().t - trajectory_[k - 1].t < 1.0) k--;
	TPose2D predicted = pose_;
	if (k > 0 && trajectory_.back().t > trajectory_[k - 1].t)
	{
		const auto& a = trajectory_[k - 1];
		const double f = gap / (trajectory_.back().t - a.t);
		const auto inc = (CPose2D(trajectory_.back().pose) - CPose2D(a.pose)).asTPose();
		predicted = (CPose2D(pose_) + CPose2D(f * inc.x, f * inc.y, f * inc.phi)).asTPose();
	}
	gap_.start(
		mapper_, pose_, predicted, radius, t, gap, trajectory_, scan_places_, places_.topology());
	loc_.localized = false;
}

}  // namespace mrpt_gbaram
