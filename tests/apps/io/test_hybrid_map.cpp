// The hybrid map on disk (docs/DESIGN.md §3): save/load round trip of what the
// builder makes on the simulated corridor loop and of a small hand-made map,
// the map folder of a run, and load errors that name the file and line.
// Route planning on it: tests/apps/plan/test_route_planning.cpp.
#include <ErrorOf.h>
#include <HybridMaps.h>
#include <Pixels.h>
#include <TempDir.h>
#include <gbaram_apps/io/HybridMap.h>
#include <gbaram_apps/io/OutputFolder.h>
#include <gtest/gtest.h>
#include <mrpt/img/CImage.h>
#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/opengl/CSetOfLines.h>
#include <mrpt/opengl/CSetOfObjects.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

using namespace gbaram_apps;
using namespace mrpt_gbaram;
using gbaram_test::colorAt;
using gbaram_test::errorOf;
using gbaram_test::loopRun;
using gbaram_test::readFile;
using gbaram_test::sameColor;
using gbaram_test::smallHybridMap;
using gbaram_test::TempDir;
using gbaram_test::writeFile;
namespace fs = std::filesystem;

namespace
{
void expectSameGrid(
	const mrpt::maps::COccupancyGridMap2D& a, const mrpt::maps::COccupancyGridMap2D& b)
{
	EXPECT_EQ(a.getSizeX(), b.getSizeX());
	EXPECT_EQ(a.getSizeY(), b.getSizeY());
	EXPECT_EQ(a.getResolution(), b.getResolution());
	EXPECT_EQ(a.getXMin(), b.getXMin());
	EXPECT_EQ(a.getYMin(), b.getYMin());
	EXPECT_TRUE(a.getRawMap() == b.getRawMap()) << "grid cells differ";
}

void expectSameTrajectory(const Trajectory& a, const Trajectory& b)
{
	ASSERT_EQ(a.size(), b.size());
	const double tol = 0.5e-6 + 1e-9;  // %.6f rounding
	std::size_t bad = 0;
	for (std::size_t i = 0; i < a.size(); i++)
		if (std::abs(a[i].t - b[i].t) > tol || std::abs(a[i].pose.x - b[i].pose.x) > tol ||
			std::abs(a[i].pose.y - b[i].pose.y) > tol ||
			std::abs(a[i].pose.phi - b[i].pose.phi) > tol)
			bad++;
	EXPECT_EQ(bad, 0u) << "poses differ beyond the printed precision";
}
}  // namespace

// ===================================================================== I/O

TEST(HybridMap, SaveLoadRoundTrip)
{
	const auto& run = loopRun();
	const HybridMap& m = run.map;
	ASSERT_GT(m.topology.numPlaces(), 20u);
	ASSERT_EQ(m.scan_places.size(), m.trajectory.size());
	ASSERT_GT(m.trajectory.size(), 1000u);

	TempDir tmp("hybrid");
	const std::string d1 = tmp.path("a"), d2 = tmp.path("b");
	saveHybridMap(d1, m);
	for (const auto& f : hybridMapFiles())
	{
		EXPECT_TRUE(fs::is_regular_file(fs::path(d1) / f)) << f;
		EXPECT_GT(fs::file_size(fs::path(d1) / f), 0u) << f;
	}
	std::size_t files = 0;
	for (const auto& e : fs::directory_iterator(d1))
	{
		files++;
		EXPECT_NE(e.path().filename().string().rfind(".tmp.", 0), 0u) << e.path();
	}
	EXPECT_EQ(files, 5u);

	const HybridMap back = loadHybridMap(d1);
	expectSameGrid(back.grid, m.grid);
	EXPECT_TRUE(back.topology == m.topology);
	EXPECT_EQ(back.topology.numPlaces(), m.topology.numPlaces());
	EXPECT_EQ(back.topology.numEdges(), m.topology.numEdges());
	expectSameTrajectory(back.trajectory, m.trajectory);
	EXPECT_EQ(back.scan_places, m.scan_places);

	// Saved again: the same GraphML and trajectory bytes.
	saveHybridMap(d2, back);
	EXPECT_EQ(readFile(d1 + "/topology.graphml"), readFile(d2 + "/topology.graphml"));
	EXPECT_EQ(readFile(d1 + "/trajectory.txt"), readFile(d2 + "/trajectory.txt"));
	EXPECT_EQ(readFile(d1 + "/topology.dot"), readFile(d2 + "/topology.dot"));

	// hybrid.png: hybridPicture's framing, every place a disc of the place
	// colour at its pixel, links in their colour between places.
	mrpt::img::CImage img;
	ASSERT_TRUE(img.loadFromFile(d1 + "/hybrid.png"));
	const auto pic = hybridPicture(m.grid, m.topology);
	EXPECT_EQ(img.getWidth(), pic.image().getWidth());
	EXPECT_EQ(img.getHeight(), pic.image().getHeight());
	EXPECT_LE(std::max(img.getWidth(), img.getHeight()), 2000u);
	const auto& px = pic.mapper();
	std::size_t placed = 0;
	for (std::size_t i = 0; i < m.topology.numPlaces(); i++)
	{
		const auto& p = m.topology.place(i);
		placed += sameColor(colorAt(img, px.px(p.x), px.py(p.y)), MapPicture::kPlace);
	}
	EXPECT_EQ(placed, m.topology.numPlaces());
	std::size_t linked = 0, long_links = 0;
	for (const auto& l : m.topology.edges())
	{
		const auto& a = m.topology.place(l.source);
		const auto& b = m.topology.place(l.target);
		if (std::hypot(a.x - b.x, a.y - b.y) < 12 * pic.metresPerPixel()) continue;
		long_links++;  // a midpoint clear of the place discs
		const int x = px.px(0.5 * (a.x + b.x)), y = px.py(0.5 * (a.y + b.y));
		linked += sameColor(colorAt(img, x, y), MapPicture::kLink) ||
			sameColor(colorAt(img, x, y), MapPicture::kPlace);
	}
	ASSERT_GT(long_links, 5u);
	EXPECT_GE(linked, long_links * 9 / 10);
}

