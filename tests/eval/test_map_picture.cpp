/* MapPicture (mrpt_gbaram/eval): framing and scale on synthetic rooms
 * (cropped to the mapped area, long side <= 2000 px, small maps scaled up),
 * the grid's grey levels at the pixels the mapper gives, the layers'
 * colours at their points, and the scale bar's length. */
#include <Pixels.h>
#include <gtest/gtest.h>
#include <mrpt_gbaram/eval/MapImage.h>
#include <mrpt_gbaram/eval/MapPicture.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using mrpt::img::TColor;
using mrpt::maps::COccupancyGridMap2D;
using namespace mrpt_gbaram;
using gbaram_test::colorAt;

namespace
{
/** A w x h m room centred on (0, 0): free inside, 1-cell walls, in a
 * 100 x 80 m grid (or larger, to hold the room) that is unknown
 * elsewhere; 0.05 m cells. */
COccupancyGridMap2D room(double w, double h)
{
	const double hx = std::max(50.0, w / 2 + 5), hy = std::max(40.0, h / 2 + 5);
	COccupancyGridMap2D g(-hx, hx, -hy, hy, 0.05f);
	const int x0 = g.x2idx(-w / 2), x1 = g.x2idx(w / 2);
	const int y0 = g.y2idx(-h / 2), y1 = g.y2idx(h / 2);
	for (int cy = y0; cy <= y1; cy++)
		for (int cx = x0; cx <= x1; cx++)
		{
			const bool wall = cx == x0 || cx == x1 || cy == y0 || cy == y1;
			g.setCell(cx, cy, wall ? 0.0f : 1.0f);
		}
	return g;
}

/** The centre of the cell holding world x (y): where room() put a wall. */
double cellX(const COccupancyGridMap2D& g, double x)
{
	return g.idx2x(g.x2idx(x));
}
double cellY(const COccupancyGridMap2D& g, double y)
{
	return g.idx2y(g.y2idx(y));
}

::testing::AssertionResult colorIs(
	const mrpt::img::CImage& img, const PixelMapper& m, double x, double y, const TColor& want)
{
	const auto c = colorAt(img, m.px(x), m.py(y));
	if (gbaram_test::sameColor(c, want)) return ::testing::AssertionSuccess();
	return ::testing::AssertionFailure()
		<< "pixel of (" << x << ", " << y << ") is (" << int(c.R) << "," << int(c.G) << ","
		<< int(c.B) << "), want (" << int(want.R) << "," << int(want.G) << "," << int(want.B)
		<< ")";
}

/** Free cells are white (MRPT's 254 or 255). */
::testing::AssertionResult whiteAt(
	const mrpt::img::CImage& img, const PixelMapper& m, double x, double y)
{
	const auto c = colorAt(img, m.px(x), m.py(y));
	if (c.R >= 250 && c.G >= 250 && c.B >= 250) return ::testing::AssertionSuccess();
	return ::testing::AssertionFailure() << "pixel of (" << x << ", " << y << ") is (" << int(c.R)
										 << "," << int(c.G) << "," << int(c.B) << "), not white";
}

/** The scale bar is a round length, as long as its label says, and drawn
 * black exactly over [x0, x0 + length_px) on its row. */
void expectScaleBar(const MapPicture& pic, const mrpt::img::CImage& img)
{
	const auto& b = pic.scaleBar();
	const double e = std::pow(10.0, std::floor(std::log10(b.length_m) + 1e-9));
	const double f = b.length_m / e;
	EXPECT_TRUE(std::abs(f - 1) < 1e-9 || std::abs(f - 2) < 1e-9 || std::abs(f - 5) < 1e-9)
		<< b.length_m;
	EXPECT_NEAR(b.length_px, b.length_m / pic.metresPerPixel(), 0.5);
	EXPECT_EQ(b.label.substr(b.label.size() - 2), " m") << b.label;
	EXPECT_DOUBLE_EQ(std::stod(b.label), b.length_m) << b.label;
	EXPECT_GE(b.length_px, 50);
	EXPECT_LE(b.length_px, 200);
	EXPECT_GE(b.x0, pic.mapWidth());  // in the panel, not over the map
	const TColor black(0, 0, 0), white(255, 255, 255);
	int run = 0;
	for (int x = b.x0; x < b.x0 + b.length_px; x++)
		run += gbaram_test::sameColor(colorAt(img, x, b.y), black);
	EXPECT_EQ(run, b.length_px);
	EXPECT_TRUE(gbaram_test::sameColor(colorAt(img, b.x0 - 1, b.y), white));
	EXPECT_TRUE(gbaram_test::sameColor(colorAt(img, b.x0 + b.length_px, b.y), white));
}

bool hasLegend(const MapPicture& pic, const std::string& label)
{
	for (const auto& e : pic.legend())
		if (e.label == label) return true;
	return false;
}
}  // namespace

