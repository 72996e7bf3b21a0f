/* gbaram-bench's suite mode: the suite file's checks, the tables, and a
 * whole suite run on MRPT's simulated rawlog (which has a full ground-truth
 * path), with this plugin and ICP-SLAM, with and without odometry.
 * Expected values come from the rows and files the test writes itself, or
 * from the ground truth; never from the program's own earlier output. */
#include <gbaram_apps/bench/BenchApp.h>
#include <gbaram_apps/bench/BenchReport.h>
#include <gbaram_apps/bench/BenchSuite.h>
#include <gbaram_apps/io/RelationsFile.h>
#include <gtest/gtest.h>

#include <TestData.h>

#include "BenchTestFiles.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace gbaram_apps;
using namespace bench_test;

namespace
{
/** A suite over the simulated rawlog; `extra` is appended to [BENCH]. */
std::string simSuite(const std::string& gbaramIni, const std::string& extra = {})
{
	return "[BENCH]\nlogs = sim\ngbaram = default\nicp_slam = classic\nodometry = off on\n"
		   "seed = 1\njobs = 2\nquick_max_scans = 400\n" +
		extra + "\n[LOG_sim]\nfile = " + kSimDir + "simul.rawlog\nground_truth = " + kSimDir +
		"simul.rawlog.GT.txt\n[GBARAM_default]\nconfig = " + gbaramIni +
		"\n[ICP_classic]\nconfig = " + kIcpDir + "icp-slam_demo_classic.ini\n";
}

std::string loadError(const std::string& path)
{
	try
	{
		loadBenchSuite(path);
	}
	catch (const std::runtime_error& e)
	{
		return e.what();
	}
	return "(no error)";
}

bool haveSimData()
{
	return gbaram_test::fileExists(kSimDir + "simul.rawlog") &&
		gbaram_test::fileExists(kSimDir + "simul.rawlog.GT.txt") &&
		gbaram_test::fileExists(kIcpDir + "icp-slam_demo_classic.ini");
}
}  // namespace

TEST(BenchSuite, ReadsLogsConfigsAndModes)
{
	TempDir t;
	t.write("a.clf", "x");
	t.write("a.relations", "x");
	t.write("g.ini", "");
	const auto s = loadBenchSuite(t.write(
		"s.ini",
		"[BENCH]\nlogs = a\ngbaram = g\nicp_slam = \nodometry = on off\nseed = 7\njobs = 2\n"
		"[LOG_a]\nfile = a.clf\nrelations = a.relations\n[GBARAM_g]\nconfig = g.ini\n"));
	ASSERT_EQ(s.logs.size(), 1u);
	EXPECT_EQ(s.logs[0].name, "a");
	EXPECT_EQ(fs::path(s.logs[0].file), t.dir / "a.clf");  // relative to the suite
	ASSERT_EQ(s.configs.size(), 1u);
	EXPECT_EQ(s.configs[0].method, "gbaram");
	EXPECT_EQ(s.odometry, (std::vector<bool>{true, false}));
	EXPECT_EQ(s.seeds, (std::vector<uint64_t>{7}));	 // the older single-seed key
	EXPECT_EQ(s.jobs, 2u);
}

TEST(BenchSuite, AKeyLeftEmptyWithItsCommentListsNothing)
{
	// MRPT's reader returns the comment itself for `key =  // comment`:
	// without care, "//" became a configuration named "//" ("[RBPF_//]:
	// section missing"), and the suite could not be run as its README says.
	TempDir t;
	t.write("a.clf", "x");
	t.write("g.ini", "");
	const auto s = loadBenchSuite(t.write(
		"s.ini",
		"[BENCH]\nlogs = a  // the log\ngbaram = g\nicp_slam =  // none\n"
		"rbpf_slam =\t// MRPT's RBPF, left out\nseeds = 3 4  // two\n"
		"[LOG_a]\nfile = a.clf\nground_truth = a.clf\n[GBARAM_g]\nconfig = g.ini\n"));
	ASSERT_EQ(s.configs.size(), 1u);
	EXPECT_EQ(s.configs[0].method, "gbaram");
	EXPECT_EQ(s.configs[0].name, "g");
	EXPECT_EQ(s.seeds, (std::vector<uint64_t>{3, 4}));
	ASSERT_EQ(s.logs.size(), 1u);
	EXPECT_EQ(s.logs[0].name, "a");
}

