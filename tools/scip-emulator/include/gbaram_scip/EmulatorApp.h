/* gbaram_scip — the `scip-emulator` tool: a SCIP 2.0 laser on
 * 127.0.0.1 for trying gbaram-slam-live (or any Hokuyo client) without a
 * laser. Serves a log or the built-in simulated room; faults on a schedule. */
#pragma once

#include <gbaram_apps/run/AppBase.h>
#include <gbaram_scip/ScanFeed.h>
#include <gbaram_scip/ScipEmulator.h>

#include <memory>
#include <string>
#include <vector>

namespace gbaram_scip
{
struct ScheduledFault
{
	double at_s = 0;  //!< seconds after the emulator started
	Fault fault = Fault::Stall;
	double value = 0;  //!< seconds or count (see Fault)
};

/** "T:kind:value", e.g. "10:disconnect:3". Throws std::invalid_argument. */
ScheduledFault parseScheduledFault(const std::string& s);

/** initialize() (AppBase) parses the arguments and loads or simulates the
 * scans: UsageError on a bad command line, std::runtime_error (one line)
 * on bad input; false after --help / --version. */
class EmulatorApp : public gbaram_apps::AppBase
{
   public:
	EmulatorApp();
	/** Serves until SIGINT/SIGTERM, --duration, or the end of the scans
	 * (no --loop). Returns 0. */
	int run() override;

   private:
	void addOptions(CLI::App& cli) override;
	void configure() override;

	EmulatorOptions opts_;
	ScipScanList scans_;
	std::string source_, rawlog_;
	unsigned laps_ = 3;
	double speed_ = 0.5;
	double duration_s_ = 0;
	std::vector<std::string> fault_texts_;	//!< --fault, as given
	std::vector<ScheduledFault> faults_;
};

}  // namespace gbaram_scip