TEST(MapPicture, CropsToTheMappedRoom)
{
	const auto g = room(40, 20);  // 2000 x 1600 cells, 801 x 401 mapped
	const MapPicture pic(g);
	const auto img = pic.image();
	EXPECT_LE(std::max(img.getWidth(), img.getHeight()), 2000u);
	EXPECT_LT(img.getWidth() * img.getHeight(), g.getSizeX() * g.getSizeY() / 4);
	// 40 m + 2 x 1 m margin at one pixel per cell (the crop is 842 cells).
	EXPECT_DOUBLE_EQ(pic.cellScale(), 1.0);
	EXPECT_NEAR(pic.mapWidth() * pic.metresPerPixel(), 42.05, 0.11);
	EXPECT_NEAR(pic.mapHeight() * pic.metresPerPixel(), 22.05, 0.11);
	const auto& m = pic.mapper();
	// Walls dark, inside white, the margin unknown grey.
	for (const double x : {-20.0, 20.0})
		EXPECT_LT(colorAt(img, m.px(cellX(g, x)), m.py(3.3)).R, 40) << x;
	EXPECT_LT(colorAt(img, m.px(1.7), m.py(cellY(g, -10))).G, 40);
	EXPECT_TRUE(whiteAt(img, m, 0.1, 0.1));
	EXPECT_TRUE(whiteAt(img, m, -12.3, 7.7));
	const auto unk = colorAt(img, m.px(-20.6), m.py(0));
	EXPECT_NEAR(unk.R, 128, 2);
	EXPECT_TRUE(hasLegend(pic, "free") && hasLegend(pic, "occupied") && hasLegend(pic, "unknown"));
	expectScaleBar(pic, img);
}

TEST(MapPicture, LargeMapIsScaledDownWithWallsKept)
{
	const auto g = room(150, 60);  // 3001 cells wide: more than fits
	const MapPicture pic(g);
	const auto img = pic.image();
	EXPECT_LE(std::max(img.getWidth(), img.getHeight()), 2000u);
	EXPECT_GE(img.getWidth(), 1900u);  // not shrunk further than needed
	EXPECT_LT(pic.cellScale(), 1.0);
	EXPECT_NEAR(pic.metresPerPixel(), g.getResolution() / pic.cellScale(), 1e-12);
	const auto& m = pic.mapper();
	// One-cell walls survive the reduction; free stays white.
	for (const double y : {-20.0, 0.0, 13.0})
		EXPECT_LT(colorAt(img, m.px(cellX(g, -75)), m.py(y)).R, 40) << y;
	EXPECT_LT(colorAt(img, m.px(33.0), m.py(cellY(g, 30))).R, 40);
	EXPECT_TRUE(whiteAt(img, m, 10, 5));
	expectScaleBar(pic, img);
}

TEST(MapPicture, SmallMapIsScaledUp)
{
	const auto g = room(4, 3);	// 81 x 61 cells, 1 m margins: 122 cells wide
	const MapPicture pic(g);
	const auto img = pic.image();
	EXPECT_EQ(pic.cellScale(), 6.0);  // floor(800 / 122)
	EXPECT_LE(pic.mapWidth(), 800);
	EXPECT_GE(pic.mapWidth(), 700);
	const auto& m = pic.mapper();
	EXPECT_LT(colorAt(img, m.px(cellX(g, -2)), m.py(0.5)).R, 40);
	EXPECT_TRUE(whiteAt(img, m, 0.3, -0.4));
	expectScaleBar(pic, img);
}

