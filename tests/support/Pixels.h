/* gbaram_test — reading pixels of a picture (in memory or loaded from a
 * file, RGB or BGR). */
#pragma once

#include <gtest/gtest.h>
#include <mrpt/img/CImage.h>
#include <mrpt/img/TColor.h>

#include <algorithm>

namespace gbaram_test
{
/** The colour of pixel (x, y); a failed expectation (and the nearest edge
 * pixel) when (x, y) is outside the image. */
inline mrpt::img::TColor colorAt(const mrpt::img::CImage& img, int x, int y)
{
	const int w = static_cast<int>(img.getWidth()), h = static_cast<int>(img.getHeight());
	EXPECT_TRUE(x >= 0 && y >= 0 && x < w && y < h)
		<< "pixel (" << x << ", " << y << ") outside the " << w << " x " << h << " image";
	x = std::clamp(x, 0, w - 1);
	y = std::clamp(y, 0, h - 1);
	const auto* p = img.ptr<uint8_t>(static_cast<unsigned>(x), static_cast<unsigned>(y));
	if (img.getChannelsOrder() == "RGB") return {p[0], p[1], p[2]};
	return {p[2], p[1], p[0]};
}

inline bool sameColor(const mrpt::img::TColor& a, const mrpt::img::TColor& b)
{
	return a.R == b.R && a.G == b.G && a.B == b.B;
}

}  // namespace gbaram_test
