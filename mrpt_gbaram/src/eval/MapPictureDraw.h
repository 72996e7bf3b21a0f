/* mrpt_gbaram — drawing helpers of MapPicture (internal): filled discs and
 * text with a white halo, on top of CImage's primitives. */
#pragma once

#include <mrpt/img/CImage.h>
#include <mrpt/img/TColor.h>

#include <string>

namespace mrpt_gbaram::picture_draw
{
/** A filled disc of radius r [px] with a darker one-pixel rim. */
void disc(mrpt::img::CImage& img, int x, int y, int r, const mrpt::img::TColor& color);

/** Text (the selected font) in `color` over a one-pixel white halo, so it
 * reads on any background. */
void haloText(
	mrpt::img::CImage& img, int x, int y, const std::string& text, const mrpt::img::TColor& color);

}  // namespace mrpt_gbaram::picture_draw
