/* gbaram_test — helpers for the live tests: SCIP scans of the SimWorld
 * corridor loop, the scan CHokuyoURG makes of them, INI files for
 * gbaram-slam-live, and running the app (in a thread or as a process)
 * against a gbaram_scip::ScipEmulator on 127.0.0.1. */
#pragma once

#include <gbaram_scip/ScanFeed.h>
#include <gbaram_scip/ScipEmulator.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt_gbaram/eval/Trajectory.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace gbaram_test
{
/** A device of `steps` steps over ~270 deg (ARES = steps * 4 / 3, rounded). */
gbaram_scip::ScipDeviceInfo smallDevice(uint32_t steps);

/** The LF-terminated lines of a SCIP reply (without their LF). */
std::vector<std::string> lines(const std::string& s);

/** A scan of `d` whose step i is 100 + 7 i mm, stamped 123456 ms. */
gbaram_scip::ScipScan rampScan(const gbaram_scip::ScipDeviceInfo& d);

struct SimLog
{
	gbaram_scip::ScipDeviceInfo device;
	mrpt_gbaram::Trajectory gt;	 //!< pose of scan i
	gbaram_scip::ScipScanList scans;
};

/** `seconds` of the corridor loop (0: one whole loop) at speed v, sampled
 * at hz, scanned by `device` with 1 cm noise (seed 7). */
SimLog corridorLog(const gbaram_scip::ScipDeviceInfo& device, double seconds, double v, double hz);

/** The scan CHokuyoURG builds from `ranges` (its decoding rules: range_mm
 * * 0.001, valid when >= 20 mm and <= DMAX, aperture steps*2pi/ARES,
 * right to left), stamped `t`. */
mrpt::obs::CObservation2DRangeScan::Ptr driverScan(
	const std::vector<uint32_t>& ranges, const gbaram_scip::ScipDeviceInfo& device, double t);

/** An INI for gbaram-slam-live on 127.0.0.1:port; `extra` is appended. */
std::string liveIni(uint16_t port, const std::string& extra = {});

/** Waits until pred() or the deadline; returns pred(). */
bool waitFor(const std::function<bool()>& pred, std::chrono::milliseconds deadline);

/** Path of a built program (GBARAM_BINARY_DIR/<rel>). */
std::string binary(const std::string& rel);

/** Starts `argv` as a child process with stdout+stderr to `logFile`;
 * returns its pid. */
int spawn(const std::vector<std::string>& argv, const std::string& logFile);
/** Waits for the child up to `deadline`; returns its exit status
 * (WEXITSTATUS), 128+signal if signalled, -1 on timeout (then killed). */
int waitChild(int pid, std::chrono::milliseconds deadline);

}  // namespace gbaram_test
