// gbaram-export (ExportApp): the real program on a map folder written by
// saveHybridMap, what it writes for each --format, --out, and the one-line
// errors for a missing file (exit 1) and a bad command line (exit 2).
#include <HybridMaps.h>
#include <Program.h>
#include <TempDir.h>
#include <gbaram_apps/export/ExportApp.h>
#include <gbaram_apps/io/HybridMap.h>
#include <gbaram_apps/io/TrajectoryFile.h>
#include <gtest/gtest.h>
#include <mrpt/opengl/COpenGLScene.h>
#include <mrpt/opengl/CSetOfLines.h>
#include <mrpt/opengl/CSetOfObjects.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

using namespace gbaram_apps;
using gbaram_test::ProgramResult;
using gbaram_test::readFile;
using gbaram_test::smallHybridMap;
using gbaram_test::TempDir;
namespace fs = std::filesystem;

namespace
{
const std::string kProgram = "apps/gbaram-export";

/** Runs gbaram-export with `args` (scratch files in `tmp`). */
ProgramResult exportRun(const TempDir& tmp, const std::vector<std::string>& args)
{
	return gbaram_test::runProgram(gbaram_test::programPath(kProgram), args, tmp.dir.string());
}

bool built()
{
	return gbaram_test::fileExists(gbaram_test::programPath(kProgram));
}

/** The names of the export files in `dir`. */
std::vector<std::string> exportsIn(const std::string& dir)
{
	std::vector<std::string> found;
	for (const char* f : {"map.pgm", "map.yaml", "trajectory.tum", "map.3Dscene"})
		if (fs::exists(fs::path(dir) / f)) found.push_back(f);
	return found;
}

/** The lines of `text`. */
std::vector<std::string> linesOf(const std::string& text)
{
	std::vector<std::string> lines;
	std::size_t at = 0;
	for (auto nl = text.find('\n'); nl != std::string::npos; nl = text.find('\n', at))
	{
		lines.push_back(text.substr(at, nl - at));
		at = nl + 1;
	}
	if (at < text.size()) lines.push_back(text.substr(at));
	return lines;
}

void expectOneErrorLine(const ProgramResult& r, int code, const std::string& part)
{
	EXPECT_EQ(r.code, code) << r.err;
	EXPECT_EQ(r.err.rfind("gbaram-export: error: ", 0), 0u) << r.err;
	EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
	EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
}
}  // namespace

TEST(ExportApp, AllWritesEveryExportIntoTheMapFolder)
{
	if (!built()) GTEST_SKIP() << "gbaram-export not built";
	TempDir tmp("export");
	const std::string d = tmp.path("m");
	const HybridMap m = smallHybridMap();
	saveHybridMap(d, m);
	const auto r = exportRun(tmp, {d, "--format", "all"});
	ASSERT_EQ(r.code, 0) << r.err;
	EXPECT_EQ(r.err, "");
	EXPECT_EQ(
		linesOf(r.out),
		(std::vector<std::string>{
			d + "/map.pgm", d + "/map.yaml", d + "/trajectory.tum", d + "/map.3Dscene"}));

	mrpt::maps::COccupancyGridMap2D ros;
	ASSERT_TRUE(ros.loadFromROSMapServerYAML(d + "/map.yaml"));
	EXPECT_EQ(ros.getSizeX(), m.grid.getSizeX());
	EXPECT_EQ(ros.getSizeY(), m.grid.getSizeY());
	EXPECT_LT(ros.getCell(3, 4), 0.1f) << "the occupied cell of the small map";

	const auto tum = linesOf(readFile(d + "/trajectory.tum"));
	ASSERT_EQ(tum.size(), m.trajectory.size() + 1);
	EXPECT_EQ(tum[0][0], '#');

	mrpt::opengl::COpenGLScene scene;
	ASSERT_TRUE(scene.loadFromFile(d + "/map.3Dscene"));
	const auto path = std::dynamic_pointer_cast<mrpt::opengl::CSetOfLines>(scene.getByName("path"));
	const auto places = std::dynamic_pointer_cast<mrpt::opengl::CSetOfObjects>(
		scene.getByName("places"));
	ASSERT_TRUE(path && places);
	EXPECT_EQ(path->getLineCount(), m.trajectory.size() - 1);
	EXPECT_EQ(places->size(), m.topology.numPlaces());
}

