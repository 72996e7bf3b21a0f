/* gbaram-slam-live end to end, against the SCIP 2.0 emulator on 127.0.0.1
 * read through MRPT's CHokuyoURG: a simulated loop (accuracy against the
 * offline run on the same scans, replay of session.rawlog), each link
 * fault, SIGINT and SIGKILL on the real program, configuration errors.
 * Ground truth is the simulated path; small beam counts and a fast scan
 * rate keep the runs short. */
#include <gbaram_apps/io/HybridMap.h>
#include <gbaram_apps/io/TrajectoryFile.h>
#include <gbaram_apps/live/LinkWatchdog.h>
#include <gbaram_apps/live/LiveSlamApp.h>
#include <gbaram_apps/io/RawlogScanSource.h>
#include <gbaram_apps/live/ScanQueue.h>
#include <gbaram_apps/run/Percentile.h>
#include <gbaram_apps/run/SlamApp.h>
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/system/datetime.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>
#include <mrpt_gbaram/eval/TrajectoryError.h>

#include <TestData.h>
#include <signal.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <thread>

#include "LiveRig.h"

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using gbaram_apps::LiveSlamApp;
using gbaram_scip::EmulatorOptions;
using gbaram_scip::Fault;
using gbaram_scip::ScipEmulator;

namespace
{
struct TempDir
{
	fs::path dir = gbaram_test::makeTempDir("live");
	~TempDir()
	{
		std::error_code ec;
		fs::remove_all(dir, ec);
	}
};

std::string writeFile(const fs::path& p, const std::string& text)
{
	std::ofstream(p) << text;
	return p.string();
}

/** Runs LiveSlamApp in a thread until the emulator has sent its whole list
 * and every scan sent (minus `lost`) was processed, or `deadline`; `during`
 * runs in the test thread meanwhile (fault injection). */
struct LiveRun
{
	int rc = -1;
	std::unique_ptr<LiveSlamApp> app = std::make_unique<LiveSlamApp>();
};

void runLive(
	LiveRun& r, ScipEmulator& emu, const std::vector<std::string>& args,
	const std::function<void()>& during = {}, std::chrono::milliseconds deadline = 60s)
{
	std::vector<const char*> argv{"gbaram-slam-live"};
	for (const auto& a : args) argv.push_back(a.c_str());
	ASSERT_TRUE(r.app->initialize(static_cast<int>(argv.size()), argv.data()));
	std::thread th([&] { r.rc = r.app->run(); });
	if (during) during();
	const bool done = gbaram_test::waitFor(
		[&] {
		const auto st = emu.stats();
		return st.finished && r.app->scansProcessed() >= r.app->scansReceived() &&
			r.app->scansReceived() + 5 >= st.scans_sent;
		},
		deadline);
	std::this_thread::sleep_for(200ms);	 // the last scans in flight
	r.app->requestStop();
	th.join();
	EXPECT_TRUE(done) << "timed out: sent " << emu.stats().scans_sent << ", received "
					  << r.app->scansReceived() << ", processed " << r.app->scansProcessed();
}

double eventTime(const std::string& e)
{
	return std::stod(e.substr(2, e.find(' ') - 2));	 // "t=12.34 s: ..."
}

std::string allEvents(const gbaram_apps::LiveStats& s)
{
	std::string o;
	for (const auto& e : s.events) o += e + "\n";
	return o;
}
}  // namespace

TEST(LiveSlam, BacklogPolicies)
{
	using gbaram_apps::BacklogPolicy;
	gbaram_apps::ScanQueue keep(BacklogPolicy::ProcessAll, 1000),
		drop(BacklogPolicy::DropOldest, 2);
	for (std::size_t i = 0; i < 5; i++)
	{
		gbaram_apps::LiveScan s;
		s.seq = i;
		keep.push(s);
		drop.push(s);
	}
	EXPECT_EQ(keep.size(), 5u);
	EXPECT_EQ(keep.dropped(), 0u);
	EXPECT_EQ(drop.size(), 2u);
	EXPECT_EQ(drop.dropped(), 3u);
	EXPECT_EQ(drop.pop(0ms)->seq, 3u);	// the newest two are kept, in order
	EXPECT_EQ(drop.pop(0ms)->seq, 4u);
	EXPECT_FALSE(drop.pop(0ms));
	EXPECT_THROW(gbaram_apps::parseBacklogPolicy("newest"), std::invalid_argument);
}

