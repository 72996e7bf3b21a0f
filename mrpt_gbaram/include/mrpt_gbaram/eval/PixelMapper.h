/* mrpt_gbaram — the world -> pixel mapping of a map picture: an image whose
 * pixel (0, 0) is the top-left corner (largest y) of a window of the world,
 * north up, `metres_per_px` metres per pixel on both axes. */
#pragma once

#include <mrpt/maps/COccupancyGridMap2D.h>

namespace mrpt_gbaram
{
/** Pixel column/row of a world point (y up in the world, down in the
 * image). Pixel i covers world x in [x_min + i * m, x_min + (i + 1) * m). */
struct PixelMapper
{
	double x_min = 0;  //!< world x of the left edge of column 0 [m]
	double y_max = 0;  //!< world y of the top edge of row 0 [m]
	double metres_per_px = 1;  //!< [m/px], > 0

	/** The mapping of gridImage(): one pixel per cell, the whole grid. */
	static PixelMapper ofGrid(const mrpt::maps::COccupancyGridMap2D& grid);

	int px(double x) const { return toPixel((x - x_min) / metres_per_px); }
	int py(double y) const { return toPixel((y_max - y) / metres_per_px); }
	/** World coordinates of the centre of column i / row j. */
	double worldX(int i) const { return x_min + (i + 0.5) * metres_per_px; }
	double worldY(int j) const { return y_max - (j + 0.5) * metres_per_px; }

   private:
	/** floor(), clamped far outside any image (no int overflow). */
	static int toPixel(double v);
};

}  // namespace mrpt_gbaram
