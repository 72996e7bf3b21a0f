/* mrpt_gbaram — where a builder stands with localization on a known map
 * (CMetricMapBuilderGBARAM::localizationStatus()). */
#pragma once

#include <cstddef>
#include <optional>

namespace mrpt_gbaram
{
struct LocalizationStatus
{
	bool localized = true;	//!< the builder has a pose (false: searching)
	bool frozen = false;  //!< localization only: the map does not change
	/** Fixes found by the global search (the first one included). */
	std::size_t relocalizations = 0;
	/** Times the track was lost (match score below [LOCALIZATION]
	 * lost_score for lost_scans scans) and the global search restarted. */
	std::size_t lost_episodes = 0;
	std::size_t searches = 0;  //!< global searches run
	/** Scans seen while not localized (they have no pose). */
	std::size_t unposed_scans = 0;
	/** Localized scans matched against the local submap of the last scans
	 * because the saved map did not support them (off the map's edge). */
	std::size_t offmap_scans = 0;
	std::optional<double> first_scan_t;	 //!< time of the first scan after loadMap()
	std::optional<double> first_fix_t;	//!< time of the first fix after loadMap()
};

}  // namespace mrpt_gbaram
