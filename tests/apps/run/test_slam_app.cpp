/* gbaram-slam end to end: gbaram_apps::SlamApp driven on a CARMEN log that
 * this test writes itself from a simulated world (SimWorld corridor loop,
 * 180 beams over 180 deg, as the Radish logs), with an INI written inline.
 * Expected values come from the log and the INI the test wrote, never from
 * the app (except where two runs are compared). */
#include <gbaram_apps/io/RelationsFile.h>
#include <gbaram_apps/run/SlamApp.h>
#include <gtest/gtest.h>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt/math/wrap2pi.h>
#include <mrpt_gbaram/eval/RelationMetric.h>

#include <ErrorOf.h>
#include <SimWorld.h>
#include <TempDir.h>
#include <TestData.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using gbaram_apps::SlamApp;
using gbaram_test::errorOf;
using gbaram_test::readFile;
using gbaram_test::TempDir;

namespace
{
const char* const kOutputs[] = {
	"trajectory.txt", "grid.gridmap.gz", "grid.png",		 "trajectory.png", "map.simplemap",
	"config.ini",	  "summary.json",	 "topology.graphml", "topology.dot",   "hybrid.png",
	"map.pgm",		  "map.yaml",		 "trajectory.tum",	 "map.3Dscene"};

constexpr double kMaxRange = 30.0;	// maximum_range written on the lines

/** What the test wrote into a CLF log. */
struct Log
{
	std::string text;
	std::vector<std::string> lines;	 //!< every line, in order
	std::vector<double> scanTimes;	//!< ipc_timestamp of each ROBOTLASER1 line
	std::size_t badRanges = 0;	//!< NaN, inf, <= 0 values written
	std::size_t maxRanges = 0;	//!< values written equal to maximum_range
};

/** Options of the simulated log. */
struct LogOptions
{
	std::size_t scans = 150;  //!< 15 s at 10 Hz: 7.5 m of the bottom corridor
	bool badValues = false;	 //!< write NaN / inf / -1 / 0 into some ranges
	double odomDrift = 0.02;  //!< odometry heading drift [rad per m]
};

/** A CARMEN log of the simulated robot: per scan an ODOM line and a
 * ROBOTLASER1 line (180 beams, start -pi/2, fov pi, res pi/179, max range
 * 30 m), ipc_timestamp from 1234.5 s on. The odometry drifts in heading so
 * that using it or not makes a difference. */
Log makeLog(const LogOptions& o = LogOptions())
{
	static const auto world = gbaram_test::makeCorridorLoopWorld();
	gbaram_test::TrajectoryOptions to;
	to.t0 = 1234.5;
	auto gt = gbaram_test::makeLoopTrajectory(to);
	gt.resize(o.scans);
	gbaram_test::ScanSimOptions so;
	so.beams = 180;
	so.aperture = M_PI;
	so.maxRange = kMaxRange;
	so.rangeNoiseStd = 0.01;
	so.seed = 3;
	const auto scans = gbaram_test::simulateScans(world, gt, so);

	Log log;
	std::ostringstream out;
	out << "# simulated by test_slam_app\n";
	out << "PARAM robot_frontlaser_max 30.0 nohost 0\n";
	double ox = 0, oy = 0, oth = 0;	 // odometry pose
	char b[256];
	for (std::size_t k = 0; k < gt.size(); k++)
	{
		if (k > 0)
		{
			// Odometry increment = true increment, heading drifting.
			const auto inc = mrpt_gbaram::relativePose(gt[k - 1].pose, gt[k].pose);
			const double d = std::hypot(inc.x, inc.y);
			ox += inc.x * std::cos(oth) - inc.y * std::sin(oth);
			oy += inc.x * std::sin(oth) + inc.y * std::cos(oth);
			oth = mrpt::math::wrapToPi(oth + inc.phi + o.odomDrift * d);
		}
		const double t = 1234.5 + 0.1 * static_cast<double>(k) + 0.0000037;
		std::snprintf(b, sizeof(b), "%.6f", t);
		const std::string ts = b;
		log.scanTimes.push_back(std::stod(ts));
		std::ostringstream odo;
		odo.precision(9);
		odo << "ODOM " << ox << " " << oy << " " << oth << " 0.5 0 0 " << ts << " simhost " << ts;
		log.lines.push_back(odo.str());

		std::ostringstream l;
		l.precision(9);
		l << "ROBOTLASER1 0 " << -M_PI / 2 << " " << M_PI << " " << M_PI / 179 << " " << kMaxRange
		  << " 0.01 0 180";
		const auto& s = *scans[k];
		for (std::size_t i = 0; i < 180; i++)
		{
			std::string v;
			if (o.badValues && i % 20 == 3)
			{
				static const char* kBad[] = {"nan", "inf", "-1.5", "0", "-inf"};
				v = kBad[(i / 20 + k) % 5];
				log.badRanges++;
			}
			else if (!s.getScanRangeValidity(i))
			{
				std::snprintf(b, sizeof(b), "%.3f", kMaxRange);
				v = b;
				log.maxRanges++;
			}
			else
			{
				std::snprintf(b, sizeof(b), "%.3f", s.getScanRange(i));
				v = b;
			}
			l << " " << v;
		}
		l << " 0";	// no remissions
		// laser pose = robot pose = odometry (no mounting offset)
		l << " " << ox << " " << oy << " " << oth << " " << ox << " " << oy << " " << oth
		  << " 0.5 0 0.5 0.3 1 " << ts << " simhost " << ts;
		log.lines.push_back(l.str());
	}
	for (const auto& l : log.lines) out << l << "\n";
	log.text = out.str();
	return log;
}

const char* kIni =
	"[MappingApplication]\n"
	"insertionLinDistance = 0.1\n"
	"[GBARAM]\n"
	"seed = 5\n"
	"[SSGA]\n"
	"population = 40\n"
	"[GRID]\n"
	"resolution = 0.05\n";

/** Runs initialize() with these arguments (argv[0] added). */
bool init(SlamApp& app, std::vector<std::string> args)
{
	args.insert(args.begin(), "gbaram-slam");
	std::vector<const char*> argv;
	for (const auto& a : args) argv.push_back(a.c_str());
	return app.initialize(static_cast<int>(argv.size()), argv.data());
}

/** The raw text of the JSON value of "key" (a number, true/false, or a
 * quoted string), or "" if absent. The summary is flat but for "beams". */
std::string jsonValue(const std::string& json, const std::string& key)
{
	const std::regex re("\"" + key + "\"\\s*:\\s*(\"[^\"]*\"|[-+0-9.eE]+|true|false)");
	std::smatch m;
	if (!std::regex_search(json, m, re)) return "";
	return m[1].str();
}

double jsonNumber(const std::string& json, const std::string& key)
{
	const std::string v = jsonValue(json, key);
	if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
	return std::stod(v);
}
}  // namespace

