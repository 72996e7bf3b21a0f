/* gbaram_apps — the [LIVE] section of gbaram-slam-live: saving, backlog,
 * reconnection and display options (MRPT CLoadableOptions). */
#pragma once

#include <gbaram_apps/live/ScanQueue.h>
#include <mrpt/config/CLoadableOptions.h>

#include <cstddef>

namespace gbaram_apps
{
/** gbaram-slam-live's [GBARAM] relocalize_after_gap_s when its INI does
 * not set it [s] (the library's default is 0, off). */
constexpr double kLiveGapRelocalizeS = 1.0;

struct TLiveOptions : public mrpt::config::CLoadableOptions
{
	double save_period_s = 10.0;  //!< rewrite the hybrid map folder every N s (0: only at the end)
	BacklogPolicy backlog_policy = BacklogPolicy::ProcessAll;
	std::size_t queue_max = 2400;  //!< scans waiting at most (memory bound / drop_oldest depth)
	double no_scan_timeout_s = 1.0;	 //!< report the link down and re-create the driver after this
	double reconnect_backoff_min_s = 0.5;  //!< first wait between re-creation attempts
	double reconnect_backoff_max_s = 8.0;  //!< longest wait (doubling from the min)
	double status_period_s = 1.0;  //!< status line period (0: none)
	double rawlog_sync_period_s = 1.0;	//!< fdatasync session.rawlog at most this often
	double stop_timeout_s = 3.0;  //!< on stop, wait this long for the driver to return
	double view_period_s = 0.5;	 //!< --view refresh period

	/** Throws std::invalid_argument "[LIVE] key: what" on bad values. */
	void loadFromConfigFile(const mrpt::config::CConfigFileBase& c, const std::string& s) override;
	void saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const override;
	void dumpToTextStream(std::ostream& out) const override;
};

}  // namespace gbaram_apps
