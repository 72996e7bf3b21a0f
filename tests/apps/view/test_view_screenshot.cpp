// gbaram-view in a window under Xvfb (issue #15): 200 scans of a log
// replayed, then --screenshot; the picture must show the grid gbaram-slam
// builds on the same input and seed (free cells light, occupied cells dark,
// at the pixels the documented camera puts them) and the path in its colour.
// Expected positions come from gbaram-slam's saved map, not from the viewer.
#include <Pixels.h>
#include <Program.h>
#include <TempDir.h>
#include <TestData.h>
#include <gbaram_apps/io/HybridMap.h>
#include <gtest/gtest.h>
#include <mrpt/img/CImage.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

using gbaram_test::colorAt;
using gbaram_test::TempDir;
namespace fs = std::filesystem;

namespace
{
const std::string kXvfb = "/usr/bin/xvfb-run";
constexpr unsigned kW = 1000, kH = 750;	 // the map part of --screenshot (ViewWindow.h)

/** The documented view (ViewCamera.h): the box of the observed cells'
 * centres, the path and the places, 5 % margin each side, centred. */
struct Mapping
{
	double cx, cy, s;
	double col(double x) const { return 0.5 * kW + (x - cx) * s; }
	double row(double y) const { return 0.5 * kH - (y - cy) * s; }
};

Mapping mappingOf(const gbaram_apps::HybridMap& m)
{
	double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
	auto add = [&](double x, double y) {
		x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
	};
	for (unsigned cy = 0; cy < m.grid.getSizeY(); cy++)
		for (unsigned cx = 0; cx < m.grid.getSizeX(); cx++)
			if (std::abs(m.grid.getCell(cx, cy) - 0.5f) > 0.02f)
				add(m.grid.idx2x(cx), m.grid.idx2y(cy));
	for (const auto& p : m.trajectory) add(p.pose.x, p.pose.y);
	for (std::size_t i = 0; i < m.topology.numPlaces(); i++)
		add(m.topology.place(i).x, m.topology.place(i).y);
	const double w = std::max(1.0, x1 - x0) * 1.1, h = std::max(1.0, y1 - y0) * 1.1;
	return {0.5 * (x0 + x1), 0.5 * (y0 + y1), std::min(kW / w, kH / h)};
}

int luminance(const mrpt::img::TColor& c)
{
	return (c.R + c.G + c.B) / 3;
}

bool isPathBlue(const mrpt::img::TColor& c)
{
	return c.B > 150 && c.R < 100 && c.G < 150;
}

/** Extreme luminance in the 3 x 3 pixels around (col, row). */
int lum3(const mrpt::img::CImage& img, int col, int row, bool darkest)
{
	int best = darkest ? 999 : -1;
	for (int dy = -1; dy <= 1; dy++)
		for (int dx = -1; dx <= 1; dx++)
		{
			const int l = luminance(colorAt(img, col + dx, row + dy));
			best = darkest ? std::min(best, l) : std::max(best, l);
		}
	return best;
}

struct Counts
{
	int n = 0, ok = 0;
	void add(bool good) { n++, ok += good; }
	double rate() const { return n ? double(ok) / n : 0; }
};

std::string ini()
{
	return gbaram_test::configDir() + "/gbaram-slam.ini";
}

class ViewScreenshot : public ::testing::Test
{
   protected:
	void SetUp() override
	{
		if (!fs::exists(kXvfb)) GTEST_SKIP() << "xvfb-run not installed (Debian package xvfb)";
		log = gbaram_test::radishFile("fr079.clf.gz");
		if (!gbaram_test::fileExists(log)) GTEST_SKIP() << "no dataset " << log;
		view = gbaram_test::programPath("apps/gbaram-view");
		const std::string slam = gbaram_test::programPath("apps/gbaram-slam");
		if (!fs::exists(view) || !fs::exists(slam)) GTEST_SKIP() << "gbaram-view/-slam not built";
		const auto r = gbaram_test::runProgram(
			slam,
			{"-q", "--seed", "5", "--max-scans", "200", "--out", tmp.path("slam"), ini(), log},
			tmp.dir.string());
		ASSERT_EQ(r.code, 0) << r.err;
	}
	gbaram_test::ProgramResult runView(const std::vector<std::string>& args)
	{
		std::vector<std::string> a = {"-a", "-s", "-screen 0 1400x900x24", "timeout", "300", view};
		a.insert(a.end(), args.begin(), args.end());
		return gbaram_test::runProgram(kXvfb, a, tmp.dir.string());
	}
	TempDir tmp{"view_shot"};
	std::string log, view;
};
}  // namespace

