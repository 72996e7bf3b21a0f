/* gbaram_apps — the map folder gbaram-slam (and gbaram-slam-live at its
 * end) writes, every file atomically:
 *   the hybrid map (HybridMap.h): topology.graphml, topology.dot,
 *     grid.gridmap.gz, hybrid.png, trajectory.txt
 *   map.simplemap   the keyframes (MRPT CSimpleMap, gzip)
 *   grid.png, trajectory.png   pictures of the grid, and of the path on it
 *   the exports (MapExports.h): map.pgm + map.yaml (ROS map_server),
 *     trajectory.tum (TUM RGB-D, for evo), map.3Dscene (SceneViewer3D)
 *   config.ini      the configuration used
 *   summary.json    the run's summary (RunSummary.h) */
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
 * trajectory.png, map.pgm, map.yaml, trajectory.tum, map.3Dscene,
 * config.ini and summary.json. `configText` is the INI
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
