/* icp-slam configurations in gbaram-slam: every key of an icp-slam INI is
 * honoured or named in one warning line. The shipped MRPT INIs
 * (/usr/share/mrpt/config_files/icp-slam, package mrpt-common) are read as
 * they are, and run through the real gbaram-slam on MRPT's SENA rawlog. */
#include <ErrorOf.h>
#include <Program.h>
#include <TempDir.h>
#include <TestData.h>
#include <gbaram_apps/run/AppBase.h>
#include <gbaram_apps/run/GbaramConfig.h>
#include <gbaram_apps/run/IcpSlamConfig.h>
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFile.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/core/bits_math.h>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/serialization/CArchive.h>

#include <algorithm>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using gbaram_test::TempDir;

namespace
{
const std::string kIcpDir = "/usr/share/mrpt/config_files/icp-slam/";
const std::string kGridSec = "MappingApplication_occupancyGrid_00_creationOpts";
const std::string kInsertSec = "MappingApplication_occupancyGrid_00_insertOpts";

/** The lines of `text` that contain `part`. */
std::vector<std::string> linesWith(const std::string& text, const std::string& part)
{
	std::vector<std::string> found;
	std::istringstream in(text);
	std::string line;
	while (std::getline(in, line))
		if (line.find(part) != std::string::npos) found.push_back(line);
	return found;
}

/** The one "icp-slam keys ignored" warning of `ini` (fails if not one). */
std::string ignoredLine(const mrpt::config::CConfigFileBase& ini)
{
	std::string all;
	for (const auto& w : gbaram_apps::icpSlamWarnings(ini, "x.ini"))
	{
		EXPECT_EQ(w.find('\n'), std::string::npos) << w;
		all += w + "\n";
	}
	const auto lines = linesWith(all, "icp-slam keys ignored");
	EXPECT_EQ(lines.size(), 1u) << all;
	return lines.empty() ? "" : lines[0];
}

/** Every key of `ini` is honoured (`honoured`: "SECTION/key") or named in
 * `line`; no key is also reported as unknown. */
void expectEveryKeyHonouredOrNamed(
	const mrpt::config::CConfigFileBase& ini, const std::string& line,
	const std::set<std::string>& honoured)
{
	std::vector<std::string> sections;
	ini.getAllSections(sections);
	for (const auto& sec : sections)
	{
		std::vector<std::string> keys;
		ini.getAllKeys(sec, keys);
		for (const auto& k : keys)
		{
			if (honoured.count(sec + "/" + k)) continue;
			bool named = false;
			if (sec == "ICP")
				named = line.find("[ICP] (all " + std::to_string(keys.size()) + " keys") !=
					std::string::npos;
			else if (sec == "MappingApplication")
				named = line.find(k) != std::string::npos;
			else  // the whole section, or the key under it
				named = line.find("[" + sec + "] (") != std::string::npos ||
					(line.find("[" + sec + "] ") != std::string::npos &&
					 line.find(k) != std::string::npos);
			EXPECT_TRUE(named) << "[" << sec << "] " << k << " neither honoured nor named in\n"
							   << line;
		}
	}
	EXPECT_TRUE(gbaram_apps::warnUnknownKeys(ini, "x.ini").empty());
}

const std::set<std::string> kHonouredApp = {
	"MappingApplication/rawlog_file",		   "MappingApplication/rawlog_offset",
	"MappingApplication/logOutput_dir",		   "MappingApplication/insertionLinDistance",
	"MappingApplication/insertionAngDistance", "MappingApplication/SAVE_3D_SCENE"};

mrpt::maps::COccupancyGridMap2D readGrid(const std::string& file)
{
	mrpt::io::CFileGZInputStream in(file);
	mrpt::maps::COccupancyGridMap2D g;
	mrpt::serialization::archiveFrom(in) >> g;
	return g;
}
}  // namespace

TEST(IcpSlamConfig, ShippedClassicIniEveryKeyHonouredOrNamed)
{
	const std::string file = kIcpDir + "icp-slam_demo_classic.ini";
	if (!gbaram_test::fileExists(file)) GTEST_SKIP() << "no " << file << " (mrpt-common)";
	const mrpt::config::CConfigFile ini(file);
	const std::string line = ignoredLine(ini);
	std::set<std::string> honoured = kHonouredApp;	// and the maps it does not build:
	for (const char* k : {"gasGrid_count", "landmarksMap_count", "beaconMap_count"})
		honoured.insert(std::string("MappingApplication/") + k);
	expectEveryKeyHonouredOrNamed(ini, line, honoured);
	for (const char* k :
		 {"SHOW_PROGRESS_3D_REAL_TIME", "LOG_FREQUENCY", "SAVE_POSE_LOG",
		  "CAMERA_3DSCENE_FOLLOWS_ROBOT", "pointsMap_count=1"})
		EXPECT_NE(line.find(k), std::string::npos) << k << " not in\n" << line;
	// The honoured ones: the insertion distances, in m and deg.
	const auto p = gbaram_apps::loadGbaramParams(ini, file);
	EXPECT_DOUBLE_EQ(
		p.builder.insertion_lin_distance,
		ini.read_double("MappingApplication", "insertionLinDistance", -1));
	EXPECT_NEAR(
		p.builder.insertion_ang_distance,
		mrpt::DEG2RAD(ini.read_double("MappingApplication", "insertionAngDistance", -1)), 1e-12);
	EXPECT_EQ(line.find("insertionLinDistance"), std::string::npos) << line;
}