TEST_F(ViewScreenshot, GridAndPathWhereGbaramSlamPutsThem)
{
	const std::string shot = tmp.path("shot.png");
	const auto r = runView(
		{"-q", "--seed", "5", "--screenshot", shot, "--after-scans", "200", "--hide",
		 "scan,population,prediction,places,links", ini(), log});
	ASSERT_EQ(r.code, 0) << r.err;
	mrpt::img::CImage img;
	ASSERT_TRUE(img.loadFromFile(shot));
	ASSERT_EQ(img.getWidth(), kW + 300u);
	ASSERT_EQ(img.getHeight(), kH);

	const auto m = gbaram_apps::loadHybridMap(tmp.path("slam"));
	ASSERT_EQ(m.trajectory.size(), 200u);
	const Mapping at = mappingOf(m);
	auto nearPath = [&](double x, double y) {
		for (const auto& p : m.trajectory)
			if (std::hypot(p.pose.x - x, p.pose.y - y) * at.s < 6) return true;
		return false;
	};
	Counts freeCells, occCells;
	for (unsigned cy = 0; cy < m.grid.getSizeY(); cy += 3)
		for (unsigned cx = 0; cx < m.grid.getSizeX(); cx += 3)
		{
			const float p = m.grid.getCell(cx, cy);
			const double x = m.grid.idx2x(cx), y = m.grid.idx2y(cy);
			if ((p > 0.2f && p < 0.85f) || nearPath(x, y)) continue;
			const int col = static_cast<int>(at.col(x)), row = static_cast<int>(at.row(y));
			if (col < 2 || row < 2 || col >= int(kW) - 2 || row >= int(kH) - 2) continue;
			if (p >= 0.85f)
				freeCells.add(lum3(img, col, row, false) > 180);
			else
				occCells.add(lum3(img, col, row, true) < 100);
		}
	ASSERT_GT(freeCells.n, 200);
	ASSERT_GT(occCells.n, 50);
	EXPECT_GT(freeCells.rate(), 0.9) << freeCells.ok << " / " << freeCells.n;
	EXPECT_GT(occCells.rate(), 0.9) << occCells.ok << " / " << occCells.n;

	Counts path;
	for (std::size_t i = 0; i < m.trajectory.size(); i += 5)
	{
		const int col = int(at.col(m.trajectory[i].pose.x)),
				  row = int(at.row(m.trajectory[i].pose.y));
		bool blue = false;
		for (int dy = -2; dy <= 2; dy++)
			for (int dx = -2; dx <= 2; dx++)
				blue = blue || isPathBlue(colorAt(img, col + dx, row + dy));
		path.add(blue);
	}
	EXPECT_GT(path.rate(), 0.9) << path.ok << " / " << path.n;
	// The path's colour appears nowhere near the free cells far from it.
	int strayBlue = 0;
	for (unsigned cy = 0; cy < m.grid.getSizeY(); cy += 5)
		for (unsigned cx = 0; cx < m.grid.getSizeX(); cx += 5)
		{
			const double x = m.grid.idx2x(cx), y = m.grid.idx2y(cy);
			if (m.grid.getCell(cx, cy) < 0.85f || nearPath(x, y)) continue;
			strayBlue += isPathBlue(colorAt(img, int(at.col(x)), int(at.row(y))));
		}
	EXPECT_EQ(strayBlue, 0);
}

