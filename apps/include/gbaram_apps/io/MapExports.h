/* gbaram_apps — the exports of a hybrid map for tools outside MRPT's
 * binary formats, by format:
 *   ros      map.pgm + map.yaml   (RosMapExport.h: ROS map_server, Nav2)
 *   tum      trajectory.tum       (TumTrajectory.h: evo)
 *   3dscene  map.3Dscene          (SceneExport.h: SceneViewer3D)
 * writeMapFolder writes all of them; gbaram-export writes them for a map
 * folder written before. */
#pragma once

#include <gbaram_apps/io/HybridMap.h>

#include <string>
#include <vector>

namespace gbaram_apps
{
enum class ExportFormat
{
	Ros,
	Tum,
	Scene
};

/** Every format, in the order above. */
const std::vector<ExportFormat>& allExportFormats();

/** "ros", "tum" or "3dscene". */
std::string exportFormatName(ExportFormat f);

/** The format called `name` (exportFormatName); throws
 * std::invalid_argument otherwise. */
ExportFormat parseExportFormat(const std::string& name);

/** The file names the format writes, in the order it writes them. */
std::vector<std::string> exportFiles(ExportFormat f);

/** Writes the files of `formats` (each once, in the order given) into
 * `dir`, which must exist, each atomically. ros needs map.grid, tum
 * map.trajectory, 3dscene all of `map`. Returns the paths written.
 * Throws std::runtime_error naming the file on failure. */
std::vector<std::string> writeExports(
	const std::string& dir, const HybridMap& map, const std::vector<ExportFormat>& formats);

}  // namespace gbaram_apps
