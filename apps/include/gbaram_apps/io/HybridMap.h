/* gbaram_apps — the hybrid metric-topological map on disk (docs/DESIGN.md §3
 * "Hybrid map on disk"): the occupancy grid, the topological map, and the
 * trajectory with the place that won each scan.
 *
 * Folder layout written by saveHybridMap (each file atomically):
 *   grid.gridmap.gz   COccupancyGridMap2D, MRPT serialization, gzip
 *   topology.graphml  TopologicalMap::writeGraphML (lossless)
 *   topology.dot      TopologicalMap::writeDot (for Graphviz; not read back)
 *   trajectory.txt    `t x y theta place` per scan (TrajectoryFile.h; -1 =
 *                     no place yet); lines after the last entry of
 *                     scan_places have 4 columns
 *   hybrid.png        hybridImage(): the cropped grid, links, places with
 *                     ids, scale bar and legend (MapPicture.h)
 * The order of the writes keeps the folder loadable after a kill at any
 * moment, as long as places are never removed (a live run rewrites the
 * folder while it maps): topology.graphml before trajectory.txt, whose
 * fifth column names places.
 * loadHybridMap reads grid.gridmap.gz, topology.graphml and trajectory.txt;
 * the rest of a gbaram-slam folder (summary.json, config.ini, ...) is not
 * part of the hybrid map. */
#pragma once

#include <mrpt/img/CImage.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt_gbaram/eval/MapPicture.h>
#include <mrpt_gbaram/topology/TopologicalMap.h>
#include <mrpt_gbaram/eval/Trajectory.h>

#include <string>
#include <vector>

namespace mrpt_gbaram
{
class CMetricMapBuilderGBARAM;
}

namespace gbaram_apps
{
struct HybridMap
{
	mrpt::maps::COccupancyGridMap2D grid;
	mrpt_gbaram::TopologicalMap topology;
	mrpt_gbaram::Trajectory trajectory;
	/** scan_places[i]: the place that won scan i (-1: none yet). At most
	 * trajectory.size() entries; may be shorter (or empty). */
	std::vector<long> scan_places;
};

/** The hybrid map held by a builder (copies grid, topology, trajectory and
 * scan places). */
HybridMap hybridMapOf(const mrpt_gbaram::CMetricMapBuilderGBARAM& builder);

/** The file names saveHybridMap writes, in the order it writes them. */
const std::vector<std::string>& hybridMapFiles();

/** Writes the files of hybridMapFiles() into `dir` (created if needed),
 * each atomically. Throws std::runtime_error naming the file on failure,
 * std::invalid_argument when scan_places is longer than the trajectory. */
void saveHybridMap(const std::string& dir, const HybridMap& map);

/** Reads grid.gridmap.gz, topology.graphml and trajectory.txt from `dir`.
 * trajectory.txt (readTrajectoryFile with the number of places): blank and
 * '#' lines skipped; 4 or 5 fields a line; the 5-field lines must come
 * first (they make scan_places); the fifth field is an integer in
 * [-1, number of places); timestamps non-decreasing. Throws
 * std::runtime_error with a one-line message "<file>: <what>" or
 * "<file>:<line>: <what>" (missing folder or file, bad data). */
HybridMap loadHybridMap(const std::string& dir);

/** Reads a COccupancyGridMap2D from a gzip'ed MRPT serialization
 * (grid.gridmap.gz). Throws std::runtime_error "<path>: <what>". */
mrpt::maps::COccupancyGridMap2D loadGridFile(const std::string& path);

/** hybrid.png's picture (MapPicture.h's style): the grid, the links in
 * blue, the places as purple discs with their ids; with a `path`, also the
 * trajectory (under the links) with its start and end. The crop keeps the
 * places, the path and the `extent` points. An empty options.title becomes
 * "hybrid map: N places, M links". */
mrpt_gbaram::MapPicture hybridPicture(
	const mrpt::maps::COccupancyGridMap2D& grid, const mrpt_gbaram::TopologicalMap& topology,
	const mrpt_gbaram::Trajectory* path = nullptr,
	const std::vector<mrpt::math::TPoint2D>& extent = {},
	mrpt_gbaram::MapPictureOptions options = mrpt_gbaram::MapPictureOptions());

/** hybridPicture(grid, topology).image(). */
mrpt::img::CImage hybridImage(
	const mrpt::maps::COccupancyGridMap2D& grid, const mrpt_gbaram::TopologicalMap& topology);

/** Saves `img` to `path` atomically; the format comes from the extension
 * (".png"). Throws std::runtime_error naming the path on failure. */
void saveImageAtomically(const std::string& path, const mrpt::img::CImage& img);

}  // namespace gbaram_apps
