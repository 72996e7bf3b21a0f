#include <gbaram_apps/run/CliOptions.h>
#include <gbaram_apps/run/StopSignals.h>
#include <gbaram_scip/EmulatorApp.h>
#include <gbaram_scip/ScanFeed.h>

#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <thread>

namespace gbaram_scip
{
using gbaram_apps::parseNonNegativeArg;

ScheduledFault parseScheduledFault(const std::string& s)
{
	const auto a = s.find(':'), b = s.find(':', a == std::string::npos ? a : a + 1);
	if (a == std::string::npos || b == std::string::npos)
		throw std::invalid_argument("--fault: expected T:kind:value, got '" + s + "'");
	ScheduledFault f;
	f.at_s = parseNonNegativeArg(s.substr(0, a), "--fault time");
	f.fault = parseFault(s.substr(a + 1, b - a - 1));
	f.value = parseNonNegativeArg(s.substr(b + 1), "--fault value");
	return f;
}

namespace
{
gbaram_apps::AppHelp emulatorHelp()
{
	gbaram_apps::AppHelp h;
	h.synopsis = "scip-emulator [options]";
	h.description =
		"A Hokuyo laser speaking SCIP 2.0 over TCP on 127.0.0.1 (never on other\n"
		"addresses), for MRPT's CHokuyoURG (IP_DIR = 127.0.0.1, PORT_DIR = the port).";
	h.footer = R"(Faults (--fault T:KIND:V, repeatable): disconnect:SECONDS (connections
are refused), stall:SECONDS, garbage:BYTES, checksum:SCANS, short:SCANS,
cut:SECONDS (the next scan stops halfway, the connection is reset, then
refused for SECONDS), hangup:COMMANDS (the connection is closed; each of
the next COMMANDS commands is answered, then the connection is reset).
Exit code: 0 done (also when stopped by Ctrl-C or SIGTERM), 1 bad input,
2 bad command line.)";
	return h;
}

/** parseUnsignedArg, at most `max`. */
uint64_t unsignedAtMost(const std::string& v, const std::string& opt, uint64_t max)
{
	const uint64_t n = gbaram_apps::parseUnsignedArg(v, opt);
	if (n > max)
		throw std::invalid_argument(
			opt + ": expected an integer 0.." + std::to_string(max) + ", got '" + v + "'");
	return n;
}
}  // namespace

EmulatorApp::EmulatorApp() : AppBase("scip-emulator", emulatorHelp())
{
	opts_.port = 10940;
}

void EmulatorApp::addOptions(CLI::App& cli)
{
	using namespace gbaram_apps;
	addParsedOption(
		cli, "--port", opts_.port, "N", "TCP port (default 10940; 0: any free port, printed)",
		[](const std::string& v) {
		return static_cast<uint16_t>(unsignedAtMost(v, "--port", 65535));
		});
	addTextOption(
		cli, "--rawlog", rawlog_, "FILE",
		"serve the 2D scans of FILE (.rawlog, .clf, .clf.gz); default: the\n"
		"built-in simulated room, as a UTM-30LX (1081 steps, 270 deg, 40 Hz)");
	addParsedOption(
		cli, "--laps", laps_, "N", "built-in room: laps round the room (default 3)",
		[](const std::string& v) {
		return static_cast<unsigned>(unsignedAtMost(v, "--laps", 1000000));
		});
	addPositiveOption(
		cli, "--speed", speed_, "V", "a speed", "built-in room: robot speed [m/s] (default 0.5)");
	addParsedOption(
		cli, "--rate", opts_.rate_hz, "HZ", "scans per second (default: the device's, 40)",
		[](const std::string& v) { return parseNonNegativeArg(v, "--rate"); });
	cli.add_flag("--loop", opts_.loop, "start again at the end (default: stop sending)");
	addParsedOption(
		cli, "--at-end", opts_.at_end, "MODE",
		"at the end (no --loop): idle (default: stop sending, then exit),\n"
		"close or reset (close the connection with FIN or RST, and every\n"
		"later one after its first answer, until Ctrl-C or --duration)",
		[](const std::string& v) {
		try
		{
			return parseAtEnd(v);
		}
		catch (const std::invalid_argument& e)
		{
			throw std::invalid_argument(std::string("--at-end: ") + e.what());
		}
		});
	cli.add_flag_callback(
		"--keep-running", [this] { opts_.pause_while_down = false; },
		"scans keep running while the link is down (default: they pause,\n"
		"as a robot that stops without its laser)");
	cli.add_option("--fault", fault_texts_, "at T s inject KIND (see below); repeatable")
		->type_name("T:KIND:V")
		->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
		->allow_extra_args(false);
	addParsedOption(
		cli, "--duration", duration_s_, "S",
		"stop after S seconds (default: until Ctrl-C / the end)",
		[](const std::string& v) { return parseNonNegativeArg(v, "--duration"); });
}

void EmulatorApp::configure()
{
	for (const auto& f : fault_texts_)
	{
		try
		{
			faults_.push_back(parseScheduledFault(f));
		}
		catch (const std::invalid_argument& e)
		{
			const std::string what = e.what();
			throw gbaram_apps::UsageError(
				what.rfind("--fault", 0) == 0 ? what : "--fault: " + what);
		}
	}
	if (!rawlog_.empty())
	{
		scans_ = scansFromLog(rawlog_, opts_.device);
		source_ = rawlog_;
	}
	else
	{
		const double hz = opts_.rate_hz > 0 ? opts_.rate_hz : opts_.device.scan_rpm / 60.0;
		scans_ = simulateScans(
			builtinRoom(), builtinRoomPath(speed_, hz, laps_), opts_.device, 0.01, 1);
		source_ = "built-in room, " + std::to_string(laps_) + " laps";
	}
}

int EmulatorApp::run()
{
	ScipEmulator emu(opts_, scans_);
	emu.start();
	std::printf(
		"scip-emulator: %s on 127.0.0.1:%u, %zu scans of %u steps\n", source_.c_str(), emu.port(),
		scans_.size(), opts_.device.steps());
	std::fflush(stdout);
	gbaram_apps::StopSignals stopSignals;
	const auto t0 = std::chrono::steady_clock::now();
	std::size_t nextFault = 0;
	while (!stopRequested())
	{
		std::this_thread::sleep_for(std::chrono::milliseconds(20));
		const double t =
			std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
		for (; nextFault < faults_.size(); nextFault++)
		{
			if (faults_[nextFault].at_s > t) break;
			emu.inject(faults_[nextFault].fault, faults_[nextFault].value);
			std::printf(
				"scip-emulator: t=%.1f s: fault %s %.1f\n", t, faultName(faults_[nextFault].fault),
				faults_[nextFault].value);
			std::fflush(stdout);
		}
		if (duration_s_ > 0 && t >= duration_s_) break;
		if (emu.stats().finished && opts_.at_end == AtEnd::Idle) break;
	}
	emu.stop();
	const auto st = emu.stats();
	std::printf(
		"scip-emulator: sent %zu scans over %zu connections (%zu commands, %zu faults, %zu "
		"resets)\n",
		st.scans_sent, st.connections, st.commands, st.faults_injected, st.resets);
	return 0;
}

}  // namespace gbaram_scip
