#include <gbaram_scip/EmulatorApp.h>
#include <gbaram_scip/ScanFeed.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <stdexcept>
#include <thread>

namespace gbaram_scip
{
namespace
{
std::atomic<bool> g_stop{false};
extern "C" void onSignal(int) { g_stop = true; }

double number(const std::string& v, const std::string& what)
{
	std::size_t used = 0;
	double d = 0;
	try
	{
		d = std::stod(v, &used);
	}
	catch (const std::exception&)
	{
		used = 0;
	}
	if (used != v.size() || v.empty() || d < 0)
		throw std::invalid_argument(what + ": expected a non-negative number, got '" + v + "'");
	return d;
}
}  // namespace

ScheduledFault parseScheduledFault(const std::string& s)
{
	const auto a = s.find(':'), b = s.find(':', a == std::string::npos ? a : a + 1);
	if (a == std::string::npos || b == std::string::npos)
		throw std::invalid_argument("--fault: expected T:kind:value, got '" + s + "'");
	ScheduledFault f;
	f.at_s = number(s.substr(0, a), "--fault time");
	f.fault = parseFault(s.substr(a + 1, b - a - 1));
	f.value = number(s.substr(b + 1), "--fault value");
	return f;
}

std::string EmulatorApp::usage()
{
	return R"(Usage: scip-emulator [options]

A Hokuyo laser speaking SCIP 2.0 over TCP on 127.0.0.1 (never on other
addresses), for MRPT's CHokuyoURG (IP_DIR = 127.0.0.1, PORT_DIR = the port).

  --port N          TCP port (default 10940; 0: any free port, printed)
  --rawlog FILE     serve the 2D scans of FILE (.rawlog, .clf, .clf.gz);
                    default: the built-in simulated room, as a UTM-30LX
                    (1081 steps, 270 deg, 40 Hz)
  --laps N          built-in room: laps round the room (default 3)
  --speed V         built-in room: robot speed [m/s] (default 0.5)
  --rate HZ         scans per second (default: the device's, 40)
  --loop            start again at the end (default: stop sending)
  --keep-running    scans keep running while the link is down (default:
                    they pause, as a robot that stops without its laser)
  --fault T:KIND:V  at T s inject KIND: disconnect:SECONDS, stall:SECONDS,
                    garbage:BYTES, checksum:SCANS, short:SCANS (repeatable)
  --duration S      stop after S seconds (default: until Ctrl-C / the end)
  -h, --help        this text
)";
}

bool EmulatorApp::initialize(int argc, const char* const* argv)
{
	opts_.port = 10940;
	std::string rawlog;
	unsigned laps = 3;
	double speed = 0.5;
	try
	{
		for (int i = 1; i < argc; i++)
		{
			const std::string s = argv[i];
			auto value = [&]() -> std::string {
				if (i + 1 >= argc) throw std::invalid_argument(s + " needs a value");
				return argv[++i];
			};
			if (s == "-h" || s == "--help")
			{
				std::fputs(usage().c_str(), stdout);
				return false;
			}
			else if (s == "--port")
			{
				const double p = number(value(), s);
				if (p > 65535) throw std::invalid_argument("--port: must be <= 65535");
				opts_.port = static_cast<uint16_t>(p);
			}
			else if (s == "--rawlog") rawlog = value();
			else if (s == "--laps") laps = static_cast<unsigned>(number(value(), s));
			else if (s == "--speed") speed = number(value(), s);
			else if (s == "--rate") opts_.rate_hz = number(value(), s);
			else if (s == "--loop") opts_.loop = true;
			else if (s == "--keep-running") opts_.pause_while_down = false;
			else if (s == "--fault") faults_.push_back(parseScheduledFault(value()));
			else if (s == "--duration") duration_s_ = number(value(), s);
			else throw std::invalid_argument("unknown option '" + s + "' (see --help)");
		}
		if (speed <= 0) throw std::invalid_argument("--speed: must be > 0");
	}
	catch (const std::invalid_argument& e)
	{
		throw std::runtime_error(std::string("scip-emulator: ") + e.what());
	}
	if (!rawlog.empty())
	{
		scans_ = scansFromLog(rawlog, opts_.device);
		source_ = rawlog;
	}
	else
	{
		const double hz = opts_.rate_hz > 0 ? opts_.rate_hz : opts_.device.scan_rpm / 60.0;
		scans_ = simulateScans(builtinRoom(), builtinRoomPath(speed, hz, laps), opts_.device, 0.01, 1);
		source_ = "built-in room, " + std::to_string(laps) + " laps";
	}
	return true;
}

int EmulatorApp::run()
{
	ScipEmulator emu(opts_, scans_);
	emu.start();
	std::printf("scip-emulator: %s on 127.0.0.1:%u, %zu scans of %u steps\n", source_.c_str(),
		emu.port(), scans_.size(), opts_.device.steps());
	std::fflush(stdout);
	g_stop = false;
	std::signal(SIGINT, onSignal);
	std::signal(SIGTERM, onSignal);
	const auto t0 = std::chrono::steady_clock::now();
	std::size_t nextFault = 0;
	while (!g_stop)
	{
		std::this_thread::sleep_for(std::chrono::milliseconds(20));
		const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
		for (; nextFault < faults_.size(); nextFault++)
		{
			if (faults_[nextFault].at_s > t) break;
			emu.inject(faults_[nextFault].fault, faults_[nextFault].value);
			std::printf("scip-emulator: t=%.1f s: fault %s %.1f\n", t,
				faultName(faults_[nextFault].fault), faults_[nextFault].value);
			std::fflush(stdout);
		}
		if (duration_s_ > 0 && t >= duration_s_) break;
		if (emu.stats().finished) break;
	}
	emu.stop();
	const auto st = emu.stats();
	std::printf("scip-emulator: sent %zu scans over %zu connections (%zu commands, %zu faults)\n",
		st.scans_sent, st.connections, st.commands, st.faults_injected);
	return 0;
}

}  // namespace gbaram_scip