TEST(BenchSuite, BadSuitesNameTheSectionAndKey)
{
	TempDir t;
	t.write("a.clf", "x");
	t.write("g.ini", "");
	const std::string log =
		"[LOG_a]\nfile = a.clf\nground_truth = a.clf\n[GBARAM_g]\nconfig = g.ini\n";
	const std::string head = "[BENCH]\nlogs = a\ngbaram = g\n";
	EXPECT_NE(
		loadError(t.write("1.ini", head + "odometry = maybe\n" + log)).find("[BENCH] odometry"),
		std::string::npos);
	EXPECT_NE(
		loadError(t.write("2.ini", head + "odometery = on\n" + log)).find("unknown key"),
		std::string::npos);
	EXPECT_NE(
		loadError(t.write("3.ini", "[BENCH]\nlogs = a b\ngbaram = g\n" + log))
			.find("[LOG_b]: section missing"),
		std::string::npos);
	EXPECT_NE(
		loadError(t.write("4.ini", head + log + "[LOG_a]\nrelations = nope.rel\n"))
			.find("relations: cannot read"),
		std::string::npos);
	EXPECT_NE(
		loadError(t.write("5.ini", head + "jobs = 0\n" + log)).find("[BENCH] jobs"),
		std::string::npos);
	const std::string e = loadError(t.write("6.ini", "[BENCH]\nlogs = a\ngbaram = h\n" + log));
	EXPECT_NE(e.find("6.ini: [GBARAM_h]"), std::string::npos) << e;
	EXPECT_NE(loadError(t.path("none.ini")).find("no such file"), std::string::npos);
}

TEST(BenchReport, CsvHasTheIssueColumnsFirstAndEmptyFieldsForWhatIsMissing)
{
	const std::vector<std::string> required = {
		"log",			"method",		   "config",	   "odometry",
		"relations",	"missing",		   "trans_mean_m", "trans_std_m",
		"rot_mean_deg", "rot_std_deg",	   "wall_s",	   "scan_median_ms",
		"scan_p95_ms",	"realtime_factor", "peak_rss_mb",  "nodes"};
	const auto& cols = benchCsvColumns();
	ASSERT_GE(cols.size(), required.size());
	for (std::size_t i = 0; i < required.size(); i++) EXPECT_EQ(cols[i], required[i]);

	BenchRow icp;
	icp.log = "x";
	icp.method = "icp-slam";
	icp.config = "classic";
	icp.odometry = true;
	icp.relations = 10;
	icp.missing = 2;
	icp.trans_mean_m = 0.25;
	TempDir t;
	const auto rows = readCsv(t.write("r.csv", benchCsv({icp})));
	ASSERT_EQ(rows.size(), 1u);
	EXPECT_EQ(rows[0].at("odometry"), "on");
	EXPECT_EQ(rows[0].at("missing"), "2");
	EXPECT_DOUBLE_EQ(std::stod(rows[0].at("trans_mean_m")), 0.25);
	EXPECT_EQ(rows[0].at("nodes"), "");	 // ICP-SLAM has no places
	EXPECT_EQ(rows[0].size(), cols.size());
}