TEST(MapPicture, PathStartAndEndColours)
{
	const auto g = room(40, 20);
	Trajectory path;
	for (int i = 0; i <= 100; i++)
		path.push_back({i * 0.1, {-15 + 0.3 * i, -5 + 0.1 * i, std::atan2(1, 3)}});
	path.push_back({11, {30, 0, 0}});  // beyond the mapped area: kept in the crop
	const auto pic = trajectoryPicture(g, path);
	const auto img = pic.image();
	const auto& m = pic.mapper();
	EXPECT_TRUE(colorIs(img, m, -15, -5, MapPicture::kStart));
	EXPECT_TRUE(colorIs(img, m, 30, 0, MapPicture::kEnd));
	EXPECT_TRUE(colorIs(img, m, 0, 0, MapPicture::kPath));
	EXPECT_TRUE(whiteAt(img, m, 0, 3));	 // away from the path
	EXPECT_LT(m.px(30), pic.mapWidth());
	EXPECT_GE(m.px(30) + 10, 0);
	EXPECT_TRUE(hasLegend(pic, "path") && hasLegend(pic, "start") && hasLegend(pic, "end"));
	EXPECT_FALSE(gbaram_test::sameColor(MapPicture::kStart, MapPicture::kEnd));
}

TEST(MapPicture, PlacesIdsAndLinks)
{
	const auto g = room(40, 20);
	MapPicture pic(g);
	const std::vector<mrpt::math::TPoint2D> places = {{-10, 0}, {0, 0}, {10, 0}, {0, 5}};
	const auto& m = pic.mapper();
	// Before the ids: the text area up right of place 3 is all white.
	auto darkNear = [&](const mrpt::img::CImage& img, double x, double y) {
		int dark = 0;
		for (int dy = -22; dy <= 0; dy++)
			for (int dx = 4; dx <= 22; dx++)
			{
				const auto c = colorAt(img, m.px(x) + dx, m.py(y) + dy);
				dark += c.R + c.G + c.B < 150;
			}
		return dark;
	};
	EXPECT_EQ(darkNear(pic.image(), 0, 5), 0);
	pic.drawLinks(places, {{0, 1}, {1, 2}, {1, 3}, {2, 9}}, MapPicture::kLink, "links");
	pic.drawPlaces(places);
	const auto img = pic.image();
	for (const auto& p : places) EXPECT_TRUE(colorIs(img, m, p.x, p.y, MapPicture::kPlace));
	EXPECT_TRUE(colorIs(img, m, -5, 0, MapPicture::kLink));
	EXPECT_TRUE(colorIs(img, m, 0, 2.5, MapPicture::kLink));
	// Links are told from walls: the wall pixel is black, the link is not.
	const auto wall = colorAt(img, m.px(cellX(g, -20)), m.py(0));
	const auto link = colorAt(img, m.px(5), m.py(0));
	EXPECT_GT(std::abs(int(wall.B) - int(link.B)) + std::abs(int(wall.R) - int(link.R)), 150);
	EXPECT_FALSE(gbaram_test::sameColor(MapPicture::kLink, MapPicture::kPlace));
	EXPECT_GT(darkNear(img, 0, 5), 10);	 // the id "3" was written there
	EXPECT_TRUE(hasLegend(pic, "links") && hasLegend(pic, "places (id)"));
	expectScaleBar(pic, img);
}

TEST(MapPicture, UnknownGridKeepsItsWholeExtent)
{
	const COccupancyGridMap2D g(-10, 10, -5, 5, 0.1f);	// nothing mapped
	const MapPicture pic(g);
	const auto img = pic.image();
	EXPECT_LE(std::max(img.getWidth(), img.getHeight()), 2000u);
	EXPECT_NEAR(pic.mapWidth() * pic.metresPerPixel(), 22, 0.2);
	EXPECT_NEAR(colorAt(img, 5, 5).R, 128, 2);
}

TEST(PixelMapper, OfGridIsOnePixelPerCell)
{
	const auto g = room(4, 3);
	const auto m = PixelMapper::ofGrid(g);
	const auto img = gridImage(g);
	for (const auto& c : {std::pair<int, int>{3, 7}, {100, 20}, {0, 0}})
	{
		const double x = g.idx2x(c.first), y = g.idx2y(c.second);
		EXPECT_EQ(m.px(x), c.first);
		EXPECT_EQ(m.py(y), static_cast<int>(g.getSizeY()) - 1 - c.second);
	}
	EXPECT_EQ(img.getWidth(), g.getSizeX());
}
