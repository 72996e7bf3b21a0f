/* gbaram_apps — internal to RawlogScanSource: a rawlog's bytes in memory,
 * and an archive over them that refuses to let MRPT allocate without
 * bound.
 *
 * MRPT deserializes a vector by reading its length, resizing, then reading
 * the data: a corrupt length (one flipped byte) makes a
 * CObservation2DRangeScan of 4 283 172 260 beams, i.e. 38 GB of zeros
 * written before the read fails. So the file is first decompressed to
 * memory (at most kMaxRawlogBytes), and every CObservation2DRangeScan,
 * CSensoryFrame, CActionCollection, CActionRobotMovement2D and
 * CObservationRotatingScan header in it is checked beforehand
 * (findImplausibleHeaders()): a length no valid object has (over 1e6 beams
 * or observations, a label over 1 MiB, a matrix over 64 MiB, a motion
 * model of over 1e6 particles; for a rotating scan, which the reader skips
 * but MRPT must deserialize to skip, any image or string the bytes left
 * cannot hold) is marked, and the archive throws CorruptEntry as soon as
 * MRPT reads up to a marked length, before MRPT resizes anything. Below
 * those bounds a scan costs MRPT 9 MB at most, and a length the bytes left
 * cannot hold is a truncated file, which MRPT reports as such. */
#pragma once

#include <mrpt/serialization/CArchive.h>

#include <cstddef>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace gbaram_apps::rawlog
{
/** Largest decompressed rawlog read [bytes]. A gz file expands at most
 * ~1030 times, so an input under 1 MB is under ~1 GiB here. */
constexpr std::uint64_t kMaxRawlogBytes = 4ull << 30;

/** MRPT would read a length the data cannot back (see above). */
struct CorruptEntry : std::runtime_error
{
	using std::runtime_error::runtime_error;
};

/** The decompressed bytes of a plain or gz file. Throws
 * std::runtime_error("<file>: ...") if it cannot be read or is larger
 * than kMaxRawlogBytes. */
std::vector<std::uint8_t> readAll(const std::string& path);

/** Offsets of the lengths, in `data`, that no valid object has, with why. */
std::map<std::size_t, std::string> findImplausibleHeaders(const std::vector<std::uint8_t>& data);

/** A read-only archive over `data` that counts what it hands out and
 * throws CorruptEntry when a read reaches a marked offset. */
class GuardedArchive : public mrpt::serialization::CArchive
{
   public:
	GuardedArchive(const std::vector<std::uint8_t>& data, std::string description);
	std::size_t position() const { return pos_; }
	/** True once a read returned less than asked (end of the data). */
	bool hitEnd() const { return hitEnd_; }
	/** The CorruptEntry reason of the last guard hit, or "". */
	const std::string& corruption() const { return corruption_; }
	std::string getArchiveDescription() const override { return description_; }

   protected:
	size_t write(const void*, size_t) override;
	size_t read(void* buf, size_t len) override;

   private:
	const std::vector<std::uint8_t>& data_;
	std::map<std::size_t, std::string> guards_;
	std::string description_, corruption_;
	std::size_t pos_ = 0;
	bool hitEnd_ = false;
};

}  // namespace gbaram_apps::rawlog
