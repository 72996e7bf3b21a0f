#include <gbaram_apps/run/ArgParse.h>
#include <gbaram_apps/live/LiveAppArgs.h>

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <vector>

namespace gbaram_apps
{
std::string liveUsage()
{
	return R"(Usage: gbaram-slam-live CONFIG.ini [--out DIR] [--seed N] [--view] [options]

Live odometry-free SSGA laser SLAM (Genetic Bayesian ARAM) on a 2D laser
read through MRPT's sensor drivers (e.g. a Hokuyo with CHokuyoURG).

  CONFIG.ini      INI file: [LIDAR_SENSOR] (driver = CHokuyoURG, IP_DIR /
                  PORT_DIR or COM_port_LIN, pose_x.., process_rate: as in
                  rawlog-grabber), [LIVE], [MappingApplication] and the
                  gbaram-slam sections [GBARAM] [GRID] [SSGA] [MATCHER]
                  [LOOP_CLOSURE] [TOPOLOGY] [ARAM]. See
                  config/gbaram-slam-live-hokuyo.ini (Ethernet) and
                  config/gbaram-slam-live-hokuyo-usb.ini.
Options:
  --out DIR       output folder (default: [MappingApplication]
                  logOutput_dir, else ./gbaram_live_out)
  --seed N        random seed (overrides [GBARAM] seed)
  --view          live 2D view of the map (off, with a note, without a display)
  --duration S    stop after S seconds (as Ctrl-C)
  --quiet         no status line, no option dump
  --version       print the version
  -h, --help      this text

Stop with Ctrl-C (SIGINT) or SIGTERM: the sensor stops, queued scans are
processed, the final map is written, exit code 0. Writes into DIR the files
of gbaram-slam (trajectory.txt with the driver's timestamps, grid.gridmap.gz,
topology.graphml, hybrid.png, map.simplemap, summary.json, config.ini ...),
session.rawlog (every observation as it arrived; replay it with
`gbaram-slam DIR/config.ini DIR/session.rawlog`) and live.json (lag, drops,
link events). The hybrid map files are rewritten every [LIVE] save_period_s.
)";
}

LiveAppArgs parseLiveArgs(int argc, const char* const* argv)
{
	LiveAppArgs a;
	std::vector<std::string> pos;
	for (int i = 1; i < argc; i++)
	{
		const std::string s = argv[i];
		auto value = [&]() -> std::string {
			if (i + 1 >= argc) throw std::invalid_argument(s + " needs a value");
			return argv[++i];
		};
		if (s == "-h" || s == "--help") a.help = true;
		else if (s == "--version") a.version = true;
		else if (s == "--view") a.view = true;
		else if (s == "--quiet" || s == "-q") a.quiet = true;
		else if (s == "--out") a.out_dir = value();
		else if (s == "--seed")
			a.seed = parseUnsignedArg(value(), s);
		else if (s == "--duration")
			a.duration_s = parsePositiveArg(value(), s, "seconds");
		else if (!s.empty() && s[0] == '-')
			throw std::invalid_argument("unknown option '" + s + "' (see --help)");
		else
			pos.push_back(s);
	}
	if (a.help || a.version) return a;
	if (pos.empty()) throw std::invalid_argument("missing CONFIG.ini (see --help)");
	if (pos.size() > 1) throw std::invalid_argument("too many arguments (see --help)");
	a.config_file = pos[0];
	return a;
}

}  // namespace gbaram_apps
