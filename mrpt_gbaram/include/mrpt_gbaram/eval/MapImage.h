/* mrpt_gbaram — pictures of the map: the grid as an image (MRPT's grey
 * levels: white free, black occupied, grey unknown) with a trajectory drawn
 * over it. Rendering only; saving is the caller's business. */
#pragma once

#include <mrpt/img/CImage.h>
#include <mrpt/img/TColor.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/math/TPoint2D.h>
#include <mrpt_gbaram/eval/Trajectory.h>

#include <utility>
#include <vector>

namespace mrpt_gbaram
{
/** Pixel of a world point in an image made by gridImage() (y up). */
struct PixelMapper
{
	const mrpt::maps::COccupancyGridMap2D& grid;
	int px(double x) const { return grid.x2idx(x); }
	int py(double y) const { return static_cast<int>(grid.getSizeY()) - 1 - grid.y2idx(y); }
};

/** The grid as an RGB image, north up (row 0 = largest y). */
mrpt::img::CImage gridImage(const mrpt::maps::COccupancyGridMap2D& grid);

/** Draws a trajectory as a polyline, and the last pose as a circle with a
 * heading tick. */
void drawTrajectory(
	mrpt::img::CImage& img, const mrpt::maps::COccupancyGridMap2D& grid, const Trajectory& traj,
	const mrpt::img::TColor& color, unsigned width = 1);

/** Draws a topological map over a grid image, like the paper's Fig. 5:
 * edges as black lines, places as red circles (radius in metres). */
void drawPlaces(
	mrpt::img::CImage& img, const mrpt::maps::COccupancyGridMap2D& grid,
	const std::vector<mrpt::math::TPoint2D>& places,
	const std::vector<std::pair<std::size_t, std::size_t>>& edges, double radius_m = 0.25);

}  // namespace mrpt_gbaram
