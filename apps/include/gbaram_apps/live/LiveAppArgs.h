/* gbaram_apps — the command line of gbaram-slam-live. */
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace gbaram_apps
{
struct LiveAppArgs
{
	std::string config_file, out_dir;
	std::optional<uint64_t> seed;
	std::optional<double> duration_s;
	bool view = false, quiet = false, help = false, version = false;
};

/** Throws std::invalid_argument with a one-line message on bad usage. */
LiveAppArgs parseLiveArgs(int argc, const char* const* argv);
std::string liveUsage();

}  // namespace gbaram_apps
