/* gbaram_apps — where laser scans come from: rawlogs, CARMEN logs, a live
 * driver. The SLAM app only ever sees this interface. */
#pragma once

#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/poses/CPose2D.h>

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace gbaram_apps
{
/** One laser scan with what came with it. */
struct ScanRecord
{
	/** The scan; its `timestamp` holds the scan's own time
	 * (mrpt::Clock::fromDouble(ipc_timestamp) for CARMEN logs) and its
	 * `sensorPose` the laser's mounting pose on the robot. */
	mrpt::obs::CObservation2DRangeScan::Ptr scan;
	/** Odometry pose of the robot (absolute, in the odometry frame) at or
	 * just before the scan, when the log has it. */
	std::optional<mrpt::poses::CPose2D> odometry;
	/** Where the record came from, for messages: "file:line" or
	 * "file:#entry". */
	std::string where;
};

/** Counters a source fills while reading; shown in the run summary. */
struct ScanSourceStats
{
	std::size_t records_read = 0;  //!< scans returned by next()
	std::size_t skipped_records = 0;  //!< lines/entries skipped (other sensors, comments)
	bool truncated = false;	 //!< input ended in the middle of a record
	/** Beams of the returned scans that are marked invalid (no return,
	 * NaN/inf, <= 0 or >= maxRange). */
	std::size_t invalid_ranges = 0;
	std::vector<std::string> warnings;	//!< one line each, with file:line
};

/** A stream of laser scans in time order. Throws std::runtime_error with
 * "file:line: what" on input that cannot be read at all (missing file, not a
 * rawlog/CLF, no laser scans at all). A truncated file is not an error: the
 * source returns what it read, then sets stats().truncated and a warning. */
class ScanSource
{
   public:
	virtual ~ScanSource() = default;
	/** Next scan; false at the end of the input. */
	virtual bool next(ScanRecord& out) = 0;
	/** Total number of scans if known (0 if unknown), for the progress bar. */
	virtual std::size_t sizeHint() const { return 0; }
	/** Human-readable description: file name and format. */
	virtual std::string describe() const = 0;
	const ScanSourceStats& stats() const { return stats_; }

   protected:
	ScanSourceStats stats_;
};

/** Opens a rawlog (.rawlog, either MRPT format: action/sensory-frame pairs or
 * observations only, optionally gz-compressed) or a CARMEN log (.clf,
 * .clf.gz), chosen by content/extension. `sensorLabel` selects the laser in
 * rawlogs (empty: the first 2D scan seen fixes the label). Throws
 * std::runtime_error naming the file when it cannot be opened or is not a
 * supported format. */
std::unique_ptr<ScanSource> openScanSource(
	const std::string& path, const std::string& sensorLabel = {});

}  // namespace gbaram_apps
