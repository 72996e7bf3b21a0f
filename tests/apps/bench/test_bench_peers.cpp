/* gbaram-bench: the seeds of a suite, the headline's mean and worst seed,
 * and the rbpf-slam peer (MRPT's CMetricMapBuilderRBPF with MRPT's shipped
 * configs). Expected values are computed here from the test's own inputs or
 * come from the ground truth; never from the program's earlier output. */
#include <gbaram_apps/bench/BenchApp.h>
#include <gbaram_apps/bench/BenchHeadline.h>
#include <gbaram_apps/bench/BenchPlan.h>
#include <gbaram_apps/bench/BenchRun.h>
#include <gbaram_apps/bench/BenchSuite.h>
#include <gbaram_apps/io/RelationsFile.h>
#include <gbaram_apps/io/TrajectoryFile.h>
#include <gtest/gtest.h>

#include <SimWorld.h>
#include <TestData.h>

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <set>

#include "BenchTestFiles.h"

using namespace gbaram_apps;
using namespace bench_test;

namespace
{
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

/** A suite over a dummy log with gbaram g, icp-slam i and rbpf-slam r. */
std::string dummySuite(const TempDir& t, const std::string& benchKeys)
{
	t.write("a.clf", "x");
	t.write("g.ini", "");
	return t.write(
		"s.ini",
		"[BENCH]\nlogs = a\ngbaram = g\n" + benchKeys +
			"\n[LOG_a]\nfile = a.clf\nground_truth = a.clf\n[GBARAM_g]\nconfig = g.ini\n"
			"[ICP_i]\nconfig = g.ini\n[RBPF_r]\nconfig = g.ini\n");
}

BenchRow row(
	const std::string& method, const std::string& config, bool odo, std::optional<uint64_t> seed,
	double trans, double wall, double rt)
{
	BenchRow r;
	r.log = "intel";
	r.method = method;
	r.config = config;
	r.odometry = odo;
	r.seed = seed;
	r.trans_mean_m = trans;
	r.rot_mean_deg = 10 * trans;
	r.wall_s = wall;
	r.realtime_factor = rt;
	return r;
}

double mean(const std::vector<double>& v)
{
	return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}
double maxOf(const std::vector<double>& v)
{
	return *std::max_element(v.begin(), v.end());
}
double minOf(const std::vector<double>& v)
{
	return *std::min_element(v.begin(), v.end());
}

std::string f(const char* format, double a, double b)
{
	char buf[128];
	std::snprintf(buf, sizeof(buf), format, a, b);
	return buf;
}
}  // namespace

TEST(BenchSuite, SeedsRbpfConfigsAndPeerTimeout)
{
	TempDir t;
	const auto s = loadBenchSuite(dummySuite(
		t,
		"icp_slam = i\nrbpf_slam = r\nseeds = 1 2 3 4 5\nrun_timeout_s = 50\n"
		"peer_timeout_s = 30"));
	EXPECT_EQ(s.seeds, (std::vector<uint64_t>{1, 2, 3, 4, 5}));
	ASSERT_EQ(s.configs.size(), 3u);
	EXPECT_EQ(s.configs[2].method, "rbpf-slam");
	EXPECT_EQ(s.configs[2].name, "r");
	EXPECT_DOUBLE_EQ(s.run_timeout_s, 50);
	EXPECT_DOUBLE_EQ(s.peer_timeout_s, 30);
	// Without peer_timeout_s, peers get run_timeout_s; without seeds, seed 1.
	TempDir u;
	const auto d = loadBenchSuite(dummySuite(u, "run_timeout_s = 50"));
	EXPECT_DOUBLE_EQ(d.peer_timeout_s, 50);
	EXPECT_EQ(d.seeds, (std::vector<uint64_t>{1}));
}

