/* gbaram_apps — the occupancy grid in ROS map_server's format, for ROS,
 * Nav2 and MRPT's COccupancyGridMap2D::loadFromROSMapServerYAML:
 *   map.pgm   trinary PGM (P5, 8 bits): 0 occupied, 254 free, 205 unknown;
 *             row 0 is the top of the map (largest y), column 0 the left
 *             (smallest x); one pixel per cell
 *   map.yaml  image: map.pgm, resolution [m/pixel], origin: [x0, y0, 0.0]
 *             (the lower-left corner of the grid), negate: 0,
 *             occupied_thresh: 0.65, free_thresh: 0.196, mode: trinary
 * A cell is occupied when its occupancy probability (1 - getCell()) is
 * above occupied_thresh, free when below free_thresh, else unknown, so
 * that map_server classifies every pixel back into the cell's class. */
#pragma once

#include <mrpt/maps/COccupancyGridMap2D.h>

#include <cstdint>
#include <string>
#include <vector>

namespace gbaram_apps
{
/** The thresholds map.yaml declares (map_server's usual values). */
constexpr double kRosOccupiedThresh = 0.65;
constexpr double kRosFreeThresh = 0.196;

/** The PGM values of the three classes. */
constexpr uint8_t kRosPixelOccupied = 0, kRosPixelFree = 254, kRosPixelUnknown = 205;

/** The pixel of a cell whose getCell() value (probability of free) is
 * `freeness`. */
uint8_t rosPixel(float freeness);

/** The bytes of map.pgm for `grid`. */
std::string rosMapPgm(const mrpt::maps::COccupancyGridMap2D& grid);

/** The text of map.yaml for `grid`, its image being `imageName`. */
std::string rosMapYaml(const mrpt::maps::COccupancyGridMap2D& grid, const std::string& imageName);

/** Writes map.pgm, then map.yaml, into `dir` (which must exist), each
 * atomically. Returns the two paths. Throws std::runtime_error naming the
 * file on failure. */
std::vector<std::string> writeRosMap(
	const std::string& dir, const mrpt::maps::COccupancyGridMap2D& grid);

}  // namespace gbaram_apps