TEST(LiveSlam, LinkWatchdogDownAfterTimeoutUpAtNextScan)
{
	gbaram_apps::LinkWatchdog w(1.0);
	const auto t0 = std::chrono::steady_clock::time_point{} + 100s;
	EXPECT_FALSE(w.update(t0 + 900ms, t0, "L"));  // 0.9 s quiet: still up
	const auto down = w.update(t0 + 1010ms, t0, "L");
	ASSERT_TRUE(down);
	EXPECT_NE(down->find("no scan from L for 1.0 s: link down"), std::string::npos) << *down;
	EXPECT_FALSE(w.up());
	EXPECT_FALSE(w.update(t0 + 5s, t0, "L"));  // reported once
	const auto up = w.update(t0 + 6s, t0 + 5900ms, "L");
	ASSERT_TRUE(up);
	EXPECT_NE(up->find("scans again after 5.9 s"), std::string::npos) << *up;
	EXPECT_EQ(w.outages(), 1u);
	EXPECT_NEAR(w.downtimeSeconds(), 5.9, 1e-9);
}

TEST(LiveSlam, ConfigErrorsAreOneLineWithFileAndSection)
{
	TempDir t;
	auto init = [&](const std::string& text) -> std::string {
		const std::string ini = writeFile(t.dir / "bad.ini", text);
		LiveSlamApp app;
		const char* argv[] = {"gbaram-slam-live", ini.c_str()};
		try
		{
			app.initialize(2, argv);
		}
		catch (const std::runtime_error& e)
		{
			return e.what();
		}
		return "no error";
	};
	const std::string ini = (t.dir / "bad.ini").string();
	EXPECT_EQ(init("[GBARAM]\nseed=1\n"), ini + ": no [LIDAR_SENSOR] section");
	EXPECT_EQ(
		init("[LIDAR_SENSOR]\nIP_DIR=127.0.0.1\n"),
		ini + ": [LIDAR_SENSOR] driver: missing (e.g. driver = CHokuyoURG)");
	EXPECT_NE(
		init("[LIDAR_SENSOR]\ndriver=CFooLaser\n")
			.find(": [LIDAR_SENSOR] driver: 'CFooLaser' is not a sensor class"),
		std::string::npos);
	const std::string noPort = init("[LIDAR_SENSOR]\ndriver=CHokuyoURG\n");
	EXPECT_EQ(noPort.rfind(ini + ": [LIDAR_SENSOR] ", 0), 0u) << noPort;
	EXPECT_NE(noPort.find("COM_port or IP_DIR"), std::string::npos) << noPort;
	EXPECT_EQ(noPort.find('\n'), std::string::npos) << noPort;
	EXPECT_NE(
		init(gbaram_test::liveIni(1, "backlog_policy = newest\n"))
			.find("[LIVE] backlog_policy: expected process_all or drop_oldest"),
		std::string::npos);
	// The shipped configurations load (the driver checks them; no connection).
	for (const char* f : {"gbaram-slam-live-hokuyo.ini", "gbaram-slam-live-hokuyo-usb.ini"})
	{
		const std::string path = gbaram_test::configDir() + "/" + f;
		LiveSlamApp app;
		const char* argv[] = {"gbaram-slam-live", path.c_str()};
		EXPECT_NO_THROW(app.initialize(2, argv)) << f;
	}
}

