/* gbaram-slam-live (the real program) when the laser's link is cut for 3 s
 * while the robot keeps driving: the emulator's scan list goes on during
 * the outage (pause_while_down off), so the first scan after the
 * reconnection is metres away from the last one before it. Trusting the
 * constant-velocity prior across the gap left the robot ~5 m off for good
 * and the mapping then drew a second, shifted copy of the corridor. The
 * builder must see the gap, find the robot again on the map built so far
 * (within 2 s of data after the link came back, 0.3 m of the truth) and
 * only then map on. The truth is the simulated world's path, the map frame
 * the first scan's pose. */
#include <Files.h>
#include <TempDir.h>
#include <gbaram_apps/io/HybridMap.h>
#include <gbaram_apps/io/RawlogScanSource.h>
#include <gtest/gtest.h>
#include <mrpt/math/wrap2pi.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/system/datetime.h>
#include <nlohmann/json.hpp>

#include <signal.h>

#include <cmath>
#include <sstream>
#include <thread>

#include "LiveRig.h"

using namespace std::chrono_literals;
using gbaram_scip::EmulatorOptions;
using gbaram_scip::Fault;
using gbaram_scip::ScipEmulator;

namespace
{
constexpr double kHz = 20, kSpeed = 1.0;  // a robot at 1 m/s, a 20 Hz laser

/** Stamps of the scans gbaram-slam-live received, in arrival order. */
std::vector<double> receivedStamps(const std::string& rawlog)
{
	gbaram_apps::RawlogScanSource src(rawlog);
	gbaram_apps::ScanRecord rec;
	std::vector<double> t;
	while (src.next(rec)) t.push_back(mrpt::Clock::toDouble(rec.scan->timestamp));
	return t;
}

struct Truth
{
	std::vector<double> t;	//!< stamp of each received scan
	std::vector<mrpt::math::TPose2D> pose;	//!< its true pose in the map frame
	double gapStart = 0, gapEnd = 0;  //!< stamps either side of the outage
	std::size_t skipped = 0;  //!< scans of the list never delivered
};

/** Pairs the received scans with the list indices the emulator sent: the
 * scans before the outage from the start, those after it from the end (a
 * scan lost in the reset socket cannot shift the pairing). */
Truth pairWithTruth(
	const std::vector<double>& stamps, const std::vector<std::size_t>& sent,
	const mrpt_gbaram::Trajectory& gt)
{
	Truth tr;
	std::size_t k = 1;
	while (k < stamps.size() && stamps[k] - stamps[k - 1] < 1.0) k++;
	std::size_t j = 1;
	while (j < sent.size() && sent[j] == sent[j - 1] + 1) j++;
	if (k >= stamps.size() || j >= sent.size() || stamps.size() > sent.size()) return tr;
	tr.gapStart = stamps[k - 1];
	tr.gapEnd = stamps[k];
	tr.skipped = sent[j] - sent[j - 1] - 1;
	const mrpt::poses::CPose2D origin(gt[sent[0]].pose);
	for (std::size_t i = 0; i < stamps.size(); i++)
	{
		const std::size_t idx = i < k ? sent[i] : sent[sent.size() - (stamps.size() - i)];
		tr.t.push_back(stamps[i]);
		tr.pose.push_back((mrpt::poses::CPose2D(gt[idx].pose) - origin).asTPose());
	}
	return tr;
}

struct PoseError
{
	double xy = 0, phi = 0;	 //!< [m], [rad]
};

PoseError errorAt(const Truth& tr, double t, const mrpt::math::TPose2D& p)
{
	for (std::size_t i = 0; i < tr.t.size(); i++)
		if (std::abs(tr.t[i] - t) < 1e-4)
			return {
				std::hypot(p.x - tr.pose[i].x, p.y - tr.pose[i].y),
				std::abs(mrpt::math::wrapToPi(p.phi - tr.pose[i].phi))};
	return {1e9, 1e9};	// a pose for a scan that was never received
}
}  // namespace