TEST(HybridMap, PartialPlaceColumnRoundTrips)
{
	const HybridMap m = smallHybridMap();
	TempDir tmp("hybrid");
	saveHybridMap(tmp.path("m"), m);
	const std::string traj = readFile(tmp.path("m/trajectory.txt"));
	EXPECT_EQ(
		traj,
		"0.000000 0.000000 0.000000 0.000000 0\n"
		"1.000000 1.500000 0.000000 0.000000 1\n"
		"2.000000 3.000000 0.000000 0.500000\n");
	const HybridMap back = loadHybridMap(tmp.path("m"));
	expectSameGrid(back.grid, m.grid);
	EXPECT_NEAR(back.grid.getCell(3, 4), 0.0, 0.01);
	EXPECT_TRUE(back.topology == m.topology);
	expectSameTrajectory(back.trajectory, m.trajectory);
	EXPECT_EQ(back.scan_places, m.scan_places);

	HybridMap bad = m;
	bad.scan_places = {0, 1, 2, 0};
	EXPECT_THROW(saveHybridMap(tmp.path("bad"), bad), std::invalid_argument);
}

TEST(HybridMap, WriteMapFolderWritesTheHybridMap)
{
	const auto& run = loopRun();
	TempDir tmp("hybrid");
	const auto written = writeMapFolder(tmp.path("out"), *run.builder, RunSummary(), "");
	for (const auto& f : hybridMapFiles())
		EXPECT_NE(
			std::find(written.begin(), written.end(), (fs::path(tmp.path("out")) / f).string()),
			written.end())
			<< f;
	EXPECT_EQ(written.size(), 14u);
	for (const auto& f : written) EXPECT_TRUE(fs::is_regular_file(f)) << f;
	const HybridMap back = loadHybridMap(tmp.path("out"));
	expectSameGrid(back.grid, run.map.grid);
	EXPECT_TRUE(back.topology == run.map.topology);
	EXPECT_EQ(back.scan_places, run.map.scan_places);
	expectSameTrajectory(back.trajectory, run.map.trajectory);

	// grid.png and trajectory.png: cropped and scaled like their pictures,
	// much smaller than the whole grid; the path's start and end marked.
	const auto& grid = run.builder->grid();
	const auto& traj = run.builder->trajectory();
	const auto pic = trajectoryPicture(grid, traj);
	for (const char* f : {"grid.png", "trajectory.png"})
	{
		mrpt::img::CImage img;
		ASSERT_TRUE(img.loadFromFile(tmp.path("out/") + f)) << f;
		EXPECT_EQ(img.getWidth(), pic.image().getWidth()) << f;
		EXPECT_LE(std::max(img.getWidth(), img.getHeight()), 2000u) << f;
		if (std::string(f) != "trajectory.png") continue;
		const auto& m = pic.mapper();
		const auto& a = traj.front().pose;
		const auto& b = traj.back().pose;
		EXPECT_TRUE(sameColor(colorAt(img, m.px(b.x), m.py(b.y)), MapPicture::kEnd));
		// A loop ends near its start: the start's larger disc shows around
		// the end's, within 7 px of the start.
		int green = 0;
		for (int dy = -7; dy <= 7; dy++)
			for (int dx = -7; dx <= 7; dx++)
				if (dx * dx + dy * dy <= 49)
					green += sameColor(
						colorAt(img, m.px(a.x) + dx, m.py(a.y) + dy), MapPicture::kStart);
		EXPECT_GT(green, 20) << "start not marked";
	}
}

