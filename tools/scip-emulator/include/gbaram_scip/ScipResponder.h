/* gbaram_scip — the SCIP 2.0 command interpreter of the emulator: a command
 * line in, the exact reply bytes out; also the MD/MS scan messages. No I/O
 * and no clock: the server supplies the scan and the time.
 *
 * Commands answered (reply = echo LF, status, checksum, LF, data lines, LF):
 *   SCIP2.0, QT, BM, RS, RT, HSn, CRnn, SSbbbbbb, TMn (0/1/2), VV, PP, II,
 *   MDssssEEEEccinn / MSssssEEEEccinn (continuous, 3 / 2 characters a
 *   range), GDssssEEEEcc / GSssssEEEEcc (one scan).
 * Status codes: 00 done; 02 already in that state (BM, TM0); 99 scan data
 * (MD/MS); 0A..0F argument errors; 0E unknown command (also ME, ND...,
 * which this emulator does not model); 10 laser off (GD). */
#pragma once

#include <gbaram_scip/ScipDevice.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace gbaram_scip
{
/** One scan as the device measured it: a range per step AMIN..AMAX [mm];
 * values < 20 are SCIP error codes (no echo), as on real devices. */
struct ScipScan
{
	std::vector<uint32_t> ranges_mm;
	uint32_t timestamp_ms = 0;	//!< device clock, wraps at 2^24
};

class ScipResponder
{
   public:
	explicit ScipResponder(ScipDeviceInfo dev = ScipDeviceInfo());

	/** The reply to one command line (without its LF; a trailing CR is
	 * ignored). `now` is the scan GD/GS return and the time TM1 reports. */
	std::string handle(const std::string& command, const ScipScan& now);

	/** True while an MD/MS command is active (scans still to send). */
	bool streaming() const { return stream_.has_value(); }
	/** The next MD/MS scan message for `scan` (echo with the remaining
	 * count, status 99, timestamp, data). Ends streaming after the last
	 * scan of a finite MD. Precondition: streaming(). */
	std::string nextScanMessage(const ScipScan& scan);

	bool laserOn() const { return laser_on_; }
	const ScipDeviceInfo& device() const { return dev_; }

	/** Data lines for `scan` over steps [start, end] in clusters of
	 * `cluster` steps (the smallest range of each), `chars` a value. */
	std::string encodeRanges(
		const ScipScan& scan, uint32_t start, uint32_t end, uint32_t cluster, int chars) const;

   private:
	struct Stream
	{
		std::string head;  //!< "MDssssEEEEcci" (13 chars)
		uint32_t start, end, cluster;
		int chars;
		uint32_t skip;	//!< scans skipped between two sent
		uint32_t remaining;	 //!< 0: forever
		uint32_t skipped = 0;
	};
	/** SCIP2.0, QT, BM, RS, RT; nullopt for any other command. */
	std::optional<std::string> modeCommand(const std::string& cmd);
	/** HSn, CRnn, SSbbbbbb: checked, and accepted (nothing changes). */
	static std::string settingCommand(const std::string& cmd);
	/** TM0, TM1, TM2 (others: 0E). */
	std::string timeCommand(const std::string& cmd, const ScipScan& now);
	/** VV, PP, II. */
	std::string infoCommand(const std::string& cmd, const ScipScan& now) const;
	/** MD, MS, GD, GS. */
	std::string measurement(const std::string& cmd, const ScipScan& now);

	ScipDeviceInfo dev_;
	bool laser_on_ = false, time_mode_ = false;
	std::optional<Stream> stream_;
};

/** "SS" + checksum + LF: the status line of a reply. */
std::string statusLine(const std::string& status);

}  // namespace gbaram_scip
