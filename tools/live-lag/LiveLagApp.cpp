#include "LiveLagApp.h"

#include <gbaram_apps/run/ArgParse.h>
#include <gbaram_apps/io/AtomicFile.h>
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

bool LiveLagApp::initialize(int argc, const char* const* argv)
{
	for (int i = 1; i < argc; i++)
	{
		const std::string s = argv[i];
		auto num = [&]() {
			if (i + 1 >= argc) throw std::runtime_error("gbaram-live-lag: " + s + " needs a value");
			try
			{
				return gbaram_apps::parsePositiveArg(argv[++i], s, "a number");
			}
			catch (const std::invalid_argument& e)
			{
				throw std::runtime_error(std::string("gbaram-live-lag: ") + e.what());
			}
		};
		if (s == "-h" || s == "--help")
		{
			std::puts(
				"Usage: gbaram-live-lag [--seconds S] [--rate HZ] [--beams N] [--config INI] [--out DIR]\n"
				"End-to-end lag of gbaram-slam-live against the SCIP 2.0 emulator (built-in room)\n"
				"through MRPT's CHokuyoURG, in one process. Defaults: 60 s, 40 Hz, 1081 beams\n"
				"(a UTM-30LX), SLAM defaults; --config adds an INI's SLAM/[LIVE] sections.\n"
				"Prints median/p95/max lag and drops; writes DIR/lag.json and the map.");
			return false;
		}
		else if (s == "--seconds") seconds_ = num();
		else if (s == "--rate") rate_ = num();
		else if (s == "--beams") beams_ = static_cast<unsigned>(num());
		else if (s == "--out")
		{
			if (i + 1 >= argc) throw std::runtime_error("gbaram-live-lag: --out needs a value");
			out_ = argv[++i];
		}
		else if (s == "--config")
		{
			if (i + 1 >= argc) throw std::runtime_error("gbaram-live-lag: --config needs a value");
			config_ = argv[++i];
		}
		else throw std::runtime_error("gbaram-live-lag: unknown option '" + s + "' (see --help)");
	}
	if (beams_ < 10 || beams_ > 9999) throw std::runtime_error("gbaram-live-lag: --beams must be in 10..9999");
	return true;
}

int LiveLagApp::run()
{
	const gbaram_scip::EmulatorOptions o = emulatorOptions(beams_, rate_);
	const unsigned laps = static_cast<unsigned>(seconds_ / 30) + 2;
	gbaram_scip::ScipEmulator emu(o, gbaram_scip::simulateScans(gbaram_scip::builtinRoom(),
										 gbaram_scip::builtinRoomPath(0.5, rate_, laps), o.device, 0.01, 1));
	emu.start();
	fs::create_directories(out_);
	const std::string iniPath = writeLagIni(out_, config_, emu.port());
	gbaram_apps::LiveSlamApp app;
	const std::string dur = std::to_string(seconds_), outMap = (fs::path(out_) / "map").string();
	const char* argv[] = {"gbaram-slam-live", iniPath.c_str(), "--out", outMap.c_str(), "--duration", dur.c_str(), "--quiet"};
	if (!app.initialize(7, argv)) return 1;
	const int rc = app.run();
	emu.stop();
	if (rc != 0) return rc;
	const auto st = emu.stats();
	const auto& live = app.liveStats();
	std::vector<double> lag;
	for (std::size_t i = 0; i < live.seq.size(); i++)
		if (live.seq[i] < st.sent_at_s.size()) lag.push_back(1000 * (live.pose_at_s[i] - st.sent_at_s[live.seq[i]]));
	// Scans sent in the last moments before the stop are in flight, not lost.
	const std::size_t dropped = live.scans_dropped + (st.scans_sent > live.scans_received + 2
															 ? st.scans_sent - live.scans_received - 2 : 0);
	const double med = gbaram_apps::percentile(lag, 0.5), p95 = gbaram_apps::percentile(lag, 0.95),
				 mx = lag.empty() ? 0 : *std::max_element(lag.begin(), lag.end());
	char json[600];
	std::snprintf(json, sizeof json,
		"{\n  \"beams\": %u,\n  \"rate_hz\": %.1f,\n  \"seconds\": %.1f,\n  \"scans_sent\": %zu,\n"
		"  \"scans_received\": %zu,\n  \"scans_processed\": %zu,\n  \"scans_dropped\": %zu,\n"
		"  \"e2e_lag_ms\": {\"median\": %.3f, \"p95\": %.3f, \"max\": %.3f},\n"
		"  \"driver_to_pose_ms\": {\"median\": %.3f, \"p95\": %.3f},\n  \"hardware_threads\": %u\n}\n",
		o.device.steps(), rate_, seconds_, st.scans_sent, live.scans_received, live.scans_processed, dropped, med, p95,
		mx, gbaram_apps::percentile(live.lag_ms, 0.5), gbaram_apps::percentile(live.lag_ms, 0.95),
		std::thread::hardware_concurrency());
	gbaram_apps::writeTextAtomically((fs::path(out_) / "lag.json").string(), json);
	std::printf(
		"gbaram-live-lag: %u beams at %.0f Hz for %.0f s: sent %zu, received %zu, processed %zu, dropped %zu\n"
		"  end-to-end lag (socket write -> pose): median %.2f ms, p95 %.2f ms, max %.2f ms\n"
		"  driver hand-over -> pose: median %.2f ms, p95 %.2f ms\n",
		o.device.steps(), rate_, seconds_, st.scans_sent, live.scans_received, live.scans_processed, dropped, med,
		p95, mx, gbaram_apps::percentile(live.lag_ms, 0.5), gbaram_apps::percentile(live.lag_ms, 0.95));
	return 0;
}

}  // namespace gbaram_live_lag