TEST(BenchReport, HeadlinePicksTheBestIcpConfigAndDividesWallByClassicWithOdometry)
{
	auto row = [](std::string m, std::string c, bool odo, double err, double wall) {
		BenchRow r;
		r.log = "intel";
		r.method = m;
		r.config = c;
		r.odometry = odo;
		r.trans_mean_m = err;
		r.wall_s = wall;
		return r;
	};
	const std::vector<BenchRow> rows = {
		row("gbaram", "default", false, 0.1, 5.0), row("gbaram", "paper", false, 0.05, 50.0),
		row("icp-slam", "classic", true, 0.9, 20.0), row("icp-slam", "grid", true, 0.4, 8.0),
		row("icp-slam", "classic", false, 0.8, 10.0)};
	const std::string md = benchMarkdown(rows, BenchContext{});
	const std::string headline = md.substr(0, md.find("## Every run"));
	// gbaram: its first config, not its most accurate one; 0.1 m / 0.4 m
	// (the best peer, 'grid'); 5 s / 20 s (ICP-SLAM classic with odometry).
	EXPECT_NE(
		headline.find("| intel | gbaram | default | off | 1/1 | 0.1000 / 0.1000 | 0.25 / 0.25 |"),
		std::string::npos)
		<< headline;
	EXPECT_EQ(headline.find("| gbaram | paper |"), std::string::npos);
	EXPECT_NE(headline.find("| 5.0 / 5.0 | 0.25 / 0.25 |"), std::string::npos) << headline;
	// ICP-SLAM with odometry: the more accurate 'grid' config.
	EXPECT_NE(headline.find("| icp-slam | grid | on | 1/1 | 0.4000 / 0.4000"), std::string::npos);
	EXPECT_EQ(headline.find("| icp-slam | classic | on |"), std::string::npos);
	// Every run is listed below, and the published figures for intel.
	EXPECT_NE(md.find("| intel | gbaram | paper | off |"), std::string::npos);
	EXPECT_NE(md.find("| intel | 0.220 | 0.070 | 0.031 | 0.0229 |"), std::string::npos);
}

TEST(BenchApp, UsageErrors)
{
	// A bad command line is a UsageError (exit 2), before the suite is read.
	auto usageError = [](std::vector<const char*> a) -> std::string {
		BenchApp app;
		try
		{
			app.initialize(static_cast<int>(a.size()), a.data());
		}
		catch (const UsageError& e)
		{
			return e.what();
		}
		return "(no usage error)";
	};
	EXPECT_EQ(usageError({"gbaram-bench", "--out"}), "--out: missing value");
	EXPECT_EQ(
		usageError({"gbaram-bench", "--jobs", "x", "s.ini"}),
		"--jobs: expected a non-negative integer, got 'x'");
	EXPECT_EQ(
		usageError({"gbaram-bench", "--jobs=65", "s.ini"}),
		"--jobs: expected an integer 1..64, got '65'");
	EXPECT_EQ(
		usageError({"gbaram-bench", "--frobnicate", "s.ini"}),
		"unknown option --frobnicate (see --help)");
	EXPECT_EQ(usageError({"gbaram-bench", "--quick"}), "missing SUITE.ini (see --help)");
	EXPECT_EQ(
		usageError({"gbaram-bench", "a.ini", "b.ini"}), "unexpected argument 'b.ini' (see --help)");
	// A missing suite file is bad input (exit 1), not a usage error.
	BenchApp app;
	const char* missing[] = {"gbaram-bench", "--out=o", "/nonexistent/s.ini"};
	try
	{
		app.initialize(3, missing);
		ADD_FAILURE() << "no error for a missing suite";
	}
	catch (const UsageError& e)
	{
		ADD_FAILURE() << "a missing suite is not a usage error: " << e.what();
	}
	catch (const std::runtime_error& e)
	{
		EXPECT_NE(std::string(e.what()).find("/nonexistent/s.ini"), std::string::npos) << e.what();
	}

	const char* micro[] = {"gbaram-bench", "--benchmark_filter=ARAM"};
	EXPECT_FALSE(isSuiteMode(2, micro));
	EXPECT_FALSE(isSuiteMode(1, micro));
	const char* suite[] = {"gbaram-bench", "--quick", "s.ini"};
	EXPECT_TRUE(isSuiteMode(3, suite));
	const char* help[] = {"gbaram-bench", "--help"};
	EXPECT_TRUE(isSuiteMode(2, help));	// the suite mode's --help covers both modes
}