TEST(IcpSlamConfig, ShippedGridIniSetsTheGrid)
{
	const std::string file = kIcpDir + "icp-slam_demo_classic_gridmatch.ini";
	if (!gbaram_test::fileExists(file)) GTEST_SKIP() << "no " << file << " (mrpt-common)";
	const mrpt::config::CConfigFile ini(file);
	const auto p = gbaram_apps::loadGbaramParams(ini, file);
	EXPECT_DOUBLE_EQ(p.grid.resolution, ini.read_double(kGridSec, "resolution", -1));
	EXPECT_DOUBLE_EQ(
		p.grid.max_insert_range, ini.read_double(kInsertSec, "maxDistanceInsertion", -1));
	EXPECT_DOUBLE_EQ(
		p.grid.occupancy_certainty, ini.read_double(kInsertSec, "maxOccupancyUpdateCertainty", -1));
	std::set<std::string> honoured = kHonouredApp;
	for (const std::string k :
		 {"occupancyGrid_count", "matchAgainstTheGrid", "pointsMap_count", "gasGrid_count",
		  "landmarksMap_count", "beaconMap_count"})
		honoured.insert("MappingApplication/" + k);
	for (const std::string k : {"maxDistanceInsertion", "maxOccupancyUpdateCertainty"})
		honoured.insert(kInsertSec + "/" + k);
	honoured.insert(kGridSec + "/resolution");
	const std::string line = ignoredLine(ini);
	expectEveryKeyHonouredOrNamed(ini, line, honoured);
	EXPECT_NE(line.find("considerInvalidRangesAsFreeSpace"), std::string::npos) << line;
	EXPECT_EQ(line.find("maxDistanceInsertion"), std::string::npos) << line;
}

TEST(IcpSlamConfig, OwnGridKeysWinWithAWarning)
{
	mrpt::config::CConfigFileMemory ini;
	ini.setContent(
		"[GRID]\nresolution = 0.07\n"
		"[" +
		kGridSec + "]\nresolution = 0.1\n[" + kInsertSec + "]\nmaxDistanceInsertion = 12\n");
	const auto p = gbaram_apps::loadGbaramParams(ini, "x.ini");
	EXPECT_DOUBLE_EQ(p.grid.resolution, 0.07);
	EXPECT_DOUBLE_EQ(p.grid.max_insert_range, 12.0);  // not in [GRID]: icp-slam's
	const auto w = gbaram_apps::icpSlamWarnings(ini, "x.ini");
	ASSERT_EQ(w.size(), 1u);
	EXPECT_EQ(
		w[0], "x.ini: [GRID] resolution = 0.07 wins over [" + kGridSec + "] resolution = 0.1");
}

TEST(IcpSlamConfig, ZeroGridCountIgnoresTheGridSections)
{
	mrpt::config::CConfigFileMemory ini;
	ini.setContent(
		"[MappingApplication]\noccupancyGrid_count = 0\n[" + kGridSec + "]\nresolution = 0.1\n");
	const auto p = gbaram_apps::loadGbaramParams(ini, "x.ini");
	EXPECT_DOUBLE_EQ(p.grid.resolution, mrpt_gbaram::TGridOptions().resolution);
	const std::string line = ignoredLine(ini);
	EXPECT_NE(line.find("occupancyGrid_count=0"), std::string::npos) << line;
	EXPECT_NE(
		line.find("[" + kGridSec + "] (its 1 key; occupancyGrid_count = 0)"), std::string::npos)
		<< line;
}

TEST(IcpSlamConfig, BadIcpValueNamesSectionAndKey)
{
	for (const char* v : {"abc", "9", "0", "0.1x"})
	{
		mrpt::config::CConfigFileMemory ini;
		ini.setContent("[" + kGridSec + "]\nresolution = " + v + "\n");
		const std::string what = gbaram_test::errorOf(
			[&] { gbaram_apps::loadGbaramParams(ini, "x.ini"); });
		EXPECT_EQ(what.rfind("x.ini: [" + kGridSec + "] resolution: ", 0), 0u) << what;
	}
	mrpt::config::CConfigFileMemory ini;
	ini.setContent("[MappingApplication]\ninsertionAngDistance = -3\n");
	const std::string what = gbaram_test::errorOf(
		[&] { gbaram_apps::loadGbaramParams(ini, "x.ini"); });
	EXPECT_EQ(what, "x.ini: [MappingApplication] insertionAngDistance: must be >= 0 deg, got -3");
}

