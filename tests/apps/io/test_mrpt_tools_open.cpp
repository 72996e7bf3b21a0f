/* What the README says other tools open, opened by those tools: one short
 * gbaram-slam run on MRPT's SENA log, then
 *   - MRPT's observations2map rebuilds a map from map.simplemap, and the
 *     points it rebuilds fall on walls of our grid.gridmap.gz;
 *   - MRPT's ros-map-yaml2mrpt converts map.yaml + map.pgm back into a grid
 *     with our grid's geometry and cell classes;
 *   - NetworkX reads topology.graphml with the places and links of the run.
 * Each test skips, with the package to install, when its tool is missing
 * (tools/setup.sh installs mrpt-apps and python3-networkx). rawlog-edit
 * reading --out-rawlog is checked in test_rawlog_out, Graphviz drawing
 * topology.dot in test_topology_io, COpenGLScene (SceneViewer3D's loader)
 * reading map.3Dscene in test_map_exports. */
#include <Program.h>
#include <TempDir.h>
#include <TestData.h>
#include <gbaram_apps/io/HybridMap.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using gbaram_test::runProgram;
using gbaram_test::TempDir;

namespace
{
bool have(const std::string& cmd)
{
	return std::system(("command -v " + cmd + " > /dev/null 2>&1").c_str()) == 0;
}

/** One gbaram-slam run shared by the tests of this file. */
class MrptToolsOpen : public ::testing::Test
{
   protected:
	static void SetUpTestSuite()
	{
		tmp_ = std::make_unique<TempDir>("toolsopen");
		const std::string sena = gbaram_test::senaRawlog();
		if (!gbaram_test::fileExists(sena)) return;
		const auto r = runProgram(
			gbaram_test::programPath("apps/gbaram-slam"),
			{"--quiet", "--max-scans", "200", "--out", out(),
			 gbaram_test::configDir() + "/gbaram-slam.ini", sena},
			tmp_->dir.string());
		ran_ = r.code == 0;
		if (!ran_) err_ = r.err;
	}
	static void TearDownTestSuite() { tmp_.reset(); }
	void SetUp() override
	{
		if (!gbaram_test::fileExists(gbaram_test::senaRawlog()))
			GTEST_SKIP() << "no " << gbaram_test::senaRawlog() << " (package mrpt-common)";
		ASSERT_TRUE(ran_) << "gbaram-slam failed: " << err_;
	}
	static std::string out() { return tmp_->path("out"); }
	static std::string outFile(const std::string& name) { return out() + "/" + name; }

	static std::unique_ptr<TempDir> tmp_;
	static bool ran_;
	static std::string err_;
};
std::unique_ptr<TempDir> MrptToolsOpen::tmp_;
bool MrptToolsOpen::ran_ = false;
std::string MrptToolsOpen::err_;

bool isOccupiedNear(const mrpt::maps::COccupancyGridMap2D& g, double x, double y)
{
	const int cx = g.x2idx(x), cy = g.y2idx(y);
	for (int dy = -1; dy <= 1; dy++)
		for (int dx = -1; dx <= 1; dx++)
		{
			const int ix = cx + dx, iy = cy + dy;
			if (ix < 0 || iy < 0 || ix >= static_cast<int>(g.getSizeX()) ||
				iy >= static_cast<int>(g.getSizeY()))
				continue;
			if (g.getCell(ix, iy) < 0.35f) return true;
		}
	return false;
}
}  // namespace

TEST_F(MrptToolsOpen, Observations2mapRebuildsTheSimplemapOntoOurWalls)
{
	if (!have("observations2map")) GTEST_SKIP() << "observations2map not installed (mrpt-apps)";
	// icp-slam's own INI: its [MappingApplication] maps are a points map.
	const std::string ini = "/usr/share/mrpt/config_files/icp-slam/icp-slam_demo_classic.ini";
	if (!gbaram_test::fileExists(ini)) GTEST_SKIP() << "no " << ini << " (mrpt-common)";
	const std::string prefix = tmp_->path("o2m");
	const auto r = runProgram(
		"observations2map", {ini, outFile("map.simplemap"), prefix}, tmp_->dir.string());
	ASSERT_EQ(r.code, 0) << r.out << r.err;
	std::ifstream pts(prefix + "_mrpt__maps__CSimplePointsMap_00.txt");
	ASSERT_TRUE(pts.good()) << "observations2map wrote no points map:\n" << r.out;
	const auto grid = gbaram_apps::loadGridFile(outFile("grid.gridmap.gz"));
	std::size_t n = 0, onWall = 0;
	double x, y, z;
	while (pts >> x >> y >> z)
	{
		n++;
		if (isOccupiedNear(grid, x, y)) onWall++;
	}
	ASSERT_GT(n, 1000u) << "too few points rebuilt";
	// The keyframes' scans, placed at our poses by MRPT, land on our walls.
	EXPECT_GT(static_cast<double>(onWall) / static_cast<double>(n), 0.9)
		<< onWall << " of " << n << " rebuilt points on occupied cells";
}

