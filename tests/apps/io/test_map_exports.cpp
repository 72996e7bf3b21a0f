// The map exports (MapExports.h): map.pgm + map.yaml read back by MRPT's
// own ROS map_server loader, the pixel a known cell lands on, trajectory.tum
// parsed back and compared with trajectory.txt, and map.3Dscene loaded with
// COpenGLScene::loadFromFile. The folder of a run: test_hybrid_map.cpp.
#include <ErrorOf.h>
#include <HybridMaps.h>
#include <TempDir.h>
#include <gbaram_apps/io/MapExports.h>
#include <gbaram_apps/io/RosMapExport.h>
#include <gbaram_apps/io/SceneExport.h>
#include <gbaram_apps/io/TrajectoryFile.h>
#include <gbaram_apps/io/TumTrajectory.h>
#include <gtest/gtest.h>
#include <mrpt/containers/yaml.h>
#include <mrpt/math/wrap2pi.h>
#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/opengl/CSetOfLines.h>
#include <mrpt/opengl/CSetOfObjects.h>
#include <mrpt/opengl/CSphere.h>
#include <mrpt/opengl/CText.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

using namespace gbaram_apps;
using gbaram_test::readFile;
using gbaram_test::smallHybridMap;
using gbaram_test::TempDir;
namespace fs = std::filesystem;

namespace
{
enum class Cls
{
	Free,
	Unknown,
	Occupied
};

/** The class map_server gives a cell of occupancy 1 - freeness, by the
 * thresholds of the ROS wiki (occupied above 0.65, free below 0.196). */
Cls expectedClass(float freeness)
{
	const double occ = 1.0 - freeness;
	if (occ > 0.65) return Cls::Occupied;
	if (occ < 0.196) return Cls::Free;
	return Cls::Unknown;
}

/** The class of a cell of a grid MRPT loaded in trinary mode (0, 1, 0.5). */
Cls loadedClass(float v)
{
	if (v < 0.1f) return Cls::Occupied;
	if (v > 0.9f) return Cls::Free;
	EXPECT_NEAR(v, 0.5f, 0.05f);
	return Cls::Unknown;
}

/** A grid not at the origin, not square, with cells of every class and
 * cells next to both thresholds. */
mrpt::maps::COccupancyGridMap2D testGrid()
{
	mrpt::maps::COccupancyGridMap2D g(-1.2f, 4.8f, -0.6f, 3.4f, 0.1f);
	const float values[] = {0.0f, 0.1f, 0.3f, 0.37f, 0.5f, 0.78f, 0.83f, 0.95f, 1.0f};
	for (unsigned y = 0; y < g.getSizeY(); y++)
		for (unsigned x = 0; x < g.getSizeX(); x++)
			if ((x + 3 * y) % 4 != 0)
				g.setCell(static_cast<int>(x), static_cast<int>(y), values[(x * 7 + y) % 9]);
	return g;
}

/** A binary PGM (P5, maxval 255, '#' comment lines): width, height, pixels. */
struct Pgm
{
	unsigned w = 0, h = 0;
	std::string pixels;
	unsigned char at(unsigned row, unsigned col) const
	{
		return static_cast<unsigned char>(pixels.at(static_cast<std::size_t>(row) * w + col));
	}
};

Pgm parsePgm(const std::string& bytes)
{
	std::istringstream in(bytes);
	std::vector<std::string> tokens;
	std::string tok;
	while (tokens.size() < 4 && in >> tok)
	{
		if (tok[0] == '#')
		{
			std::getline(in, tok);
			continue;
		}
		tokens.push_back(tok);
	}
	Pgm p;
	EXPECT_EQ(tokens.size(), 4u);
	if (tokens.size() < 4) return p;
	EXPECT_EQ(tokens[0], "P5");
	EXPECT_EQ(tokens[3], "255");
	p.w = static_cast<unsigned>(std::stoul(tokens[1]));
	p.h = static_cast<unsigned>(std::stoul(tokens[2]));
	in.get();  // the one whitespace after maxval
	p.pixels = bytes.substr(static_cast<std::size_t>(in.tellg()));
	EXPECT_EQ(p.pixels.size(), static_cast<std::size_t>(p.w) * p.h);
	return p;
}

/** A trajectory with headings all around the circle. */
mrpt_gbaram::Trajectory turningTrajectory()
{
	mrpt_gbaram::Trajectory t;
	for (int i = 0; i < 40; i++)
	{
		const double th = mrpt::math::wrapToPi(-3.1 + 0.37 * i);
		t.push_back({1.6e9 + 0.1 * i + 1e-7, {0.1 * i - 2.0 / 3.0, std::sin(0.3 * i), th}});
	}
	t.push_back({1.6e9 + 5, {1, 2, M_PI}});
	return t;
}
}  // namespace