TEST(SlamApp, EndToEndOutputs)
{
	TempDir tmp("slamapp");
	const Log log = makeLog();
	const std::string clf = tmp.write("sim.clf", log.text);
	const std::string ini = tmp.write("run.ini", kIni);
	const std::string out = tmp.path("out");

	SlamApp app;
	ASSERT_TRUE(init(app, {"--quiet", "--out", out, ini, clf}));
	EXPECT_TRUE(app.configWarnings().empty());
	ASSERT_EQ(app.run(), 0);
	EXPECT_EQ(app.outDir(), out);

	// The 14 files, and nothing else (no ".tmp." leftovers).
	const std::size_t numOutputs = sizeof(kOutputs) / sizeof(kOutputs[0]);
	EXPECT_EQ(numOutputs, 14u);
	EXPECT_EQ(app.writtenFiles().size(), numOutputs);
	for (const char* f : kOutputs)
	{
		EXPECT_TRUE(fs::is_regular_file(fs::path(out) / f)) << f;
		EXPECT_GT(fs::file_size(fs::path(out) / f), 0u) << f;
	}
	std::size_t files = 0;
	for (const auto& e : fs::directory_iterator(out))
	{
		files++;
		EXPECT_NE(e.path().filename().string().rfind(".tmp.", 0), 0u)
			<< "temporary file left: " << e.path();
	}
	EXPECT_EQ(files, numOutputs);

	// trajectory.txt: one line per scan, 5 columns (the fifth: the place
	// that won the scan, an integer >= 0 once the first place exists), the
	// log's timestamps.
	{
		std::ifstream f(fs::path(out) / "trajectory.txt");
		std::string line;
		std::size_t n = 0;
		while (std::getline(f, line))
		{
			std::istringstream ss(line);
			std::vector<double> cols;
			double v;
			while (ss >> v) cols.push_back(v);
			ASSERT_TRUE(ss.eof()) << "non-numeric field in line " << n << ": " << line;
			ASSERT_EQ(cols.size(), 5u) << line;
			EXPECT_EQ(cols[4], std::floor(cols[4])) << line;
			EXPECT_GE(cols[4], 0.0) << line;
			ASSERT_LT(n, log.scanTimes.size());
			EXPECT_NEAR(cols[0], log.scanTimes[n], 1e-6) << "line " << n;
			for (double c : cols) EXPECT_TRUE(std::isfinite(c));
			n++;
		}
		EXPECT_EQ(n, log.scanTimes.size());
		const auto traj = gbaram_apps::loadTrajectoryTxt(
			(fs::path(out) / "trajectory.txt").string());
		ASSERT_EQ(traj.size(), log.scanTimes.size());
		// 15 s at 0.5 m/s along a straight corridor: the robot went ~7 m.
		const auto& a = traj.front().pose;
		const auto& b = traj.back().pose;
		EXPECT_NEAR(std::hypot(b.x - a.x, b.y - a.y), 0.5 * 0.1 * (log.scanTimes.size() - 1), 0.3);
	}

	// summary.json
	{
		const std::string js = readFile((fs::path(out) / "summary.json").string());
		for (const char* k :
			 {"scans", "data_duration_s", "wall_s", "realtime_factor", "seed", "version"})
			EXPECT_FALSE(jsonValue(js, k).empty()) << "missing key " << k << " in\n" << js;
		EXPECT_EQ(jsonNumber(js, "scans"), static_cast<double>(log.scanTimes.size()));
		EXPECT_EQ(jsonNumber(js, "seed"), 5.0);	 // from the INI
		const double dur = log.scanTimes.back() - log.scanTimes.front();
		EXPECT_NEAR(jsonNumber(js, "data_duration_s"), dur, 1e-4 * dur);
		EXPECT_GE(jsonNumber(js, "wall_s"), 0.0);
		EXPECT_GT(jsonNumber(js, "realtime_factor"), 0.0);
		EXPECT_EQ(jsonValue(js, "truncated_input"), "false");
		EXPECT_EQ(jsonValue(js, "odometry"), "false");
		EXPECT_NE(jsonValue(js, "version"), "\"\"");
		EXPECT_EQ(app.summary().scans, log.scanTimes.size());
	}

	// grid.gridmap.gz loads back as a COccupancyGridMap2D of the same size.
	{
		mrpt::maps::COccupancyGridMap2D g;
		mrpt::io::CFileGZInputStream f((fs::path(out) / "grid.gridmap.gz").string());
		ASSERT_NO_THROW(mrpt::serialization::archiveFrom(f) >> g);
		EXPECT_EQ(g.getSizeX(), app.builder().grid().getSizeX());
		EXPECT_EQ(g.getSizeY(), app.builder().grid().getSizeY());
		// The corridor's south wall is 1 m to the robot's right at the start
		// (y = -1 in the map frame; boxes stand up to 0.3 m in front of it):
		// an occupied cell there, and the corridor centre free.
		EXPECT_GT(g.getCell(g.x2idx(1.0), g.y2idx(0.0)), 0.5f);
		float minWall = 1;
		for (double y = -1.25; y <= -0.65; y += 0.05)
			minWall = std::min(minWall, g.getCell(g.x2idx(1.0), g.y2idx(y)));
		EXPECT_LT(minWall, 0.5f);
	}
	// map.simplemap loads back as a CSimpleMap with the keyframes.
	{
		mrpt::maps::CSimpleMap sm;
		mrpt::io::CFileGZInputStream f((fs::path(out) / "map.simplemap").string());
		ASSERT_NO_THROW(mrpt::serialization::archiveFrom(f) >> sm);
		EXPECT_GT(sm.size(), 0u);
		EXPECT_EQ(sm.size(), app.summary().keyframes);
	}
}