TEST(LiveSlam, LoopMatchesOfflineAndReplaysIdentically)
{
	const auto dev = gbaram_test::smallDevice(361);
	const auto log = gbaram_test::corridorLog(dev, 0, 1.0, 10.0);  // one loop, ~72 m
	ASSERT_GT(log.scans.size(), 600u);
	// The emulator serves the 10 Hz log at 80 Hz (a short test): the robot
	// seems to drive 8x faster, so the constant-velocity caps are raised to
	// match (1 m/s and 0.4 rad/s at 10 Hz -> 8 m/s, 3.2 rad/s). The SLAM
	// options are written out in full for every run, so the comparison does
	// not depend on the built-in defaults: the front end (loop closure off).
	mrpt_gbaram::TGBARAMParams params;
	params.builder.seed = 5;
	params.builder.cv_max_speed = 12.0;
	params.builder.cv_max_turn_rate = mrpt::DEG2RAD(300.0);
	params.loop.enabled = false;
	mrpt::config::CConfigFileMemory slamIni;
	params.saveToConfigFile(slamIni);

	EmulatorOptions o;
	o.device = dev;
	o.rate_hz = 80;
	ScipEmulator emu(o, log.scans);
	emu.start();
	TempDir t;
	const std::string ini = writeFile(
		t.dir / "live.ini",
		slamIni.getContent() + "\n" + gbaram_test::liveIni(emu.port(), "save_period_s = 2\n"));
	const fs::path out = t.dir / "out";
	LiveRun r;
	runLive(r, emu, {ini, "--out", out.string(), "--quiet"});
	ASSERT_EQ(r.rc, 0);
	const auto& live = r.app->liveStats();
	EXPECT_EQ(live.scans_received, log.scans.size()) << "every scan the emulator sent";
	EXPECT_EQ(live.scans_dropped, 0u);
	EXPECT_EQ(live.scans_processed, live.scans_received);
	EXPECT_EQ(live.outages, 0u) << allEvents(live);
	EXPECT_GE(live.checkpoints, 2u);

	// trajectory.txt carries the driver's own stamps (PC time).
	const auto est = gbaram_apps::loadTrajectoryTxt((out / "trajectory.txt").string());
	ASSERT_EQ(est.size(), log.scans.size());
	for (std::size_t i = 1; i < est.size(); i++) EXPECT_GT(est[i].t, est[i - 1].t);
	EXPECT_NEAR(est.front().t, mrpt::Clock::toDouble(mrpt::Clock::now()), 120.0)
		<< "driver (PC) time";

	// Offline on the same scans: the simulated ranges as CHokuyoURG decodes
	// them, stamped as the driver stamped them (read from session.rawlog).
	// The GA is chaotic (any difference in input, even a microsecond in a
	// stamp, gives another run of similar quality), so with identical input
	// the live run must give the offline trajectory exactly: the live path
	// (driver, thread, queue) loses, reorders or alters nothing.
	std::vector<mrpt::Clock::time_point> stamps;
	{
		gbaram_apps::RawlogScanSource src((out / "session.rawlog").string());
		gbaram_apps::ScanRecord rec;
		while (src.next(rec)) stamps.push_back(rec.scan->timestamp);
	}
	ASSERT_EQ(stamps.size(), log.scans.size());
	mrpt_gbaram::CMetricMapBuilderGBARAM offline(params);
	for (std::size_t i = 0; i < log.scans.size(); i++)
	{
		auto s = gbaram_test::driverScan(log.scans[i], dev, 0);
		s->timestamp = stamps[i];
		offline.processScan(*s, std::nullopt);
	}
	auto byIndex = [&](mrpt_gbaram::Trajectory tr) {
		for (std::size_t i = 0; i < tr.size(); i++) tr[i].t = log.gt[i].t;
		return mrpt_gbaram::absoluteTrajectoryError(tr, log.gt);
	};
	const auto ateLive = byIndex(r.app->builder().trajectory());
	const auto ateOff = byIndex(offline.trajectory());
	// For scale: offline with nominal stamps (i / 80 s), seeds 1..4.
	std::string spread;
	for (uint64_t seed = 1; seed <= 4; seed++)
	{
		auto p = params;
		p.builder.seed = seed;
		mrpt_gbaram::CMetricMapBuilderGBARAM b(p);
		for (std::size_t i = 0; i < log.scans.size(); i++)
			b.processScan(
				*gbaram_test::driverScan(log.scans[i], dev, static_cast<double>(i) / 80.0),
				std::nullopt);
		char buf[32];
		std::snprintf(buf, sizeof buf, " %.4f", byIndex(b.trajectory()).rmse_m);
		spread += buf;
	}
	std::printf(
		"[ live     ] ATE rmse: live %.4f m, offline same scans+stamps %.4f m; offline nominal stamps, "
		"seeds 1-4:%s m (%zu scans, lag median %.2f ms)\n",
		ateLive.rmse_m, ateOff.rmse_m, spread.c_str(), est.size(),
		gbaram_apps::percentile(live.lag_ms, 0.5));
	EXPECT_LT(ateOff.rmse_m, 0.30) << "the offline run itself must be good";
	EXPECT_LE(ateLive.rmse_m, 1.10 * ateOff.rmse_m) << "within 10% of offline";
	const auto& a = r.app->builder().trajectory();
	const auto& b = offline.trajectory();
	ASSERT_EQ(a.size(), b.size());
	std::size_t differ = 0;
	for (std::size_t i = 0; i < a.size(); i++)
		if (a[i].pose.x != b[i].pose.x || a[i].pose.y != b[i].pose.y ||
			a[i].pose.phi != b[i].pose.phi)
			differ++;
	EXPECT_EQ(differ, 0u) << "live and offline on identical input must agree exactly";

	// Replay: gbaram-slam on session.rawlog with the folder's config (same seed).
	const fs::path out2 = t.dir / "replay";
	gbaram_apps::SlamApp replay;
	const std::string cfg = (out / "config.ini").string(), raw = (out / "session.rawlog").string(),
					  o2 = out2.string();
	const char* argv[] = {"gbaram-slam", cfg.c_str(), raw.c_str(), "--out", o2.c_str(), "--quiet"};
	ASSERT_TRUE(replay.initialize(6, argv));
	ASSERT_EQ(replay.run(), 0);
	const auto& c = replay.builder().trajectory();
	ASSERT_EQ(a.size(), c.size());
	differ = 0;
	for (std::size_t i = 0; i < a.size(); i++)
		if (a[i].t != c[i].t || a[i].pose.x != c[i].pose.x || a[i].pose.y != c[i].pose.y ||
			a[i].pose.phi != c[i].pose.phi)
			differ++;
	EXPECT_EQ(differ, 0u) << "replay must give the same trajectory, bit for bit";
}