// ================================================================== ROS map

TEST(RosMapExport, MrptsLoaderReadsBackEveryCellsClassAndTheGeometry)
{
	TempDir tmp("rosmap");
	const auto grid = testGrid();
	const auto paths = writeRosMap(tmp.dir.string(), grid);
	ASSERT_EQ(paths, (std::vector<std::string>{tmp.path("map.pgm"), tmp.path("map.yaml")}));

	mrpt::maps::COccupancyGridMap2D back;
	ASSERT_TRUE(back.loadFromROSMapServerYAML(tmp.path("map.yaml")));
	EXPECT_FLOAT_EQ(back.getResolution(), grid.getResolution());
	EXPECT_NEAR(back.getXMin(), grid.getXMin(), 1e-5);
	EXPECT_NEAR(back.getYMin(), grid.getYMin(), 1e-5);
	EXPECT_NEAR(back.getXMax(), grid.getXMax(), 1e-4);
	EXPECT_NEAR(back.getYMax(), grid.getYMax(), 1e-4);
	ASSERT_EQ(back.getSizeX(), grid.getSizeX());
	ASSERT_EQ(back.getSizeY(), grid.getSizeY());

	std::size_t wrong = 0, counts[3] = {0, 0, 0};
	for (int y = 0; y < static_cast<int>(grid.getSizeY()); y++)
		for (int x = 0; x < static_cast<int>(grid.getSizeX()); x++)
		{
			const Cls want = expectedClass(grid.getCell(x, y));
			counts[static_cast<int>(want)]++;
			if (loadedClass(back.getCell(x, y)) != want) wrong++;
		}
	EXPECT_EQ(wrong, 0u);
	for (const auto c : counts) EXPECT_GT(c, 100u) << "every class is tested";
}

TEST(RosMapExport, YamlHasMapServersKeys)
{
	TempDir tmp("rosmap");
	const auto grid = testGrid();
	writeRosMap(tmp.dir.string(), grid);
	const auto y = mrpt::containers::yaml::FromFile(tmp.path("map.yaml"));
	EXPECT_EQ(y["image"].as<std::string>(), "map.pgm");
	EXPECT_NEAR(y["resolution"].as<double>(), 0.1, 1e-7);
	const auto origin = y["origin"].toStdVector<double>();
	ASSERT_EQ(origin.size(), 3u);
	EXPECT_NEAR(origin[0], -1.2, 1e-6);
	EXPECT_NEAR(origin[1], -0.6, 1e-6);
	EXPECT_EQ(origin[2], 0.0);
	EXPECT_EQ(y["negate"].as<int>(), 0);
	EXPECT_DOUBLE_EQ(y["occupied_thresh"].as<double>(), 0.65);
	EXPECT_DOUBLE_EQ(y["free_thresh"].as<double>(), 0.196);
	EXPECT_EQ(y["mode"].as<std::string>(), "trinary");
}