TEST(SlamApp, SeedAndOdometryOverrides)
{
	TempDir tmp("slamapp");
	const Log log = makeLog();
	const std::string clf = tmp.write("sim.clf", log.text);
	const std::string ini = tmp.write("run.ini", kIni);

	SlamApp off, on, seeded;
	ASSERT_TRUE(init(off, {"--quiet", "--odometry", "off", "--out", tmp.path("off"), ini, clf}));
	ASSERT_TRUE(init(on, {"--quiet", "--odometry", "on", "--out", tmp.path("on"), ini, clf}));
	ASSERT_TRUE(init(seeded, {"--quiet", "--seed", "42", "--out", tmp.path("s42"), ini, clf}));
	EXPECT_FALSE(off.builder().params().builder.use_odometry);
	EXPECT_TRUE(on.builder().params().builder.use_odometry);
	EXPECT_EQ(off.builder().params().builder.seed, 5u);	 // the INI's
	EXPECT_EQ(seeded.builder().params().builder.seed, 42u);
	ASSERT_EQ(off.run(), 0);
	ASSERT_EQ(on.run(), 0);
	ASSERT_EQ(seeded.run(), 0);

	EXPECT_FALSE(off.summary().odometry);
	EXPECT_TRUE(on.summary().odometry);
	EXPECT_EQ(seeded.summary().seed, 42u);
	const std::string js = readFile(tmp.path("s42") + "/summary.json");
	EXPECT_EQ(jsonNumber(js, "seed"), 42.0);
	EXPECT_EQ(jsonValue(readFile(tmp.path("on") + "/summary.json"), "odometry"), "true");

	// The odometry (with its heading drift) reaches the matcher only when on.
	const auto& a = off.builder().trajectory();
	const auto& b = on.builder().trajectory();
	ASSERT_EQ(a.size(), b.size());
	bool differ = false;
	for (std::size_t i = 0; i < a.size(); i++)
		differ = differ || a[i].pose.x != b[i].pose.x || a[i].pose.phi != b[i].pose.phi;
	EXPECT_TRUE(differ) << "--odometry on gave the same trajectory as off";
}

