#include <mrpt_gbaram/eval/MapImage.h>

#include <cmath>

namespace mrpt_gbaram
{
PixelMapper PixelMapper::ofGrid(const mrpt::maps::COccupancyGridMap2D& grid)
{
	PixelMapper m;
	m.x_min = grid.getXMin();
	m.y_max = grid.getYMin() + grid.getSizeY() * static_cast<double>(grid.getResolution());
	m.metres_per_px = grid.getResolution();
	return m;
}

int PixelMapper::toPixel(double v)
{
	constexpr double kFar = 1e7;
	if (!(v > -kFar)) return -static_cast<int>(kFar);
	if (v > kFar) return static_cast<int>(kFar);
	return static_cast<int>(std::floor(v));
}

mrpt::img::CImage gridImage(const mrpt::maps::COccupancyGridMap2D& grid)
{
	mrpt::img::CImage img;
	// verticalFlip=false puts row 0 at the largest y (checked empirically).
	grid.getAsImage(img, /*verticalFlip=*/false, /*forceRGB=*/true);
	return img;
}

}  // namespace mrpt_gbaram
