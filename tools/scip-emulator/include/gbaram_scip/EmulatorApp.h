/* gbaram_scip — the `scip-emulator` tool: a SCIP 2.0 laser on
 * 127.0.0.1 for trying gbaram-slam-live (or any Hokuyo client) without a
 * laser. Serves a log or the built-in simulated room; faults on a schedule. */
#pragma once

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

class EmulatorApp
{
   public:
	/** Returns false after --help. Throws std::runtime_error (one line) on
	 * bad arguments or input. */
	bool initialize(int argc, const char* const* argv);
	/** Serves until SIGINT/SIGTERM, --duration, or the end of the scans
	 * (no --loop). Returns the exit code. */
	int run();
	static std::string usage();

   private:
	EmulatorOptions opts_;
	ScipScanList scans_;
	std::string source_;
	double duration_s_ = 0;
	std::vector<ScheduledFault> faults_;
};

}  // namespace gbaram_scip