TEST_F(ViewScreenshot, ExploreShowsTheRoute)
{
	const auto m = gbaram_apps::loadHybridMap(tmp.path("slam"));
	if (m.topology.numPlaces() < 2) GTEST_SKIP() << "fewer than 2 places after 200 scans";
	const std::size_t last = m.topology.numPlaces() - 1;
	const auto route = m.topology.shortestPath(0, last);
	ASSERT_TRUE(route.found);
	const std::string shot = tmp.path("explore.png");
	const auto r = runView(
		{"-q", "--screenshot", shot, "--route", "0," + std::to_string(last), "--hide", "grid",
		 tmp.path("slam")});
	ASSERT_EQ(r.code, 0) << r.err;
	mrpt::img::CImage img;
	ASSERT_TRUE(img.loadFromFile(shot));
	const Mapping at = mappingOf(m);
	// Orange at the middle of each leg of the route, where no place's disc
	// (ViewScene.cpp: 5 px radius, 9 px for the two selected ends) covers it:
	// where the robot turned, places lie closer than that on the screen.
	const auto underAPlace = [&](double x, double y) {
		for (std::size_t k = 0; k < m.topology.numPlaces(); k++)
		{
			const auto& p = m.topology.place(k);
			const double radius = (k == 0 || k == last) ? 9 : 5;
			if (std::hypot(at.col(p.x) - at.col(x), at.row(p.y) - at.row(y)) < radius + 3)
				return true;
		}
		return false;
	};
	Counts legs;
	for (std::size_t i = 1; i < route.places.size(); i++)
	{
		const auto &a = m.topology.place(route.places[i - 1]),
				   &b = m.topology.place(route.places[i]);
		const double x = 0.5 * (a.x + b.x), y = 0.5 * (a.y + b.y);
		if (underAPlace(x, y)) continue;
		bool orange = false;
		for (int dy = -2; dy <= 2; dy++)
			for (int dx = -2; dx <= 2; dx++)
			{
				const auto c = colorAt(img, int(at.col(x)) + dx, int(at.row(y)) + dy);
				orange = orange || (c.R > 200 && c.G > 100 && c.G < 180 && c.B < 60);
			}
		legs.add(orange);
	}
	ASSERT_GE(legs.n, 5) << "too few legs clear of the places to judge";
	EXPECT_GT(legs.rate(), 0.8) << legs.ok << " / " << legs.n;
}

TEST_F(ViewScreenshot, LoopClosuresAreDrawnAndCanBeHidden)
{
	// ACES with the loop-closure preset closes its first loop before scan
	// 600 (the panel and test_view_controls count them); its accepted
	// searches are drawn in their own colour, which no other layer uses.
	const std::string aces = gbaram_test::radishFile("aces.clf.gz");
	if (!gbaram_test::fileExists(aces)) GTEST_SKIP() << "no dataset " << aces;
	const std::string loopsIni = gbaram_test::configDir() + "/gbaram-slam-loops.ini";
	auto loopPixels = [&](const std::string& hide) {
		const std::string shot = tmp.path("loops-" + std::to_string(hide.size()) + ".png");
		const auto r = runView(
			{"-q", "--seed", "1", "--screenshot", shot, "--after-scans", "600", "--hide", hide,
			 loopsIni, aces});
		EXPECT_EQ(r.code, 0) << r.err;
		mrpt::img::CImage img;
		if (!img.loadFromFile(shot)) return -1;
		int n = 0;
		for (int y = 0; y < int(kH); y++)
			for (int x = 0; x < int(kW); x++)
			{
				const auto c = colorAt(img, x, y);
				n += std::abs(c.R - 0) < 12 && std::abs(c.G - 120) < 12 && std::abs(c.B - 60) < 12;
			}
		return n;
	};
	EXPECT_GT(loopPixels("scan,population,prediction"), 20);
	EXPECT_EQ(loopPixels("scan,population,prediction,loops"), 0);
}
