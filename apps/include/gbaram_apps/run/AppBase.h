/* gbaram_apps — what every app shares: its command line on CLI11 (--help,
 * --version, `--opt value` and `--opt=value`, one-line errors), the exit
 * codes, reading this plugin's INI with a warning per unknown key, the
 * stop request (SIGINT/SIGTERM or requestStop()) and the final summary.
 * An app adds its own options (addOptions), checks and loads its input
 * (configure) and runs (run); main() is runApp(app, argc, argv). */
#pragma once

#include <gbaram_apps/run/IcpSlamConfig.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/system/COutputLogger.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>

#include <atomic>
#include <cstdint>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace CLI
{
class App;
}

namespace gbaram_apps
{
/** The exit codes of every app (gbaram-plan: no route is 1). */
enum ExitCode : int
{
	kExitOk = 0,  //!< done
	kExitError = 1,	 //!< bad input or runtime error
	kExitUsage = 2,	 //!< bad command line
	kExitInterrupted = 130	//!< stopped by SIGINT/SIGTERM, outputs written
};

/** A bad command line (unknown option, missing or malformed value, missing
 * argument): one line, exit code 2. */
class UsageError : public std::runtime_error
{
   public:
	using std::runtime_error::runtime_error;
};

/** What --help shows besides the options: the synopsis ("gbaram-slam
 * [options] CONFIG.ini [DATASET]", one or more lines, without "Usage: "),
 * what the app does, and the INI sections, outputs and exit codes. */
struct AppHelp
{
	std::string synopsis, description, footer;
};

/** Known keys (lower case) of more INI sections, by section name. */
using KnownKeys = std::map<std::string, std::set<std::string>>;

/** One warning per key of `ini` that nobody reads: in the TGBARAMParams
 * sections, in [MappingApplication] (neither a key gbaram-slam uses nor an
 * icp-slam key: those are reported by icpSlamWarnings()) and in the
 * `extra` sections.
 * "<iniName>: [SECTION] unknown key 'k' (ignored)". */
std::vector<std::string> warnUnknownKeys(
	const mrpt::config::CConfigFileBase& ini, const std::string& iniName,
	const KnownKeys& extra = {});

/** Command-line values that override the INI. */
struct ConfigOverrides
{
	std::optional<uint64_t> seed;
	std::optional<bool> odometry;
};

/** What the SLAM apps share on their command line: the CONFIG.ini
 * argument, --out DIR (default: [MappingApplication] logOutput_dir, else
 * `outFallback`) and --seed N (into `o.seed`). */
void addConfigOptions(
	CLI::App& cli, std::string& configFile, std::string& outDir, ConfigOverrides& o,
	const std::string& outFallback);

class AppBase : public mrpt::system::COutputLogger
{
   public:
	/** `name` is the program name in messages; --help, --version and the
	 * summary go to `out`. */
	AppBase(const std::string& name, AppHelp help, std::ostream& out = std::cout);
	~AppBase() override;
	AppBase(const AppBase&) = delete;
	AppBase& operator=(const AppBase&) = delete;

	/** Ignores SIGPIPE (ignoreBrokenPipe), parses the command line and
	 * calls configure(). Returns false when there is nothing to run
	 * (--help, --version: printed). Throws UsageError on a bad command
	 * line, std::runtime_error (one line, naming the file and key) on bad
	 * input. */
	bool initialize(int argc, const char* const* argv);
	/** Does the work; returns the exit code. */
	virtual int run() = 0;

	/** Asks run() to stop as SIGINT does (thread-safe). */
	void requestStop() { stop_requested_ = true; }
	/** True when the process must end with std::_Exit (a thread is stuck). */
	virtual bool mustExitAtOnce() const { return false; }

	const std::string& name() const { return name_; }
	/** The arguments initialize() was given, argv[0] first. */
	const std::vector<std::string>& commandLine() const { return command_line_; }
	/** The warnings of readConfig(): unknown keys, then icpSlamWarnings(). */
	const std::vector<std::string>& configWarnings() const { return config_warnings_; }

   protected:
	/** Declares the app's options and positionals. */
	virtual void addOptions(CLI::App& cli) = 0;
	/** After a successful parse: checks what CLI11 cannot (throw
	 * UsageError) and loads the input (throw std::runtime_error). */
	virtual void configure() = 0;

	/** -q/--quiet (warnings only) and, with `verbose`, -v/--verbose (every
	 * match logged): they set the flags and the logging level. */
	void addLogOptions(CLI::App& cli, bool& quiet, bool* verbose, const std::string& quietHelp);

	/** Reads the INI `path` into ini_, logs and keeps a warning per unknown
	 * key (`extra`: the app's own sections) and the icp-slam warnings,
	 * loads the parameters (icp_values_: what icp-slam keys set), applies
	 * `o` and validates them. Throws std::runtime_error "<path>: ...". */
	mrpt_gbaram::TGBARAMParams readConfig(
		const std::string& path, const ConfigOverrides& o, const KnownKeys& extra = {});
	/** `given` (--out), else [MappingApplication] logOutput_dir, else `fallback`. */
	std::string outputDir(const std::string& given, const std::string& fallback) const;
	/** A builder with these parameters, logging at this app's level. */
	std::unique_ptr<mrpt_gbaram::CMetricMapBuilderGBARAM> makeBuilder(
		const mrpt_gbaram::TGBARAMParams& params) const;

	/** SIGINT or SIGTERM arrived while a StopSignals lived, or requestStop(). */
	bool stopRequested() const;
	/** Prints the final summary to `out` and flushes. */
	void printSummary(const std::string& text) const;

	std::ostream& out_;
	mrpt::config::CConfigFileMemory ini_;
	std::vector<std::string> config_warnings_;
	std::vector<IcpSlamValue> icp_values_;
	std::atomic<bool> stop_requested_{false};

   private:
	std::string name_;
	AppHelp help_;
	std::vector<std::string> command_line_;
};

/** main() of every app: initialize() and run(); an exception becomes one
 * line "<name>: error: <what>" on stderr and exit code 2 (UsageError) or 1.
 * Flushes the output; std::_Exit when app.mustExitAtOnce(). */
int runApp(AppBase& app, int argc, const char* const* argv);

}  // namespace gbaram_apps