// ---------------------------------------------------------------- faults
struct FaultCase
{
	Fault fault;
	double value;
	const char* message;  //!< expected in an event ("" = the driver cannot tell)
};

class LiveFault : public ::testing::TestWithParam<FaultCase>
{
};

TEST_P(LiveFault, ReportedAndMappingContinues)
{
	const FaultCase fc = GetParam();
	const auto dev = gbaram_test::smallDevice(181);
	const auto log = gbaram_test::corridorLog(dev, 30, 0.5, 10.0);	// 300 scans, 15 m
	EmulatorOptions o;
	o.device = dev;
	o.rate_hz = 60;
	o.pause_while_down = true;
	ScipEmulator emu(o, log.scans);
	emu.start();
	TempDir t;
	const std::string ini = writeFile(t.dir / "live.ini", gbaram_test::liveIni(emu.port()));
	const fs::path out = t.dir / "out";
	::unsetenv("DISPLAY");	// --view must switch itself off
	::unsetenv("WAYLAND_DISPLAY");
	LiveRun r;
	std::chrono::steady_clock::time_point injected;
	double injectedStamp = 0;
	// (the --opt=value form of the options)
	runLive(r, emu, {ini, "--out=" + out.string(), "--seed=2", "--quiet", "--view"}, [&] {
		ASSERT_TRUE(gbaram_test::waitFor([&] { return emu.nextIndex() >= 100; }, 20s));
		injected = std::chrono::steady_clock::now();
		injectedStamp = mrpt::Clock::toDouble(mrpt::Clock::now());
		emu.inject(fc.fault, fc.value);
	});
	ASSERT_EQ(r.rc, 0);
	const auto& live = r.app->liveStats();
	const std::string events = allEvents(live);
	std::printf(
		"[ live     ] fault %s: %zu events\n%s", gbaram_scip::faultName(fc.fault),
		live.events.size(), events.c_str());
	const double tInj = std::chrono::duration<double>(injected - r.app->runStart()).count();
	if (*fc.message)
	{
		bool found = false;
		for (const auto& e : live.events)
			if (e.find(fc.message) != std::string::npos)
			{
				found = true;
				EXPECT_LE(eventTime(e) - tInj, 2.0) << "reported within 2 s: " << e;
				EXPECT_EQ(e.find('\n'), std::string::npos);
				break;
			}
		EXPECT_TRUE(found) << "no '" << fc.message << "' among the events";
	}
	// The map goes on: scans from before and after the fault, and the last
	// pose where the robot really is (the SSGA re-localized on the grid).
	const auto est = gbaram_apps::loadTrajectoryTxt((out / "trajectory.txt").string());
	std::size_t before = 0, after = 0;
	for (const auto& p : est)
	{
		if (p.t < injectedStamp) before++;
		if (p.t > injectedStamp + 0.5 +
				(fc.fault == Fault::Disconnect || fc.fault == Fault::Stall ? fc.value : 0))
			after++;
	}
	EXPECT_GE(before, 80u);
	EXPECT_GE(after, 100u);
	EXPECT_GE(est.size(), log.scans.size() - 10);
	const mrpt::poses::CPose2D g0(log.gt.front().pose), gN(log.gt.back().pose);
	const mrpt::poses::CPose2D truth = gN - g0, last(r.app->builder().currentPose());
	const double err = std::hypot(truth.x() - last.x(), truth.y() - last.y());
	std::printf(
		"[ live     ] fault %s: final position error %.3f m over %.1f m\n",
		gbaram_scip::faultName(fc.fault), err, truth.norm());
	EXPECT_LT(err, 0.25);
	EXPECT_TRUE(gbaram_apps::loadHybridMap(out.string()).trajectory.size() == est.size());
}

