/* gbaram_apps — the map folder gbaram-slam writes: the hybrid map
 * (trajectory.txt, grid.gridmap.gz, topology.graphml, topology.dot,
 * hybrid.png; see HybridMap.h), grid.png, trajectory.png, map.simplemap,
 * summary.json and config.ini. Every file is written atomically. */
#pragma once

#include <gbaram_apps/io/RunSummary.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>

#include <cstdint>
#include <string>
#include <vector>

namespace gbaram_apps
{
/** Writes the whole folder (created if needed): the hybrid map
 * (saveHybridMap: topology.graphml, topology.dot, grid.gridmap.gz,
 * hybrid.png, trajectory.txt), then map.simplemap, grid.png,
 * trajectory.png, config.ini and summary.json. `configText` is the INI
 * actually used. Returns the paths written. */
std::vector<std::string> writeMapFolder(
	const std::string& dir, const mrpt_gbaram::CMetricMapBuilderGBARAM& builder,
	const RunSummary& summary, const std::string& configText);

/** Checks, before any work, that the apps can write into `dir` ("" = the
 * current folder): creates it if needed, then creates, writes one byte to
 * and removes a probe file in it. Throws std::runtime_error, one line:
 * "output folder '<dir>': cannot create it: <why>" or "output folder
 * '<dir>': cannot write in it: <why>" (read-only, not a folder, full). */
void checkOutputFolder(const std::string& dir);

}  // namespace gbaram_apps