TEST(HybridMap, WriteMapFolderWritesTheExports)
{
	const auto& run = loopRun();
	TempDir tmp("hybrid");
	const std::string d = tmp.path("out");
	const auto written = writeMapFolder(d, *run.builder, RunSummary(), "");
	for (const char* f : {"map.pgm", "map.yaml", "trajectory.tum", "map.3Dscene"})
		EXPECT_NE(
			std::find(written.begin(), written.end(), (fs::path(d) / f).string()), written.end())
			<< f;
	// The ROS map has the grid's geometry.
	mrpt::maps::COccupancyGridMap2D ros;
	ASSERT_TRUE(ros.loadFromROSMapServerYAML(d + "/map.yaml"));
	EXPECT_EQ(ros.getSizeX(), run.map.grid.getSizeX());
	EXPECT_EQ(ros.getSizeY(), run.map.grid.getSizeY());
	EXPECT_NEAR(ros.getXMin(), run.map.grid.getXMin(), 1e-4);
	EXPECT_NEAR(ros.getYMin(), run.map.grid.getYMin(), 1e-4);
	// trajectory.tum: the header line and one line per pose of trajectory.txt.
	const std::string tum = readFile(d + "/trajectory.tum");
	EXPECT_EQ(
		static_cast<std::size_t>(std::count(tum.begin(), tum.end(), '\n')),
		run.map.trajectory.size() + 1);
	// map.3Dscene: a segment per pair of poses, a sphere per place.
	mrpt::opengl::COpenGLScene scene;
	ASSERT_TRUE(scene.loadFromFile(d + "/map.3Dscene"));
	const auto path = std::dynamic_pointer_cast<mrpt::opengl::CSetOfLines>(scene.getByName("path"));
	const auto places = std::dynamic_pointer_cast<mrpt::opengl::CSetOfObjects>(
		scene.getByName("places"));
	ASSERT_TRUE(path && places);
	EXPECT_EQ(path->getLineCount(), run.map.trajectory.size() - 1);
	EXPECT_EQ(places->size(), run.map.topology.numPlaces());
	EXPECT_GT(places->size(), 3u);
}

TEST(HybridMap, LoadErrorsNameFileAndLine)
{
	TempDir tmp("hybrid");
	const std::string d = tmp.path("m");
	saveHybridMap(d, smallHybridMap());
	const std::string traj = d + "/trajectory.txt";
	const std::string good = readFile(traj);

	auto loadMsg = [&](const std::string& dir) { return errorOf([&] { loadHybridMap(dir); }); };
	auto expectOneLine = [](const std::string& msg, const std::string& part) {
		EXPECT_NE(msg.find(part), std::string::npos) << "message: " << msg;
		EXPECT_EQ(msg.find('\n'), std::string::npos) << "message: " << msg;
	};

	expectOneLine(loadMsg(tmp.path("nope")), tmp.path("nope"));

	struct Case
	{
		const char* text;
		const char* part;
	};
	for (const Case& c : std::initializer_list<Case>{
			 {"0 0 0 0 0\n1 1 x 0 1\n", "trajectory.txt:2:"},
			 {"0 0 0 0 0\n1 1 0 0 1.5\n", "trajectory.txt:2:"},
			 {"0 0 0 0 7\n", "trajectory.txt:1:"},	// no place 7
			 {"0 0 0 0 -2\n", "trajectory.txt:1:"},
			 {"0 0 0\n", "trajectory.txt:1:"},
			 {"0 0 0 0 0 0\n", "trajectory.txt:1:"},
			 {"# c\n0 0 0 0\n1 0 0 0 1\n", "trajectory.txt:3:"},  // places must come first
			 {"1 0 0 0 0\n0 0 0 0 1\n", "trajectory.txt:2:"},  // time backwards
			 {"0 nan 0 0 0\n", "trajectory.txt:1:"}})
	{
		writeFile(traj, c.text);
		expectOneLine(loadMsg(d), c.part);
	}
	// comments, blank lines and CRLF are fine; -1 is "no place yet"
	writeFile(traj, "# t x y theta place\n\n0 0 0 0 -1\r\n1 1 0 0 2\n2 1 0 0\n");
	const HybridMap ok = loadHybridMap(d);
	EXPECT_EQ(ok.scan_places, (std::vector<long>{-1, 2}));
	EXPECT_EQ(ok.trajectory.size(), 3u);
	writeFile(traj, good);

	writeFile(d + "/topology.graphml", "<graphml><oops");
	expectOneLine(loadMsg(d), "topology.graphml");
	fs::remove(d + "/topology.graphml");
	expectOneLine(loadMsg(d), "topology.graphml");

	saveHybridMap(d, smallHybridMap());
	writeFile(d + "/grid.gridmap.gz", "not a gzip file at all");
	expectOneLine(loadMsg(d), "grid.gridmap.gz");
	fs::remove(d + "/grid.gridmap.gz");
	expectOneLine(loadMsg(d), "grid.gridmap.gz");
}