TEST(BenchSuite, BadSeedsGiveOneLineNamingTheKey)
{
	const std::vector<std::pair<std::string, std::string>> cases = {
		{"seeds = 1 x", "[BENCH] seeds"},
		{"seeds = -3", "[BENCH] seeds"},
		{"seeds = 1.5", "[BENCH] seeds"},
		{"seeds = 4294967296", "[BENCH] seeds"},
		{"seeds = 99999999999999999999", "[BENCH] seeds"},
		{"seeds = 2 3 2", "[BENCH] seeds"},
		{"seed = 1 2", "[BENCH] seed:"},
		{"seed = 1\nseeds = 2", "[BENCH] seed:"},
		{"rbpf_slam = nope", "[RBPF_nope]"},
		{"peer_timeout_s = 0", "[BENCH] peer_timeout_s"}};
	for (const auto& [keys, want] : cases)
	{
		TempDir t;
		const std::string e = loadError(dummySuite(t, keys));
		EXPECT_NE(e.find(want), std::string::npos) << keys << " -> " << e;
		EXPECT_EQ(e.find('\n'), std::string::npos) << e;
		EXPECT_NE(e.find("s.ini"), std::string::npos) << e;
	}
}

TEST(BenchPlan, OneRunPerSeedAndRbpfWithOdometryOnly)
{
	TempDir t;
	const auto s = loadBenchSuite(dummySuite(
		t, "icp_slam = i\nrbpf_slam = r\nodometry = off on\nseeds = 3 7\npeer_timeout_s = 30"));
	const auto plan = planRuns(s, "OUT", s.logs[0]);
	std::multiset<std::string> dirs;
	for (const auto& p : plan) dirs.insert(p.dir);
	const std::multiset<std::string> want = {
		"OUT/runs/a_gbaram_g_odo-off_seed-3",	"OUT/runs/a_gbaram_g_odo-off_seed-7",
		"OUT/runs/a_gbaram_g_odo-on_seed-3",	"OUT/runs/a_gbaram_g_odo-on_seed-7",
		"OUT/runs/a_icp-slam_i_odo-off",		"OUT/runs/a_icp-slam_i_odo-on",
		"OUT/runs/a_rbpf-slam_r_odo-on_seed-3", "OUT/runs/a_rbpf-slam_r_odo-on_seed-7"};
	EXPECT_EQ(dirs, want);
	for (const auto& p : plan)
	{
		SCOPED_TRACE(p.label);
		EXPECT_EQ(p.seed.has_value(), p.config.method != "icp-slam");
		EXPECT_DOUBLE_EQ(p.timeout_s, p.config.method == "gbaram" ? 1200.0 : 30.0);
		EXPECT_TRUE(p.odometry || p.config.method != "rbpf-slam");
	}
}

