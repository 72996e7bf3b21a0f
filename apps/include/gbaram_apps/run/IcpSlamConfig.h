/* gbaram_apps — MRPT icp-slam configurations read by gbaram-slam: every key
 * of an icp-slam INI is either honoured (mapped onto this plugin's options)
 * or named in one warning line at start-up.
 *
 * Honoured:
 *   [MappingApplication] rawlog_file, rawlog_offset, logOutput_dir (read by
 *     the apps), insertionLinDistance [m] and insertionAngDistance [deg]
 *     (into [GBARAM] insertion_lin_distance / insertion_ang_distance_deg;
 *     as in icp-slam, they win over those two, with a warning when both
 *     are given), occupancyGrid_count = 1, SAVE_3D_SCENE = 1 (map.3Dscene
 *     is always written), matchAgainstTheGrid = 1 and every other map's
 *     `<map>_count = 0` (the map is one occupancy grid);
 *   [MappingApplication_occupancyGrid_00_creationOpts] resolution -> [GRID]
 *     resolution;
 *   [MappingApplication_occupancyGrid_00_insertOpts] maxDistanceInsertion
 *     -> [GRID] max_insert_range, maxOccupancyUpdateCertainty -> [GRID]
 *     occupancy_certainty.
 *   The grid sections are read when occupancyGrid_count is 1 or absent.
 *   Where [GRID] gives the same setting, [GRID] wins, with a warning.
 * Everything else (the [ICP] section, the display and logging keys, other
 * maps' sections, insertion options the grid does not have) is ignored and
 * named in the one warning line. */
#pragma once

#include <mrpt/config/CConfigFileBase.h>
#include <mrpt_gbaram/GbaramParams.h>

#include <string>
#include <vector>

namespace gbaram_apps
{
/** An option value taken from an icp-slam key: the key of this plugin it
 * set and the text it was given (so that a saved config.ini repeats it
 * exactly). */
struct IcpSlamValue
{
	std::string section, key, text;
};

/** Applies the honoured icp-slam keys of `ini` to `params` (loaded from
 * the plugin's own sections first). Returns what it set. Throws
 * std::runtime_error "<iniName>: [SECTION] key: <why>" on a value that is
 * not a number or out of range. */
std::vector<IcpSlamValue> applyIcpSlamKeys(
	const mrpt::config::CConfigFileBase& ini, const std::string& iniName,
	mrpt_gbaram::TGBARAMParams& params);

/** The start-up warnings: one per setting given both ways ("<iniName>:
 * [GRID] resolution = 0.05 wins over [...] resolution = 0.1"), then at most
 * one line "<iniName>: icp-slam keys ignored: [ICP] (all 11 keys; SSGA
 * replaces ICP), [MappingApplication] LOG_FREQUENCY, SAVE_POSE_LOG, ...". */
std::vector<std::string> icpSlamWarnings(
	const mrpt::config::CConfigFileBase& ini, const std::string& iniName);

/** True for the icp-slam keys of [MappingApplication] (lower case), honoured
 * or not: they are never reported as unknown keys. */
bool isIcpSlamAppKey(const std::string& lowerKey);

}  // namespace gbaram_apps