INSTANTIATE_TEST_SUITE_P(
	Faults, LiveFault,
	::testing::Values(
		FaultCase{Fault::Disconnect, 1.5, "link down"}, FaultCase{Fault::Stall, 1.5, "link down"},
		FaultCase{Fault::Garbage, 60, "bad scan from"},
		FaultCase{Fault::ShortScan, 3, "bad scan from"},
		// CHokuyoURG does not check SCIP checksums: a corrupted byte with a
		// stale checksum is accepted silently (one wrong range), so no
		// program using MRPT's driver can report it.
		FaultCase{Fault::ChecksumError, 3, ""}),
	[](const auto& tpi) { return std::string(gbaram_scip::faultName(tpi.param.fault)); });

// ---------------------------------------------------------------- signals
namespace
{
struct ProcessRun
{
	TempDir t;
	std::unique_ptr<ScipEmulator> emu;
	fs::path out;
	int pid = -1;
};

void startProcess(ProcessRun& p, const std::string& liveExtra)
{
	const auto dev = gbaram_test::smallDevice(181);
	static const auto log = gbaram_test::corridorLog(dev, 60, 0.5, 10.0);
	EmulatorOptions o;
	o.device = dev;
	o.rate_hz = 40;
	p.emu = std::make_unique<ScipEmulator>(o, log.scans);
	p.emu->start();
	const std::string ini = writeFile(
		p.t.dir / "live.ini", gbaram_test::liveIni(p.emu->port(), liveExtra));
	p.out = p.t.dir / "out";
	const std::string bin = gbaram_test::binary("apps/gbaram-slam-live");
	ASSERT_TRUE(fs::exists(bin)) << bin;
	p.pid = gbaram_test::spawn(
		{bin, ini, "--out", p.out.string(), "--quiet"}, (p.t.dir / "log.txt").string());
	ASSERT_GT(p.pid, 0);
}

std::size_t rawlogScans(const fs::path& f, bool& truncated)
{
	gbaram_apps::RawlogScanSource src(f.string());
	gbaram_apps::ScanRecord rec;
	std::size_t n = 0;
	while (src.next(rec)) n++;
	truncated = src.stats().truncated;
	return n;
}

std::string slurp(const fs::path& f)
{
	std::ifstream in(f);
	return std::string(std::istreambuf_iterator<char>(in), {});
}
}  // namespace