TEST(SlamApp, UnknownKeyWarns)
{
	TempDir tmp("slamapp");
	const std::string clf = tmp.write("sim.clf", makeLog({20, false, 0.02}).text);
	const std::string ini = tmp.write("run.ini", std::string(kIni) + "[SSGA]\npopulaton = 30\n");
	SlamApp app;
	ASSERT_TRUE(init(app, {"--quiet", "--out", tmp.path("out"), ini, clf}));
	bool found = false;
	for (const auto& w : app.configWarnings())
		found = found ||
			(w.find("populaton") != std::string::npos && w.find("SSGA") != std::string::npos);
	EXPECT_TRUE(found) << "no warning naming [SSGA] populaton";
	EXPECT_EQ(app.configWarnings().size(), 1u);
}

TEST(SlamApp, OutOfRangeValuesThrow)
{
	TempDir tmp("slamapp");
	const std::string clf = tmp.write("sim.clf", makeLog({20, false, 0.02}).text);
	const std::string pop = tmp.write("pop.ini", "[SSGA]\npopulation = 0\n");
	const std::string res = tmp.write("res.ini", "[GRID]\nresolution = -1\n");
	for (const auto& [file, key] :
		 {std::pair{pop, std::string("population")}, std::pair{res, std::string("resolution")}})
	{
		SlamApp app;
		const std::string msg = errorOf([&, &file = file] { init(app, {"--quiet", file, clf}); });
		ASSERT_FALSE(msg.empty()) << "no std::runtime_error for " << key;
		EXPECT_NE(msg.find(file), std::string::npos) << msg;
		EXPECT_NE(msg.find(key), std::string::npos) << msg;
		EXPECT_EQ(msg.find('\n'), std::string::npos) << "not one line: " << msg;
	}
}

