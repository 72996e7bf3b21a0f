/* mrpt_gbaram — the raw grid as an image, one pixel per cell (MRPT's grey
 * levels: white free, black occupied, grey unknown), PixelMapper::ofGrid()
 * geometry. The pictures the programs write are MapPicture.h's. */
#pragma once

#include <mrpt/img/CImage.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt_gbaram/eval/PixelMapper.h>

namespace mrpt_gbaram
{
/** The grid as an RGB image, north up (row 0 = largest y). */
mrpt::img::CImage gridImage(const mrpt::maps::COccupancyGridMap2D& grid);

}  // namespace mrpt_gbaram