TEST_F(MrptToolsOpen, RosMapYaml2mrptReadsMapYamlBackIntoOurGrid)
{
	if (!have("ros-map-yaml2mrpt")) GTEST_SKIP() << "ros-map-yaml2mrpt not installed (mrpt-apps)";
	const std::string copy = tmp_->path("ros");
	fs::create_directories(copy);
	fs::copy_file(outFile("map.yaml"), copy + "/map.yaml");
	fs::copy_file(outFile("map.pgm"), copy + "/map.pgm");
	// The tool writes map.gridmap.gz into the folder it runs in.
	const int rc = std::system(
		("cd " + gbaram_test::shellQuoted(copy) +
		 " && ros-map-yaml2mrpt -q -w -i map.yaml > tool.log 2>&1 < /dev/null")
			.c_str());
	ASSERT_EQ(rc, 0) << gbaram_test::readFile(copy + "/tool.log");
	const auto back = gbaram_apps::loadGridFile(copy + "/map.gridmap.gz");
	const auto ours = gbaram_apps::loadGridFile(outFile("grid.gridmap.gz"));
	ASSERT_EQ(back.getSizeX(), ours.getSizeX());
	ASSERT_EQ(back.getSizeY(), ours.getSizeY());
	EXPECT_NEAR(back.getResolution(), ours.getResolution(), 1e-6);
	EXPECT_NEAR(back.getXMin(), ours.getXMin(), 1e-3);
	EXPECT_NEAR(back.getYMin(), ours.getYMin(), 1e-3);
	auto cls = [](float free) { return free < 0.35f ? 0 : (free > 0.804f ? 2 : 1); };
	std::size_t same = 0, occupied = 0;
	for (unsigned iy = 0; iy < ours.getSizeY(); iy++)
		for (unsigned ix = 0; ix < ours.getSizeX(); ix++)
		{
			const int a = cls(ours.getCell(ix, iy)), b = cls(back.getCell(ix, iy));
			if (a == b) same++;
			if (a == 0) occupied++;
		}
	ASSERT_GT(occupied, 100u);
	EXPECT_GT(static_cast<double>(same) / (ours.getSizeX() * ours.getSizeY()), 0.99);
}

TEST_F(MrptToolsOpen, NetworkxReadsTopologyGraphml)
{
	if (std::system("/usr/bin/python3 -c 'import networkx' > /dev/null 2>&1") != 0)
		GTEST_SKIP() << "python3 networkx not installed (python3-networkx)";
	const auto map = gbaram_apps::loadHybridMap(out());
	const auto r = runProgram(
		"/usr/bin/python3",
		{"-c",
		 "import sys, networkx as nx\n"
		 "g = nx.read_graphml(sys.argv[1])\n"
		 "xs = [float(d['x']) for _, d in g.nodes(data=True)]\n"
		 "print(g.number_of_nodes(), g.number_of_edges(), round(sum(xs), 6))\n",
		 outFile("topology.graphml")},
		tmp_->dir.string());
	ASSERT_EQ(r.code, 0) << r.err;
	std::istringstream in(r.out);
	std::size_t nodes = 0, edges = 0;
	double sumX = 0;
	ASSERT_TRUE(in >> nodes >> edges >> sumX) << r.out;
	ASSERT_GT(map.topology.numPlaces(), 2u);
	EXPECT_EQ(nodes, map.topology.numPlaces());
	EXPECT_EQ(edges, map.topology.numEdges());
	double ours = 0;
	for (std::size_t i = 0; i < map.topology.numPlaces(); i++) ours += map.topology.place(i).x;
	EXPECT_NEAR(sumX, ours, 1e-4);
}
