#include "LiveLagApp.h"

#include <gbaram_apps/io/AtomicFile.h>
#include <gbaram_apps/io/JsonText.h>
#include <gbaram_apps/run/CliOptions.h>
#include <gbaram_apps/live/LiveSlamApp.h>
#include <gbaram_apps/run/Percentile.h>
#include <gbaram_scip/ScanFeed.h>
#include <gbaram_scip/ScipEmulator.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace gbaram_live_lag
{
namespace fs = std::filesystem;

namespace
{
gbaram_apps::AppHelp lagHelp()
{
	gbaram_apps::AppHelp h;
	h.synopsis = "gbaram-live-lag [--seconds S] [--rate HZ] [--beams N] [--config INI] [--out DIR]";
	h.description =
		"End-to-end lag of gbaram-slam-live against the SCIP 2.0 emulator (built-in room)\n"
		"through MRPT's CHokuyoURG, in one process.";
	h.footer = R"(Defaults: 60 s, 40 Hz, 1081 beams (a UTM-30LX), SLAM defaults. The lag of a
scan is the time from its leaving the emulator's socket to its pose being
known. Prints median/p95/max lag and drops; writes DIR/lag.json (beams,
rate_hz, seconds, scans_sent, scans_received, scans_processed,
scans_dropped, e2e_lag_ms, driver_to_pose_ms, hardware_threads), DIR/lag.ini
and the map in DIR/map.
Exit code: 0 done, 1 runtime error, 2 bad command line.)";
	return h;
}

/** The emulated laser: a UTM-30LX, or a device of `beams` steps. */
gbaram_scip::EmulatorOptions emulatorOptions(unsigned beams, double rateHz)
{
	gbaram_scip::EmulatorOptions o;
	if (beams != o.device.steps()) o.device = gbaram_scip::ScipDeviceInfo::ofSteps(beams);
	o.rate_hz = rateHz;
	return o;
}

/** OUT/lag.ini: the INI `config` (if any) and a [LIDAR_SENSOR] section for
 * CHokuyoURG on the emulator's port. Returns its path. */
std::string writeLagIni(const std::string& out, const std::string& config, uint16_t port)
{
	std::string extra;
	if (!config.empty())
	{
		std::ifstream f(config);
		if (!f) throw std::runtime_error("cannot open config '" + config + "': no such file");
		std::stringstream ss;
		ss << f.rdbuf();
		extra = ss.str();
	}
	std::ostringstream ini;
	ini << extra << "\n[LIDAR_SENSOR]\ndriver = CHokuyoURG\nIP_DIR = 127.0.0.1\nPORT_DIR = " << port
		<< "\nprocess_rate = 80\n";
	const std::string iniPath = (fs::path(out) / "lag.ini").string();
	gbaram_apps::writeTextAtomically(iniPath, ini.str());
	return iniPath;
}
}  // namespace

LiveLagApp::LiveLagApp() : AppBase("gbaram-live-lag", lagHelp()) {}

void LiveLagApp::addOptions(CLI::App& cli)
{
	using namespace gbaram_apps;
	addPositiveOption(cli, "--seconds", seconds_, "S", "seconds", "how long to run (default 60)");
	addPositiveOption(cli, "--rate", rate_, "HZ", "a rate", "scans per second (default 40)");
	addParsedOption(
		cli, "--beams", beams_, "N", "steps of the laser, 10..9999 (default 1081)",
		[](const std::string& v) {
		const uint64_t n = parseUnsignedArg(v, "--beams");
		if (n < 10 || n > 9999)
			throw std::invalid_argument("--beams: expected an integer 10..9999, got '" + v + "'");
		return static_cast<unsigned>(n);
		});
	addTextOption(
		cli, "--config", config_, "INI",
		"adds this INI's SLAM and [LIVE] sections (default: SLAM defaults)");
	addTextOption(cli, "--out", out_, "DIR", "output folder (default live-lag-out)");
}

int LiveLagApp::run()
{
	const gbaram_scip::EmulatorOptions o = emulatorOptions(beams_, rate_);
	const unsigned laps = static_cast<unsigned>(seconds_ / 30) + 2;
	gbaram_scip::ScipEmulator emu(
		o,
		gbaram_scip::simulateScans(
			gbaram_scip::builtinRoom(), gbaram_scip::builtinRoomPath(0.5, rate_, laps), o.device,
			0.01, 1));
	emu.start();
	fs::create_directories(out_);
	const std::string iniPath = writeLagIni(out_, config_, emu.port());
	gbaram_apps::LiveSlamApp app;
	const std::string dur = std::to_string(seconds_), outMap = (fs::path(out_) / "map").string();
	const char* argv[] = {"gbaram-slam-live", iniPath.c_str(), "--out",	 outMap.c_str(),
						  "--duration",		  dur.c_str(),	   "--quiet"};
	if (!app.initialize(7, argv)) return 1;
	const int rc = app.run();
	emu.stop();
	if (rc != 0) return rc;
	const auto st = emu.stats();
	const auto& live = app.liveStats();
	std::vector<double> lag;
	for (std::size_t i = 0; i < live.seq.size(); i++)
		if (live.seq[i] < st.sent_at_s.size())
			lag.push_back(1000 * (live.pose_at_s[i] - st.sent_at_s[live.seq[i]]));
	// Scans sent in the last moments before the stop are in flight, not lost.
	const std::size_t dropped = live.scans_dropped +
		(st.scans_sent > live.scans_received + 2 ? st.scans_sent - live.scans_received - 2 : 0);
	const double med = gbaram_apps::percentile(lag, 0.5), p95 = gbaram_apps::percentile(lag, 0.95),
				 mx = lag.empty() ? 0 : *std::max_element(lag.begin(), lag.end());
	using gbaram_apps::roundedFixed;
	gbaram_apps::Json j;
	j["beams"] = o.device.steps();
	j["rate_hz"] = roundedFixed(rate_, 1);
	j["seconds"] = roundedFixed(seconds_, 1);
	j["scans_sent"] = st.scans_sent;
	j["scans_received"] = live.scans_received;
	j["scans_processed"] = live.scans_processed;
	j["scans_dropped"] = dropped;
	j["e2e_lag_ms"] = {
		{"median", roundedFixed(med, 3)},
		{"p95", roundedFixed(p95, 3)},
		{"max", roundedFixed(mx, 3)}};
	j["driver_to_pose_ms"] = {
		{"median", roundedFixed(gbaram_apps::percentile(live.lag_ms, 0.5), 3)},
		{"p95", roundedFixed(gbaram_apps::percentile(live.lag_ms, 0.95), 3)}};
	j["hardware_threads"] = std::thread::hardware_concurrency();
	gbaram_apps::writeTextAtomically(
		(fs::path(out_) / "lag.json").string(), gbaram_apps::jsonText(j));
	std::printf(
		"gbaram-live-lag: %u beams at %.0f Hz for %.0f s: sent %zu, received %zu, processed %zu, dropped %zu\n"
		"  end-to-end lag (socket write -> pose): median %.2f ms, p95 %.2f ms, max %.2f ms\n"
		"  driver hand-over -> pose: median %.2f ms, p95 %.2f ms\n",
		o.device.steps(), rate_, seconds_, st.scans_sent, live.scans_received, live.scans_processed,
		dropped, med, p95, mx, gbaram_apps::percentile(live.lag_ms, 0.5),
		gbaram_apps::percentile(live.lag_ms, 0.95));
	return 0;
}

}  // namespace gbaram_live_lag
