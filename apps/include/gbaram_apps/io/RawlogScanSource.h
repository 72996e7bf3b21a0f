/* gbaram_apps — 2D laser scans from an MRPT rawlog. */
#pragma once

#include <gbaram_apps/io/ScanSource.h>

#include <memory>
#include <optional>
#include <string>

namespace gbaram_apps
{
/** 2D laser scans from an MRPT rawlog (plain or gz), in either format:
 * action-collection / sensory-frame pairs, or observations only. The file
 * is decompressed to memory at open (at most 4 GiB) and its objects are
 * then deserialized one at a time; before MRPT reads a scan's beam count,
 * its label length, its pose's matrix size, a sensory frame's
 * observation count or a rotating scan's image sizes, the length is
 * checked (src/io/RawlogBuffer.h), so a corrupt length never makes MRPT
 * allocate gigabytes.
 *
 * Selection: CObservation2DRangeScan with sensorLabel == `sensorLabel`; with
 * an empty `sensorLabel` the first 2D scan seen fixes the label. Other
 * observations and other labels count as stats().skipped_records.
 *
 * Odometry (ScanRecord::odometry):
 *  - action/SF format: absolute pose accumulated from the mean of every
 *    CActionRobotMovement2D pose increment, starting at the origin at the
 *    beginning of the file (so scans before the first action have the
 *    origin);
 *  - observations format: the latest CObservationOdometry before the scan;
 *    none (nullopt) before the first one. A CObservationOdometry met in any
 *    format resets the accumulated pose to its absolute value.
 *
 * Invalid ranges: beams that are NaN/inf, <= 0 or >= maxRange are marked
 * invalid in the scan; stats().invalid_ranges counts all invalid beams of
 * the returned scans (including those the sensor already marked invalid).
 *
 * where: "file:#<entry>", entry = 0-based index of the serialized object in
 * the file (as shown by RawLogViewer).
 *
 * Errors (std::runtime_error, one line):
 *  - "cannot open '<file>': no such file";
 *  - "<file>: not a CARMEN log or rawlog (...)": the first object fails to
 *    deserialize (thrown by the constructor);
 *  - "<file>: no 2D laser scans (label '<label>')": from next() at the end
 *    of the stream when it returned nothing.
 *  - "<file>: corrupt entry N: <what>" from next(): entry N declares a
 *    length no valid object has (e.g. a scan of over 1e6 beams), or one
 *    too large to allocate; the entries before it were returned, then the
 *    run is refused (exit 1, no outputs).
 * A file cut in the middle of an entry (or an unreadable entry after the
 * first one) ends the stream: stats().truncated and a warning naming the
 * entry; no throw.
 *
 * Unusable scans are skipped with a warning "<file>:#N: 2D scan: <what>
 * (skipped)" (the first 20, then a count): more than 10 000 beams, an
 * aperture not in (0, 2 pi], maxRange not in (0, 1000] m, a sensorPose not
 * finite or beyond 1e5 m, a timestamp outside [0, 1e11) s. Odometry
 * (CObservationOdometry, an action's increment) that is not finite or
 * beyond those bounds is ignored the same way. */
class RawlogScanSource : public ScanSource
{
   public:
	explicit RawlogScanSource(const std::string& path, const std::string& sensorLabel = {});
	~RawlogScanSource() override;

	RawlogScanSource(const RawlogScanSource&) = delete;
	RawlogScanSource& operator=(const RawlogScanSource&) = delete;

	bool next(ScanRecord& out) override;
	/** Always 0 (unknown): counting would deserialize the whole file. */
	std::size_t sizeHint() const override { return 0; }
	std::string describe() const override;

	/** The label being selected: the one given, or the label of the first 2D
	 * scan once seen; nullopt before that. */
	std::optional<std::string> sensorLabel() const;

	enum class Format
	{
		Unknown,  //!< nothing decisive read yet
		ActionsSensoryFrames,
		Observations
	};
	Format format() const;

   private:
	struct Impl;
	std::unique_ptr<Impl> impl_;
};

}  // namespace gbaram_apps