class LiveSlamStop : public ::testing::TestWithParam<int>
{
};

TEST_P(LiveSlamStop, WritesTheCompleteMapAndExitsZero)
{
	ProcessRun p;
	startProcess(p, "save_period_s = 0\n");
	ASSERT_TRUE(gbaram_test::waitFor([&] { return p.emu->stats().scans_sent >= 100; }, 20s))
		<< slurp(p.t.dir / "log.txt");
	::kill(p.pid, GetParam());
	const int rc = gbaram_test::waitChild(p.pid, 20s);
	EXPECT_EQ(rc, 0) << slurp(p.t.dir / "log.txt");
	for (const char* f :
		 {"trajectory.txt", "grid.gridmap.gz", "topology.graphml", "hybrid.png", "map.simplemap",
		  "summary.json", "config.ini", "live.json", "session.rawlog", "map.yaml", "map.pgm",
		  "trajectory.tum", "map.3Dscene"})
		EXPECT_TRUE(fs::exists(p.out / f)) << f;
	const auto map = gbaram_apps::loadHybridMap(p.out.string());
	bool truncated = true;
	const std::size_t n = rawlogScans(p.out / "session.rawlog", truncated);
	EXPECT_FALSE(truncated);
	EXPECT_EQ(map.trajectory.size(), n) << "every received scan processed before exiting";
	EXPECT_GE(n, 95u);
	EXPECT_NE(slurp(p.out / "live.json").find("\"stopped_by_signal\": true"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(
	Signals, LiveSlamStop, ::testing::Values(SIGINT, SIGTERM),
	[](const auto& tpi) { return std::string(tpi.param == SIGINT ? "SIGINT" : "SIGTERM"); });

TEST(LiveSlamProcess, SigkillLeavesTheLastPeriodicMapAndTheRawlog)
{
	ProcessRun p;
	startProcess(p, "save_period_s = 0.5\n");
	ASSERT_TRUE(gbaram_test::waitFor(
		[&] { return p.emu->stats().scans_sent >= 120 && fs::exists(p.out / "trajectory.txt"); },
		20s))
		<< slurp(p.t.dir / "log.txt");
	std::this_thread::sleep_for(300ms);
	::kill(p.pid, SIGKILL);
	const std::size_t sent = p.emu->stats().scans_sent;
	EXPECT_EQ(gbaram_test::waitChild(p.pid, 10s), 128 + SIGKILL);
	const auto map = gbaram_apps::loadHybridMap(p.out.string());  // throws if unreadable
	EXPECT_GE(map.trajectory.size(), 20u);
	EXPECT_GT(map.grid.getSizeX(), 10u);
	bool truncated = false;
	const std::size_t n = rawlogScans(p.out / "session.rawlog", truncated);
	// Everything received up to the kill (at most the scan in flight lost).
	EXPECT_GE(n + 2, sent) << "rawlog " << n << " scans, emulator sent " << sent;
	EXPECT_GE(n, map.trajectory.size());
	EXPECT_FALSE(fs::exists(p.out / "summary.json")) << "no final write after SIGKILL";
}
