/* gbaram_apps — reading this plugin's INI file (config/gbaram-slam.ini
 * style): the TGBARAMParams sections plus the icp-slam keys it honours
 * (IcpSlamConfig.h). Shared by
 * gbaram-slam and gbaram-bench, so both read an INI the same way. */
#pragma once

#include <gbaram_apps/run/IcpSlamConfig.h>
#include <mrpt/config/CConfigFileBase.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace gbaram_apps
{
/** Reads the INI file `path` into `ini`. Throws std::runtime_error
 * "cannot open config '<path>': no such file". */
void readIniFile(const std::string& path, mrpt::config::CConfigFileMemory& ini);

/** Loads the parameters from `ini` (sections GBARAM, GRID, SSGA, MATCHER,
 * LOOP_CLOSURE, TOPOLOGY, ARAM), then the icp-slam keys it honours
 * (applyIcpSlamKeys: [MappingApplication] insertionLinDistance (m) and
 * insertionAngDistance (deg), the occupancy grid's resolution and
 * insertion options); `icpValues`, if given, receives what those set. Does
 * not validate. Throws std::runtime_error "<iniName>: <what>" on a bad
 * value. */
mrpt_gbaram::TGBARAMParams loadGbaramParams(
	const mrpt::config::CConfigFileBase& ini, const std::string& iniName,
	std::vector<IcpSlamValue>* icpValues = nullptr);

/** Values by (section, lower-case key). */
using IniValues = std::map<std::pair<std::string, std::string>, std::string>;

/** `iniText` (as CConfigFileMemory::getContent() writes it) with the value
 * of each key listed in `values` replaced by the text given there; names,
 * comments and every other line unchanged. */
std::string replaceIniValues(const std::string& iniText, const IniValues& values);

/** params.validate(), rethrown as std::runtime_error "<iniName>: <what>". */
void validateGbaramParams(const mrpt_gbaram::TGBARAMParams& params, const std::string& iniName);

}  // namespace gbaram_apps