TEST(RosMapExport, AWallCellLandsOnItsPixelRowZeroAtTheTop)
{
	// 60 x 40 cells of 0.1 m from (-1, -1): all unknown but one occupied
	// cell at (2.05, 1.25) and one free cell in the top-left corner.
	mrpt::maps::COccupancyGridMap2D g(-1, 5, -1, 3, 0.1f);
	ASSERT_EQ(g.getSizeX(), 60u);
	ASSERT_EQ(g.getSizeY(), 40u);
	g.setPos(2.05, 1.25, 0.0f);	 // cell (30, 22)
	g.setPos(-0.95, 2.95, 1.0f);  // cell (0, 39): the top-left corner
	const Pgm p = parsePgm(rosMapPgm(g));
	ASSERT_EQ(p.w, 60u);
	ASSERT_EQ(p.h, 40u);
	EXPECT_EQ(p.at(40 - 1 - 22, 30), 0);
	EXPECT_EQ(p.at(0, 0), 254);
	std::size_t others = 0;
	for (unsigned r = 0; r < p.h; r++)
		for (unsigned c = 0; c < p.w; c++)
			if (!(r == 17 && c == 30) && !(r == 0 && c == 0) && p.at(r, c) != 205) others++;
	EXPECT_EQ(others, 0u) << "every other pixel is unknown (205)";
	EXPECT_EQ(rosPixel(0.2f), kRosPixelOccupied);
	EXPECT_EQ(rosPixel(0.5f), kRosPixelUnknown);
	EXPECT_EQ(rosPixel(0.9f), kRosPixelFree);
}

// =============================================================== trajectory

TEST(TumTrajectory, ParsedBackItMatchesTrajectoryTxt)
{
	TempDir tmp("tum");
	const auto traj = turningTrajectory();
	writeTumTrajectory(tmp.path("t.tum"), traj);
	writeTrajectoryFile(tmp.path("t.txt"), traj);
	const auto txt = readTrajectoryFile(tmp.path("t.txt")).trajectory;
	ASSERT_EQ(txt.size(), traj.size());

	std::istringstream in(readFile(tmp.path("t.tum")));
	std::string line;
	std::getline(in, line);
	EXPECT_EQ(line.rfind("# ", 0), 0u) << "a '#' header comment first";
	std::size_t i = 0;
	while (std::getline(in, line))
	{
		SCOPED_TRACE(line);
		ASSERT_LT(i, txt.size());
		std::istringstream f(line);
		std::vector<double> v;
		std::string tok;
		while (f >> tok) v.push_back(std::strtod(tok.c_str(), nullptr));
		ASSERT_EQ(v.size(), 8u);
		EXPECT_NEAR(v[0], txt[i].t, 1e-6);
		EXPECT_NEAR(v[1], txt[i].pose.x, 1e-6);
		EXPECT_NEAR(v[2], txt[i].pose.y, 1e-6);
		EXPECT_EQ(v[3], 0.0);
		EXPECT_EQ(v[4], 0.0);
		EXPECT_EQ(v[5], 0.0);
		EXPECT_NEAR(std::hypot(v[6], v[7]), 1.0, 1e-12);
		const double yaw = 2 * std::atan2(v[6], v[7]);
		EXPECT_NEAR(mrpt::math::wrapToPi(yaw - txt[i].pose.phi), 0.0, 1e-6);
		// Full precision: the doubles themselves, not 6 decimals.
		EXPECT_EQ(v[0], traj[i].t);
		EXPECT_EQ(v[1], traj[i].pose.x);
		EXPECT_EQ(v[2], traj[i].pose.y);
		i++;
	}
	EXPECT_EQ(i, traj.size());
}

TEST(TumTrajectory, EmptyTrajectoryIsTheHeaderAlone)
{
	const std::string s = tumTrajectoryText({});
	EXPECT_EQ(s.rfind("# ", 0), 0u);
	EXPECT_EQ(s.find('\n'), s.size() - 1);
}

// ==================================================================== scene

namespace
{
template <class T>
typename T::Ptr named(mrpt::opengl::COpenGLScene& s, const std::string& name)
{
	auto o = std::dynamic_pointer_cast<T>(s.getByName(name));
	EXPECT_TRUE(o) << "no " << name << " of the expected class";
	return o;
}

mrpt::math::TSegment3D segment(const mrpt::opengl::CSetOfLines& lines, std::size_t i)
{
	return *(lines.begin() + static_cast<std::ptrdiff_t>(i));
}
}  // namespace