TEST(BenchHeadline, MeanAndWorstSeedAndRatiosAgainstThePeers)
{
	// gbaram default without odometry: seeds 1..3 finish, seed 9 times out.
	const std::vector<double> gbErr = {0.10, 0.34, 0.22}, gbWall = {2.0, 5.0, 3.5},
							  gbRt = {60, 25, 40};
	std::vector<BenchRow> rows;
	for (std::size_t i = 0; i < 3; i++)
		rows.push_back(row("gbaram", "default", false, i + 1, gbErr[i], gbWall[i], gbRt[i]));
	auto failed = row("gbaram", "default", false, 9, std::nan(""), 60, 0);
	failed.status = "timeout after 60 s";
	rows.push_back(failed);
	// Peers with odometry: ICP-SLAM classic (the wall reference) and an
	// rbpf-slam config over two seeds, more accurate on average: the peer.
	rows.push_back(row("icp-slam", "classic", true, std::nullopt, 0.30, 4.0, 100));
	const std::vector<double> pfErr = {0.12, 0.20}, pfWall = {30, 50};
	for (std::size_t i = 0; i < 2; i++)
		rows.push_back(row("rbpf-slam", "opt", true, i + 1, pfErr[i], pfWall[i], 5));

	const auto groups = groupBySeeds(rows);
	ASSERT_EQ(groups.size(), 3u);
	const BenchGroup& g = groups[0];
	EXPECT_EQ(g.runs, 4u);
	EXPECT_EQ(g.ok, 3u);
	EXPECT_NEAR(g.trans_m.mean, mean(gbErr), 1e-12);
	EXPECT_NEAR(g.trans_m.worst, maxOf(gbErr), 1e-12);
	EXPECT_NEAR(g.rot_deg.worst, 10 * maxOf(gbErr), 1e-12);
	EXPECT_NEAR(g.wall_s.mean, mean(gbWall), 1e-12);
	EXPECT_NEAR(g.wall_s.worst, maxOf(gbWall), 1e-12);
	EXPECT_NEAR(g.realtime.mean, mean(gbRt), 1e-12);
	EXPECT_NEAR(g.realtime.worst, minOf(gbRt), 1e-12);	// the slowest seed
	EXPECT_EQ(g.ate_m.count, 0u);
	EXPECT_NE(g.note.find("seed 9: timeout after 60 s"), std::string::npos) << g.note;
	EXPECT_NEAR(groups[2].trans_m.worst, maxOf(pfErr), 1e-12);

	const std::string md = headlineMarkdown(rows, {"default"});
	const std::string want = "| intel | gbaram | default | off | 3/4 | " +
		f("%.4f / %.4f", mean(gbErr), maxOf(gbErr)) + " | " +
		f("%.2f / %.2f", mean(gbErr) / mean(pfErr), maxOf(gbErr) / maxOf(pfErr)) + " | " +
		f("%.3f / %.3f", 10 * mean(gbErr), 10 * maxOf(gbErr)) + " | – | " +
		f("%.1f / %.1f", mean(gbWall), maxOf(gbWall)) + " | " +
		f("%.2f / %.2f", mean(gbWall) / 4.0, maxOf(gbWall) / 4.0) + " | " +
		f("%.0f / %.0f", mean(gbRt), minOf(gbRt)) + " | seed 9: timeout after 60 s |";
	EXPECT_NE(md.find(want), std::string::npos) << want << "\n" << md;
	EXPECT_NE(md.find("- intel: rbpf-slam `opt` with odometry"), std::string::npos) << md;
	EXPECT_NE(md.find("| intel | rbpf-slam | opt | on | 2/2 | "), std::string::npos);
	EXPECT_NE(
		md.find("| intel | icp-slam | classic | on | 1/1 | 0.3000 / 0.3000 | "), std::string::npos);
}

TEST(BenchRbpf, ScansWithoutOdometryAreRefusedNamingTheScan)
{
	const std::string cfg = kRbpfDir + "gridmapping_optimal_sampling.ini";
	if (!gbaram_test::fileExists(cfg))
		GTEST_SKIP() << "MRPT's rbpf-slam configs missing (mrpt-common)";
	const auto world = gbaram_test::makeRoomWorld();
	std::vector<ScanRecord> scans(2);
	for (std::size_t i = 0; i < scans.size(); i++)
	{
		scans[i].scan = gbaram_test::simulateScanAt(world, {2.0 + 0.1 * i, 2.5, 0});
		scans[i].where = "room.rawlog:#" + std::to_string(i);
	}
	scans[0].odometry = mrpt::poses::CPose2D(0, 0, 0);	// the second scan has none
	auto message = [&](bool odometry) -> std::string {
		try
		{
			runBench(scans, {"rbpf-slam", cfg, odometry, 1});
		}
		catch (const std::runtime_error& e)
		{
			return e.what();
		}
		return "(no error)";
	};
	EXPECT_NE(message(true).find("room.rawlog:#1: no odometry"), std::string::npos);
	EXPECT_NE(message(false).find("odometry only"), std::string::npos);
}

