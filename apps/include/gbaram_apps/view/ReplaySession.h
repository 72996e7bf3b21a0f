/* gbaram_apps — gbaram-view's replay: a configured SlamApp's builder fed one
 * scan at a time from the same scan source, with the same rawlog_offset and
 * scan limit as gbaram-slam's loop, so the trajectory is the same as
 * gbaram-slam's for the same config and seed. Keeps what the view shows
 * about the last scan (outcome, time, endpoints). */
#pragma once

#include <gbaram_apps/io/ScanSource.h>
#include <gbaram_apps/run/SlamApp.h>
#include <gbaram_apps/view/ViewSource.h>

#include <memory>
#include <string>

namespace gbaram_apps
{
class ReplaySession : public ViewSource
{
   public:
	/** `app` has been initialize()d (not run) and outlives this. Opens the
	 * scan source (throws std::runtime_error naming the file). */
	explicit ReplaySession(SlamApp& app);

	bool canStep() const override { return !ended_; }
	/** Feeds the next scan to the builder. False at the end of the log, at
	 * the scan limit, or when the map would outgrow [GBARAM]
	 * memory_limit_mb (stopReason() says so). */
	bool step() override;
	/** The builder reset as setParams leaves it and the log reopened. */
	bool rewind() override;
	std::size_t position() const override { return ms_.size(); }
	ViewFrame frame() const override;
	bool click(double, double, double) override { return false; }
	std::string title() const override;

	const mrpt_gbaram::CMetricMapBuilderGBARAM& builder() const { return builder_; }
	/** Why the replay stopped early ("" otherwise). */
	const std::string& stopReason() const { return stopped_; }
	/** The per-scan times [ms]. */
	const std::vector<double>& scanTimes() const { return ms_; }

   private:
	std::vector<std::string> panelLines() const;

	SlamApp& app_;
	mrpt_gbaram::CMetricMapBuilderGBARAM& builder_;
	std::unique_ptr<ScanSource> source_;
	std::size_t read_ = 0;
	bool ended_ = false;
	std::string stopped_;
	std::vector<double> ms_;
	double t_ = 0;
	mrpt_gbaram::ScanOutcome last_;
	std::vector<mrpt::math::TPoint2D> endpoints_;
	std::size_t grid_version_ = 0;
	std::size_t loops_seen_ = 0;
	long last_loop_scan_ = -1;
};

/** The endpoints of the valid beams of `scan` taken at robot pose `pose`. */
std::vector<mrpt::math::TPoint2D> scanEndpoints(
	const mrpt::obs::CObservation2DRangeScan& scan, const mrpt::math::TPose2D& pose);

}  // namespace gbaram_apps