TEST(BenchApp, SimulatedLogBothMethodsBothOdometryModes)
{
	if (!haveSimData())
		GTEST_SKIP() << "MRPT's simulated rawlog or icp-slam configs missing (mrpt-common)";
	TempDir t;
	const std::string suite = t.write(
		"s.ini", simSuite(gbaram_test::configDir() + "/gbaram-slam.ini"));
	const std::string out = t.path("out");
	BenchApp app;
	const char* argv[] = {"gbaram-bench", "--quick", "--out", out.c_str(), suite.c_str()};
	ASSERT_TRUE(app.initialize(5, argv));
	ASSERT_EQ(app.run(), 0);

	const auto rows = readCsv(out + "/results.csv");
	ASSERT_EQ(rows.size(), 4u);	 // {gbaram, icp-slam} x {off, on}
	std::map<std::string, int> seen;
	const auto gt = loadGroundTruthPath(kSimDir + "simul.rawlog.GT.txt");
	for (const auto& r : rows)
	{
		SCOPED_TRACE(r.at("method") + " odo " + r.at("odometry"));
		seen[r.at("method") + "/" + r.at("odometry")]++;
		EXPECT_EQ(r.at("status"), "ok");
		EXPECT_EQ(r.at("scans"), "400");
		// Both methods track the simulated robot: the path the first 400
		// scans cover is about 20 m long; both stay well within 1 m.
		const double ate = std::stod(r.at("ate_rmse_m"));
		EXPECT_GT(ate, 0.0);
		EXPECT_LT(ate, 1.0);
		EXPECT_GT(std::stod(r.at("wall_s")), 0.0);
		EXPECT_GT(std::stod(r.at("peak_rss_mb")), 1.0);
		EXPECT_EQ(r.at("nodes").empty(), r.at("method") == "icp-slam");
		// gbaram runs once per seed (here: seed 1), ICP-SLAM once.
		EXPECT_EQ(r.at("seed"), r.at("method") == "gbaram" ? "1" : "");
		const std::string dir = out + "/runs/sim_" + r.at("method") + "_" + r.at("config") +
			"_odo-" + r.at("odometry") + (r.at("method") == "gbaram" ? "_seed-1" : "");
		// The run's own trajectory: one pose per scan, at the scans' times.
		const auto traj = loadTrajectoryTxt(dir + "/trajectory.txt");
		ASSERT_EQ(traj.size(), 400u);
		EXPECT_NEAR(traj.front().t, gt.front().t, 1.0);
	}
	EXPECT_EQ(
		seen,
		(std::map<std::string, int>{
			{"gbaram/off", 1}, {"gbaram/on", 1}, {"icp-slam/off", 1}, {"icp-slam/on", 1}}));
	for (const char* f : {"results.md", "sim-trajectories.png"})
		EXPECT_TRUE(fs::is_regular_file(fs::path(out) / f)) << f;
	// No relations in this suite, hence no error-over-time plot.
	EXPECT_FALSE(fs::exists(fs::path(out) / "sim-error.png"));
}

TEST(BenchApp, AFailingRunIsReportedAndTheOthersStillRun)
{
	if (!haveSimData())
		GTEST_SKIP() << "MRPT's simulated rawlog or icp-slam configs missing (mrpt-common)";
	TempDir t;
	const std::string bad = t.write("bad.ini", "[SSGA]\npopulation = 1\n");
	const std::string suite = t.write("s.ini", simSuite(bad, "quick_max_scans = 50\n"));
	const std::string out = t.path("out");
	BenchApp app;
	const char* argv[] = {"gbaram-bench", "--quick", "--out", out.c_str(), suite.c_str()};
	ASSERT_TRUE(app.initialize(5, argv));
	EXPECT_EQ(app.run(), 1);
	const auto rows = readCsv(out + "/results.csv");
	ASSERT_EQ(rows.size(), 4u);
	for (const auto& r : rows)
	{
		if (r.at("method") == "gbaram")
		{
			EXPECT_NE(r.at("status").find("bad.ini"), std::string::npos) << r.at("status");
			EXPECT_EQ(r.at("trans_mean_m"), "nan");
		}
		else
			EXPECT_EQ(r.at("status"), "ok");
	}
}