TEST(BenchApp, RbpfRowsOnTheSimulatedLogOnePerSeedOrAReason)
{
	const std::string cfg = kRbpfDir + "gridmapping_optimal_sampling.ini";
	if (!gbaram_test::fileExists(kSimDir + "simul.rawlog") || !gbaram_test::fileExists(cfg))
		GTEST_SKIP() << "MRPT's simulated rawlog or rbpf-slam configs missing (mrpt-common)";
	TempDir t;
	t.write("broken.ini", "[MappingApplication]\nsampleSize = 10\n");
	const std::string suite = t.write(
		"s.ini",
		"[BENCH]\nlogs = sim\nrbpf_slam = optimal broken\nseeds = 1 2\njobs = 2\n"
		"quick_max_scans = 100\n[LOG_sim]\nfile = " +
			kSimDir +
			"simul.rawlog\n"
			"ground_truth = " +
			kSimDir + "simul.rawlog.GT.txt\n[RBPF_optimal]\nconfig = " + cfg +
			"\n[RBPF_broken]\nconfig = broken.ini\n");
	const std::string out = t.path("out");
	BenchApp app;
	const char* argv[] = {"gbaram-bench", "--quick", "--out", out.c_str(), suite.c_str()};
	ASSERT_TRUE(app.initialize(5, argv));
	EXPECT_EQ(app.run(), 1);  // the broken config's runs failed

	const auto rows = readCsv(out + "/results.csv");
	ASSERT_EQ(rows.size(), 4u);	 // {optimal, broken} x seeds {1, 2}, odometry on
	std::multiset<std::string> seen;
	for (const auto& r : rows)
	{
		SCOPED_TRACE(r.at("config") + " seed " + r.at("seed"));
		seen.insert(r.at("config") + "/" + r.at("seed"));
		EXPECT_EQ(r.at("method"), "rbpf-slam");
		EXPECT_EQ(r.at("odometry"), "on");
		EXPECT_FALSE(r.at("note").empty());	 // why it failed, or how it ran
		if (r.at("config") == "broken")
		{
			EXPECT_NE(r.at("status").find("broken.ini"), std::string::npos) << r.at("status");
			EXPECT_EQ(r.at("status").find('\n'), std::string::npos);
			continue;
		}
		EXPECT_EQ(r.at("status"), "ok");
		EXPECT_EQ(r.at("scans"), "100");
		// The filter tracks the simulated robot over these 100 scans (a few
		// metres of path): within half a metre of the ground truth.
		const double ate = std::stod(r.at("ate_rmse_m"));
		EXPECT_GT(ate, 0.0);
		EXPECT_LT(ate, 0.5);
		const auto traj = loadTrajectoryTxt(
			out + "/runs/sim_rbpf-slam_optimal_odo-on_seed-" + r.at("seed") + "/trajectory.txt");
		EXPECT_EQ(traj.size(), 100u);
	}
	EXPECT_EQ(seen, (std::multiset<std::string>{"broken/1", "broken/2", "optimal/1", "optimal/2"}));
}

TEST(BenchSuite, TheShippedRadishSuiteHasFiveSeedsAndBothRbpfConfigs)
{
	const std::string path = gbaram_test::configDir() + "/bench-radish.ini";
	for (const auto& f :
		 {gbaram_test::radishFile("intel.clf.gz"), kRbpfDir + "gridmapping_optimal_sampling.ini",
		  kRbpfDir + "gridmapping_RBPF_ICPbased_intel.ini", kIcpDir + "icp-slam_demo_classic.ini"})
		if (!gbaram_test::fileExists(f)) GTEST_SKIP() << f << " missing";
	const auto s = loadBenchSuite(path);
	EXPECT_EQ(s.seeds, (std::vector<uint64_t>{1, 2, 3, 4, 5}));
	std::vector<std::string> rbpf;
	for (const auto& c : s.configs)
		if (c.method == "rbpf-slam") rbpf.push_back(fs::path(c.file).filename().string());
	EXPECT_EQ(
		rbpf,
		(std::vector<std::string>{
			"gridmapping_optimal_sampling.ini", "gridmapping_RBPF_ICPbased_intel.ini"}));
}