TEST(SlamApp, MissingFilesThrow)
{
	TempDir tmp("slamapp");
	const std::string clf = tmp.write("sim.clf", makeLog({20, false, 0.02}).text);
	const std::string ini = tmp.write("run.ini", kIni);
	{
		const std::string missingIni = tmp.path("nope.ini");
		SlamApp app;
		const std::string msg = errorOf([&] { init(app, {"--quiet", missingIni, clf}); });
		EXPECT_NE(msg.find(missingIni), std::string::npos) << "message: " << msg;
	}
	{
		const std::string missingLog = tmp.path("nope.clf");
		SlamApp app;
		const std::string msg = errorOf([&] {
			if (init(app, {"--quiet", "--out", tmp.path("out"), ini, missingLog})) app.run();
		});
		EXPECT_NE(msg.find(missingLog), std::string::npos) << "message: " << msg;
		EXPECT_FALSE(fs::exists(tmp.path("out") + "/summary.json"));
	}
}

TEST(SlamApp, TruncatedLogStillWritesOutputs)
{
	TempDir tmp("slamapp");
	const Log log = makeLog({60, false, 0.02});
	// Cut the last line (a ROBOTLASER1 line) in the middle of its ranges.
	std::string text = log.text;
	const std::size_t lastLen = log.lines.back().size() + 1;  // + '\n'
	text.resize(text.size() - lastLen / 2);
	const std::string clf = tmp.write("cut.clf", text);
	const std::string ini = tmp.write("run.ini", kIni);
	const std::string out = tmp.path("out");

	SlamApp app;
	ASSERT_TRUE(init(app, {"--quiet", "--out", out, ini, clf}));
	ASSERT_EQ(app.run(), 0);
	for (const char* f : kOutputs) EXPECT_TRUE(fs::is_regular_file(fs::path(out) / f)) << f;
	EXPECT_TRUE(app.summary().truncated);
	EXPECT_EQ(app.summary().scans, log.scanTimes.size() - 1);
	const std::string js = readFile(out + "/summary.json");
	EXPECT_EQ(jsonValue(js, "truncated_input"), "true");
	const auto traj = gbaram_apps::loadTrajectoryTxt(out + "/trajectory.txt");
	EXPECT_EQ(traj.size(), log.scanTimes.size() - 1);
}

TEST(SlamApp, BadRangesCountedNoCrash)
{
	TempDir tmp("slamapp");
	const Log log = makeLog({80, true, 0.02});
	ASSERT_GT(log.badRanges, 0u);
	const std::string clf = tmp.write("bad.clf", log.text);
	const std::string ini = tmp.write("run.ini", kIni);
	const std::string out = tmp.path("out");

	SlamApp app;
	ASSERT_TRUE(init(app, {"--quiet", "--out", out, ini, clf}));
	ASSERT_EQ(app.run(), 0);
	const auto& beams = app.summary().beams;
	// The reader marks NaN, inf, <= 0 and max-range values invalid; the
	// builder counts them under one of the drop reasons.
	const std::size_t dropped = beams.invalid_flag + beams.non_finite + beams.non_positive;
	EXPECT_GE(dropped, log.badRanges);
	EXPECT_EQ(dropped + beams.max_range, log.badRanges + log.maxRanges);
	EXPECT_EQ(beams.total, 180u * log.scanTimes.size());
	const std::string js = readFile(out + "/summary.json");
	EXPECT_GE(jsonNumber(js, "skipped_ranges"), static_cast<double>(log.badRanges));
	// Every pose is finite.
	for (const auto& p : app.builder().trajectory())
		ASSERT_TRUE(
			std::isfinite(p.pose.x) && std::isfinite(p.pose.y) && std::isfinite(p.pose.phi));
	EXPECT_EQ(app.builder().trajectory().size(), log.scanTimes.size());
}

TEST(SlamApp, NoLaserScansIsAnError)
{
	TempDir tmp("slamapp");
	const Log log = makeLog({20, false, 0.02});
	std::string text = "# odometry only\n";
	for (const auto& l : log.lines)
		if (l.rfind("ODOM", 0) == 0) text += l + "\n";
	const std::string clf = tmp.write("odom.clf", text);
	const std::string ini = tmp.write("run.ini", kIni);
	SlamApp app;
	ASSERT_TRUE(init(app, {"--quiet", "--out", tmp.path("out"), ini, clf}));
	const std::string msg = errorOf([&] { app.run(); });
	EXPECT_NE(msg.find(clf), std::string::npos) << "message: " << msg;
}
