#include <gbaram_apps/live/LiveAppArgs.h>
#include <gbaram_apps/run/CliOptions.h>

namespace gbaram_apps
{
AppHelp liveHelp()
{
	AppHelp h;
	h.synopsis = "gbaram-slam-live [options] CONFIG.ini";
	h.description =
		"Live odometry-free SSGA laser SLAM (Genetic Bayesian ARAM) on a 2D laser\n"
		"read through MRPT's sensor drivers (e.g. a Hokuyo with CHokuyoURG).";
	h.footer = R"(CONFIG.ini sections: [LIDAR_SENSOR] (driver = CHokuyoURG, IP_DIR /
PORT_DIR or COM_port_LIN, pose_x.., process_rate: as in rawlog-grabber),
[LIVE] (saving, backlog policy, reconnection), [MappingApplication]
logOutput_dir and the gbaram-slam sections [GBARAM] [GRID] [SSGA] [MATCHER]
[LOOP_CLOSURE] [TOPOLOGY] [ARAM]. See config/gbaram-slam-live-hokuyo.ini
(Ethernet) and config/gbaram-slam-live-hokuyo-usb.ini.

Stop with Ctrl-C (SIGINT) or SIGTERM: the sensor stops, queued scans are
processed, the final map is written. Writes into DIR the files of
gbaram-slam (trajectory.txt with the driver's timestamps, grid.gridmap.gz,
topology.graphml, hybrid.png, map.simplemap, summary.json, config.ini ...),
session.rawlog (every observation as it arrived; replay it with
`gbaram-slam DIR/config.ini DIR/session.rawlog`) and live.json (lag, drops,
link events). The hybrid map files are rewritten every [LIVE] save_period_s.
Exit code: 0 done (also when stopped by Ctrl-C or SIGTERM), 1 bad input or
no scan ever arrived, 2 bad command line.)";
	return h;
}

void addLiveOptions(CLI::App& cli, LiveAppArgs& a)
{
	addConfigOptions(cli, a.config_file, a.out_dir, a.overrides, "gbaram_live_out");
	cli.add_flag(
		"--view", a.view,
		"live 2D view of the map (off, with a note, without a\n"
		"display)");
	addPositiveOption(
		cli, "--duration", a.duration_s, "S", "seconds", "stop after S seconds (as Ctrl-C)");
}

}  // namespace gbaram_apps
