/* gbaram_apps — the offline SLAM application behind `gbaram-slam`:
 * a rawlog or CARMEN log in, the map folder out. A class with
 * initialize(argc, argv) and run(), like MRPT's ICP_SLAM_App_Base, so a test
 * can drive the whole app and look at its results. */
#pragma once

#include <gbaram_apps/io/OutputFolder.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/system/COutputLogger.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace gbaram_apps
{
/** What the command line asked for. */
struct SlamAppArgs
{
	std::string config_file, dataset, out_dir;
	std::optional<uint64_t> seed;
	std::optional<bool> odometry;
	bool quiet = false, verbose = false, help = false, version = false;
	std::optional<std::size_t> max_scans;
};

/** Parses `gbaram-slam` arguments; throws std::invalid_argument with a
 * one-line message on bad usage. */
SlamAppArgs parseSlamArgs(int argc, const char* const* argv);

/** The --help text. */
std::string slamUsage();

class SlamApp : public mrpt::system::COutputLogger
{
   public:
	SlamApp();

	/** Parses arguments and loads the INI. Throws std::runtime_error (one
	 * line, naming the file/key) on bad input. Returns false when there is
	 * nothing to run (--help, --version), after printing. */
	bool initialize(int argc, const char* const* argv);
	/** Runs the whole log and writes the map folder; returns the exit code
	 * (0 ok, 130 interrupted by SIGINT/SIGTERM — outputs still written). */
	int run();

	// ---- results, for tests and for callers ----
	const mrpt_gbaram::CMetricMapBuilderGBARAM& builder() const { return *builder_; }
	const RunSummary& summary() const { return summary_; }
	const std::string& outDir() const { return out_dir_; }
	const std::vector<std::string>& writtenFiles() const { return written_; }
	const std::vector<std::string>& configWarnings() const { return config_warnings_; }
	const SlamAppArgs& args() const { return args_; }

   private:
	void loadConfig();

	SlamAppArgs args_;
	mrpt::config::CConfigFileMemory ini_;
	mrpt_gbaram::TGBARAMParams params_;
	std::unique_ptr<mrpt_gbaram::CMetricMapBuilderGBARAM> builder_;
	std::string dataset_, out_dir_;
	std::size_t rawlog_offset_ = 0;
	std::size_t max_scans_ = 0;
	RunSummary summary_;
	std::vector<std::string> written_, config_warnings_;
};

/** Known keys of [MappingApplication]: used by this app, or icp-slam keys
 * accepted and ignored. Anything else is warned about. */
std::vector<std::string> warnUnknownKeys(
	const mrpt::config::CConfigFileBase& ini, const std::string& iniName);

}  // namespace gbaram_apps