TEST(ExportApp, FormatsListedOrRepeatedAndOutFolder)
{
	if (!built()) GTEST_SKIP() << "gbaram-export not built";
	TempDir tmp("export");
	const std::string d = tmp.path("m");
	saveHybridMap(d, smallHybridMap());
	auto r = exportRun(tmp, {d, "--format", "tum"});
	ASSERT_EQ(r.code, 0) << r.err;
	EXPECT_EQ(exportsIn(d), (std::vector<std::string>{"trajectory.tum"}));

	const std::string out = tmp.path("elsewhere/deeper");
	r = exportRun(tmp, {d, "--format=ros", "--format", "3dscene", "--out", out});
	ASSERT_EQ(r.code, 0) << r.err;
	EXPECT_EQ(exportsIn(out), (std::vector<std::string>{"map.pgm", "map.yaml", "map.3Dscene"}));
	EXPECT_EQ(exportsIn(d), (std::vector<std::string>{"trajectory.tum"})) << "MAPDIR untouched";

	const std::string out2 = tmp.path("listed");
	r = exportRun(tmp, {d, "--format", "ros,tum,ros", "--out=" + out2});
	ASSERT_EQ(r.code, 0) << r.err;
	EXPECT_EQ(linesOf(r.out).size(), 3u) << r.out;
	EXPECT_EQ(exportsIn(out2), (std::vector<std::string>{"map.pgm", "map.yaml", "trajectory.tum"}));
}

TEST(ExportApp, AMissingFileIsOneLineNamingItExit1)
{
	if (!built()) GTEST_SKIP() << "gbaram-export not built";
	TempDir tmp("export");
	const std::string d = tmp.path("m");
	saveHybridMap(d, smallHybridMap());
	fs::remove(d + "/trajectory.txt");
	auto r = exportRun(tmp, {d, "--format", "tum"});
	expectOneErrorLine(r, 1, d + "/trajectory.txt");
	r = exportRun(tmp, {d, "--format", "3dscene"});
	expectOneErrorLine(r, 1, d + "/trajectory.txt");
	EXPECT_TRUE(exportsIn(d).empty()) << "nothing written on an error";
	// ros needs the grid alone.
	r = exportRun(tmp, {d, "--format", "ros"});
	EXPECT_EQ(r.code, 0) << r.err;

	fs::remove(d + "/grid.gridmap.gz");
	r = exportRun(tmp, {d, "--format", "ros"});
	expectOneErrorLine(r, 1, d + "/grid.gridmap.gz");
	saveHybridMap(d, smallHybridMap());
	fs::remove(d + "/topology.graphml");
	r = exportRun(tmp, {d, "--format", "all"});
	expectOneErrorLine(r, 1, d + "/topology.graphml");
	r = exportRun(tmp, {tmp.path("nowhere"), "--format", "ros"});
	expectOneErrorLine(r, 1, tmp.path("nowhere"));

	// Bad data, not only missing files.
	gbaram_test::writeFile(d + "/grid.gridmap.gz", "not a grid");
	r = exportRun(tmp, {d, "--format", "ros"});
	expectOneErrorLine(r, 1, d + "/grid.gridmap.gz");
}

TEST(ExportApp, BadCommandLinesExit2)
{
	if (!built()) GTEST_SKIP() << "gbaram-export not built";
	TempDir tmp("export");
	const std::string d = tmp.path("m");
	saveHybridMap(d, smallHybridMap());
	auto r = exportRun(tmp, {d});
	EXPECT_EQ(r.code, 2);
	EXPECT_EQ(r.err, "gbaram-export: error: missing --format (see --help)\n");
	r = exportRun(tmp, {d, "--format", "png"});
	EXPECT_EQ(r.code, 2);
	EXPECT_EQ(
		r.err, "gbaram-export: error: --format: expected ros, tum, 3dscene or all, got 'png'\n");
	r = exportRun(tmp, {"--format", "ros"});
	EXPECT_EQ(r.code, 2);
	EXPECT_EQ(r.err, "gbaram-export: error: missing MAPDIR (see --help)\n");
	r = exportRun(tmp, {d, "--format", "ros", "--out", ""});
	EXPECT_EQ(r.code, 2) << r.err;
	EXPECT_TRUE(exportsIn(d).empty());
}

TEST(ExportApp, DrivenInProcessItKeepsEachFormatOnce)
{
	TempDir tmp("export");
	const std::string d = tmp.path("m");
	saveHybridMap(d, smallHybridMap());
	std::ostringstream out;
	ExportApp app(out);
	const std::string out_dir = tmp.path("o");
	const char* argv[] = {"gbaram-export", d.c_str(), "--format", "tum",
						  "--format",	   "all",	  "--out",	  out_dir.c_str()};
	ASSERT_TRUE(app.initialize(8, argv));
	EXPECT_EQ(
		app.args().formats,
		(std::vector<ExportFormat>{ExportFormat::Tum, ExportFormat::Ros, ExportFormat::Scene}));
	EXPECT_EQ(app.outputDir(), out_dir);
	EXPECT_EQ(app.map().topology.numPlaces(), 4u);
	EXPECT_EQ(app.run(), 0);
	EXPECT_EQ(app.written().size(), 4u);
	EXPECT_EQ(app.written().front(), out_dir + "/trajectory.tum");
	for (const auto& f : app.written()) EXPECT_TRUE(fs::is_regular_file(f)) << f;
}