TEST(LiveRelocalization, RobotMovingThroughA3sCutIsFoundAgainWithin2s)
{
	const auto dev = gbaram_test::smallDevice(181);
	// 18 s: 5 s of mapping, the cut (with the reconnection ~4 s, ~3.5 m
	// driven), then the first corner and the next corridor.
	const auto log = gbaram_test::corridorLog(dev, 18, kSpeed, kHz);
	EmulatorOptions o;
	o.device = dev;
	o.rate_hz = kHz;
	o.pause_while_down = false;	 // the robot keeps driving
	ScipEmulator emu(o, log.scans);
	emu.start();
	gbaram_test::TempDir tmp("livereloc");
	const std::string ini = tmp.write(
		"live.ini",
		gbaram_test::liveIni(
			emu.port(),
			"save_period_s = 0\nreconnect_backoff_max_s = 1\nstop_timeout_s = 2\n"
			"\n[GBARAM]\nseed = 1\n"));
	const std::string out = tmp.path("out"), logFile = tmp.path("log.txt");
	const int pid = gbaram_test::spawn(
		{gbaram_test::binary("apps/gbaram-slam-live"), ini, "--out", out, "--quiet"}, logFile);
	ASSERT_GT(pid, 0);
	ASSERT_TRUE(gbaram_test::waitFor([&] { return emu.stats().scans_sent >= 5 * kHz; }, 30s))
		<< gbaram_test::readFile(logFile);
	emu.inject(Fault::Cut, 3.0);
	EXPECT_TRUE(gbaram_test::waitFor([&] { return emu.stats().finished; }, 60s));
	std::this_thread::sleep_for(1s);  // the last scans reach the app
	::kill(pid, SIGINT);
	ASSERT_EQ(gbaram_test::waitChild(pid, 60s), 0) << gbaram_test::readFile(logFile);

	const auto map = gbaram_apps::loadHybridMap(out);
	const Truth tr = pairWithTruth(
		receivedStamps(out + "/session.rawlog"), emu.stats().sent_index, log.gt);
	ASSERT_FALSE(tr.t.empty()) << "no outage in the received scans";
	ASSERT_GE(tr.gapEnd - tr.gapStart, 3.0);
	ASSERT_GE(tr.skipped, static_cast<std::size_t>(3 * kHz)) << "the robot drove on";

	// Found again within 2 s of data after the link came back ...
	std::optional<double> fixedAt;
	std::ostringstream seen;  // the first poses after the outage, for a failure
	for (const auto& e : map.trajectory)
	{
		const PoseError err = errorAt(tr, e.t, e.pose);
		if (e.t >= tr.gapEnd && e.t < tr.gapEnd + 3)
			seen << "\n  t=+" << e.t - tr.gapEnd << " s: " << err.xy << " m, "
				 << mrpt::RAD2DEG(err.phi) << " deg";
		if (e.t >= tr.gapEnd && !fixedAt && err.xy < 0.3 && err.phi < mrpt::DEG2RAD(3.0))
			fixedAt = e.t;
	}
	ASSERT_TRUE(fixedAt) << "never found again after the outage:" << seen.str() << "\n"
						 << gbaram_test::readFile(out + "/live.json");
	EXPECT_LE(*fixedAt - tr.gapEnd, 2.0);
	// ... and every pose, before and after, stays on the truth: no pose on
	// the way (a scan without a fix has none) and a map not corrupted.
	std::size_t after = 0;
	for (const auto& e : map.trajectory)
	{
		const PoseError err = errorAt(tr, e.t, e.pose);
		EXPECT_LT(err.xy, 0.3) << "t = " << e.t - tr.gapEnd << " s after the link came back";
		EXPECT_LT(err.phi, mrpt::DEG2RAD(3.0)) << "t = " << e.t - tr.gapEnd << " s";
		after += e.t >= tr.gapEnd ? 1 : 0;
	}
	EXPECT_GE(after, static_cast<std::size_t>(8 * kHz)) << "mapping went on after the fix";

	// live.json reports the outage's gap and the re-localization.
	const std::string text = gbaram_test::readFile(out + "/live.json");
	const auto live = nlohmann::json::parse(text);
	const auto& g = live.at("gap_relocalization");
	EXPECT_EQ(g.at("gaps"), 1) << text;
	EXPECT_EQ(g.at("fixes"), 1) << text;
	EXPECT_FALSE(g.at("searching").get<bool>());
	ASSERT_EQ(g.at("time_to_fix_s").size(), 1u) << text;
	EXPECT_NEAR(g.at("time_to_fix_s")[0].get<double>(), *fixedAt - tr.gapEnd, 1e-3);
	EXPECT_NEAR(g.at("gap_s")[0].get<double>(), tr.gapEnd - tr.gapStart, 1e-3);
	bool reported = false;
	for (const auto& e : live.at("events"))
		reported = reported || e.get<std::string>().find("re-localized") != std::string::npos;
	EXPECT_TRUE(reported) << text;
}
