/* gbaram_apps — the command line of gbaram-slam-live (CLI11). */
#pragma once

#include <gbaram_apps/run/AppBase.h>

#include <optional>
#include <string>

namespace gbaram_apps
{
struct LiveAppArgs
{
	std::string config_file, out_dir;
	ConfigOverrides overrides;	//!< --seed
	std::optional<double> duration_s;
	bool view = false, quiet = false;
};

/** The --help text besides the options. */
AppHelp liveHelp();

/** CONFIG.ini, --out, --seed, --view, --duration (not --quiet: the app
 * base adds it). */
void addLiveOptions(CLI::App& cli, LiveAppArgs& a);

}  // namespace gbaram_apps