// ---- through the real program ----

namespace
{
/** gbaram-slam CONFIG --max-scans 60 --out DIR [DATASET]: its output. */
gbaram_test::ProgramResult runSlam(
	const TempDir& tmp, const std::string& ini, const std::string& out, const std::string& dataset)
{
	std::vector<std::string> args = {"--max-scans", "60", "--out", out, ini};
	if (!dataset.empty()) args.push_back(dataset);
	return gbaram_test::runProgram(
		gbaram_test::programPath("apps/gbaram-slam"), args, tmp.dir.string());
}
}  // namespace

TEST(IcpSlamConfig, ShippedIcpSlamIniRunsAsADropIn)
{
	const std::string sena = gbaram_test::senaRawlog();
	for (const char* name : {"icp-slam_demo_classic.ini", "icp-slam_demo_classic_gridmatch.ini"})
	{
		const std::string file = kIcpDir + name;
		if (!gbaram_test::fileExists(file) || !gbaram_test::fileExists(sena))
			GTEST_SKIP() << "no " << file << " or " << sena << " (mrpt-common)";
		TempDir tmp("icpslam");
		const std::string out = tmp.path("out");
		// No DATASET: the INI's rawlog_file (relative to the INI) is SENA.
		const auto r = runSlam(tmp, file, out, "");
		ASSERT_EQ(r.code, 0) << name << "\n" << r.err;
		const std::string printed = r.out + r.err;
		const auto lines = linesWith(printed, "icp-slam keys ignored");
		ASSERT_EQ(lines.size(), 1u) << printed;
		for (const char* k : {"[ICP] (all ", "SHOW_PROGRESS_3D_REAL_TIME", "LOG_FREQUENCY"})
			EXPECT_NE(lines[0].find(k), std::string::npos) << k << " not in\n" << lines[0];
		EXPECT_TRUE(linesWith(printed, "unknown key").empty()) << printed;
		const mrpt::config::CConfigFile ini(file);
		const double res = ini.read_int("MappingApplication", "occupancyGrid_count", 0) >= 1
			? ini.read_double(kGridSec, "resolution", -1)
			: mrpt_gbaram::TGridOptions().resolution;  // no grid in the INI
		EXPECT_NEAR(readGrid(out + "/grid.gridmap.gz").getResolution(), res, 1e-6) << name;
		EXPECT_EQ(linesWith(gbaram_test::readFile(out + "/trajectory.txt"), " ").size(), 60u);
	}
}

TEST(IcpSlamConfig, CustomIcpStyleIniSetsTheGridResolution)
{
	const std::string sena = gbaram_test::senaRawlog();
	if (!gbaram_test::fileExists(sena)) GTEST_SKIP() << "no " << sena << " (mrpt-common)";
	TempDir tmp("icpslam");
	const std::string ini = tmp.write(
		"icp.ini",
		"[ICP]\nmaxIterations = 40\n"
		"[MappingApplication]\noccupancyGrid_count = 1\nSHOW_PROGRESS_3D_REAL_TIME = 1\n"
		"insertionLinDistance = 0.2\n"
		"[" +
			kGridSec +
			"]\nresolution = 0.1\n"
			"[" +
			kInsertSec + "]\nmaxDistanceInsertion = 20\nconsiderInvalidRangesAsFreeSpace = 0\n");
	const std::string out = tmp.path("out");
	const auto r = runSlam(tmp, ini, out, sena);
	ASSERT_EQ(r.code, 0) << r.err;
	const auto lines = linesWith(r.out + r.err, "icp-slam keys ignored");
	ASSERT_EQ(lines.size(), 1u) << r.out << r.err;
	EXPECT_NE(lines[0].find("[ICP] (its 1 key; SSGA replaces ICP)"), std::string::npos) << lines[0];
	EXPECT_NE(lines[0].find("SHOW_PROGRESS_3D_REAL_TIME"), std::string::npos) << lines[0];
	EXPECT_NE(lines[0].find("considerInvalidRangesAsFreeSpace"), std::string::npos) << lines[0];
	EXPECT_NEAR(readGrid(out + "/grid.gridmap.gz").getResolution(), 0.1, 1e-6);
	// The saved configuration says it in this plugin's own keys.
	const mrpt::config::CConfigFile saved(out + "/config.ini");
	EXPECT_DOUBLE_EQ(saved.read_double("GRID", "resolution", -1), 0.1);
	EXPECT_DOUBLE_EQ(saved.read_double("GRID", "max_insert_range", -1), 20.0);
	EXPECT_DOUBLE_EQ(saved.read_double("GBARAM", "insertion_lin_distance", -1), 0.2);
}