TEST(SceneExport, LoadedBackItHoldsTheNamedObjects)
{
	TempDir tmp("scene");
	const HybridMap m = smallHybridMap();
	writeMapScene(tmp.path("map.3Dscene"), m);
	mrpt::opengl::COpenGLScene scene;
	ASSERT_TRUE(scene.loadFromFile(tmp.path("map.3Dscene")));

	const auto grid = named<mrpt::opengl::CSetOfObjects>(scene, "grid");
	const auto path = named<mrpt::opengl::CSetOfLines>(scene, "path");
	const auto links = named<mrpt::opengl::CSetOfLines>(scene, "links");
	const auto places = named<mrpt::opengl::CSetOfObjects>(scene, "places");
	const auto ids = named<mrpt::opengl::CSetOfObjects>(scene, "place_ids");
	ASSERT_TRUE(grid && path && links && places && ids);
	EXPECT_GT(grid->size(), 0u);

	ASSERT_EQ(path->getLineCount(), m.trajectory.size() - 1);
	for (std::size_t i = 0; i + 1 < m.trajectory.size(); i++)
	{
		const auto s = segment(*path, i);
		EXPECT_NEAR(s.point1.x, m.trajectory[i].pose.x, 1e-6);
		EXPECT_NEAR(s.point2.x, m.trajectory[i + 1].pose.x, 1e-6);
		EXPECT_NEAR(s.point2.y, m.trajectory[i + 1].pose.y, 1e-6);
	}
	const auto edges = m.topology.edges();
	ASSERT_EQ(links->getLineCount(), edges.size());
	for (std::size_t i = 0; i < edges.size(); i++)
	{
		const auto s = segment(*links, i);
		EXPECT_NEAR(s.point1.x, m.topology.place(edges[i].source).x, 1e-6);
		EXPECT_NEAR(s.point2.x, m.topology.place(edges[i].target).x, 1e-6);
		EXPECT_NEAR(s.point2.y, m.topology.place(edges[i].target).y, 1e-6);
	}

	ASSERT_EQ(places->size(), m.topology.numPlaces());
	ASSERT_EQ(ids->size(), m.topology.numPlaces());
	std::size_t i = 0;
	for (const auto& o : *places)
	{
		ASSERT_TRUE(std::dynamic_pointer_cast<mrpt::opengl::CSphere>(o));
		EXPECT_EQ(o->getName(), "place " + std::to_string(i));
		EXPECT_NEAR(o->getPoseX(), m.topology.place(i).x, 1e-6);
		EXPECT_NEAR(o->getPoseY(), m.topology.place(i).y, 1e-6);
		i++;
	}
	i = 0;
	for (const auto& o : *ids)
	{
		const auto t = std::dynamic_pointer_cast<mrpt::opengl::CText>(o);
		ASSERT_TRUE(t);
		EXPECT_EQ(t->getString(), std::to_string(i++));
	}
}

TEST(SceneExport, OnePoseNoPlacesIsAnEmptyPathAndNoSpheres)
{
	HybridMap m;
	m.grid = mrpt::maps::COccupancyGridMap2D(0, 2, 0, 2, 0.1f);
	m.trajectory = {{0.0, {1, 1, 0}}};
	const auto scene = mapScene(m);
	const auto path = named<mrpt::opengl::CSetOfLines>(*scene, "path");
	const auto places = named<mrpt::opengl::CSetOfObjects>(*scene, "places");
	ASSERT_TRUE(path && places);
	EXPECT_EQ(path->getLineCount(), 0u);
	EXPECT_EQ(places->size(), 0u);
}

// ================================================================= by format

TEST(MapExports, FormatsWriteTheirFilesOnce)
{
	TempDir tmp("exports");
	const HybridMap m = smallHybridMap();
	const auto w = writeExports(
		tmp.dir.string(), m, {ExportFormat::Tum, ExportFormat::Ros, ExportFormat::Tum});
	EXPECT_EQ(
		w,
		(std::vector<std::string>{
			tmp.path("trajectory.tum"), tmp.path("map.pgm"), tmp.path("map.yaml")}));
	EXPECT_FALSE(fs::exists(tmp.path("map.3Dscene")));
	std::vector<std::string> names;
	for (const auto f : allExportFormats())
	{
		EXPECT_EQ(parseExportFormat(exportFormatName(f)), f);
		for (const auto& n : exportFiles(f)) names.push_back(n);
	}
	EXPECT_EQ(
		names, (std::vector<std::string>{"map.pgm", "map.yaml", "trajectory.tum", "map.3Dscene"}));
	EXPECT_NE(
		gbaram_test::errorOf<std::invalid_argument>([] { parseExportFormat("png"); }).find("png"),
		std::string::npos);
}
