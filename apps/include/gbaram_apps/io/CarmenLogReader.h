/* gbaram_apps — reader of CARMEN logs (.clf, .clf.gz). */
#pragma once

#include <gbaram_apps/io/ScanSource.h>

#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <string>

namespace gbaram_apps
{
/** Options of CarmenLogReader. */
struct CarmenReaderOptions
{
	/** FLASER lines carry no maximum range: readings >= this are invalid. */
	double flaserMaxRange = 80.0;
	/** Decompress the whole file once at open to count the scans, so that
	 * sizeHint() is exact (about 0.2 s for Intel). */
	bool precount = true;
	/** Which scans to return: "LASER" (ROBOTLASER1 lines) or "FLASER"
	 * (FLASER lines). Empty: the first scan line of the file fixes it, so a
	 * log carrying the same laser as both FLASER and ROBOTLASER1 does not
	 * yield every scan twice. Lines of the other type are skipped (counted).
	 */
	std::string sensorLabel;
};

/** Laser scans from a CARMEN log, plain or gz-compressed, streamed line by
 * line (the file is never held in memory).
 *
 * Messages used:
 *  - `ROBOTLASER1`: a scan (sensorLabel "LASER"). Beam i points at
 *    start_angle + i * angular_resolution; the scan gets aperture =
 *    (N-1)*|resolution|, and the offset of start_angle from -aperture/2 is
 *    folded into the yaw of sensorPose. sensorPose = robot⁻¹ ⊕ laser (the
 *    mounting offset, from the laser and robot poses of the line).
 *    stdError = accuracy. Remissions are ignored.
 *  - `FLASER`: a scan (sensorLabel "FLASER"): 180° over the readings,
 *    starting at -90°, maxRange = options.flaserMaxRange, sensorPose zero
 *    (its "x y theta" pose may be a corrected pose in old logs, so no
 *    mounting offset is derived from it).
 *  - `ODOM`: validated and remembered (lastOdom()); not used for
 *    ScanRecord::odometry.
 *  - other message types (PARAM, SYNC, RAWLASER*, ...): skipped, counted in
 *    stats().skipped_records and skippedByType(); `#` comments are counted
 *    in skipped_records too.
 *
 * ScanRecord::odometry is the robot pose written on the scan line itself
 * (ROBOTLASER1: robot_x robot_y robot_theta; FLASER: odom_x odom_y
 * odom_theta), i.e. the odometry interpolated at the scan time.
 * Timestamp: mrpt::Clock::fromDouble(ipc_timestamp). where: "file:line".
 *
 * Invalid ranges (NaN, inf, <= 0, >= maximum_range) are kept in the scan
 * but marked invalid, and counted in stats().invalid_ranges (a value that
 * is not finite as a float is stored as maximum_range).
 *
 * Unusable numbers (bounds in src/io/ScanLimits.h) skip the record, with a
 * warning "<file>:<line>: <message>: <field>: <what> (record skipped)" (the
 * first 20 by line, then a count "<file>: N records skipped for unusable
 * numbers"), counted in stats().skipped_records: a pose (laser_*, robot_*,
 * FLASER x y theta odom_*, ODOM x y theta) not finite or beyond +-1e5 m, an
 * angle beyond +-1e3 rad (others are wrapped to +-pi), start_angle,
 * maximum_range not in (0, 1000] m, more than 10 000 readings, an
 * angular_resolution that is not finite or zero with no usable
 * field_of_view, an aperture ((N-1) |resolution|) over 2 pi, an
 * ipc_timestamp not finite or outside [0, 1e11) s. Scan times never go
 * back: a scan up to 1 s before the previous one gets the previous time
 * (warned), one further back is skipped. So no non-finite number reaches
 * MRPT or an output. The numbers the reader does not use (tv, rv, the
 * safety distances, remissions, logger_timestamp) must be numbers, nothing
 * more.
 *
 * Errors (std::runtime_error, one line):
 *  - "cannot open '<file>': no such file";
 *  - "<file>: not a CARMEN log or rawlog" (first non-comment line is not a
 *    known CARMEN message, or the file is binary);
 *  - "<file>:<line>: <message>: <what is wrong>" for a malformed line (wrong
 *    field count, a field that is not a number) in the middle of the file;
 *  - "<file>: no laser scans found", from next() at the end of a log that
 *    had none.
 * A malformed LAST line (truncated file) is not an error: next() returns
 * false there, stats().truncated is set and a warning names file:line. */
class CarmenLogReader : public ScanSource
{
   public:
	explicit CarmenLogReader(const std::string& path);
	CarmenLogReader(const std::string& path, const CarmenReaderOptions& opts);
	~CarmenLogReader() override;

	CarmenLogReader(const CarmenLogReader&) = delete;
	CarmenLogReader& operator=(const CarmenLogReader&) = delete;

	bool next(ScanRecord& out) override;
	/** Number of scan lines of the selected label (exact if
	 * options.precount, else 0). */
	std::size_t sizeHint() const override;
	std::string describe() const override;

	/** Pose of the latest ODOM line read so far, if any. */
	const std::optional<mrpt::poses::CPose2D>& lastOdom() const;
	/** Number of ODOM lines read so far. */
	std::size_t odomMessages() const;
	/** Skipped (unknown) message types and how many lines of each. */
	const std::map<std::string, std::size_t>& skippedByType() const;

	/** Cheap content check (reads the first lines only): true if the first
	 * non-comment line of the (possibly gz) file is a known CARMEN message.
	 * False for missing or unreadable files. */
	static bool looksLikeCarmen(const std::string& path);

   private:
	struct Impl;
	std::unique_ptr<Impl> impl_;
};

}  // namespace gbaram_apps
