/* gbaram_apps — session.rawlog: every observation appended as it arrives
 * (MRPT serialization, the "observations only" rawlog format that
 * RawlogScanSource, RawLogViewer and gbaram-slam read). Each observation is
 * written to the file with one write() — a crash of the program loses
 * nothing already appended — and the file is fdatasync()'ed at most every
 * `sync_period_s`, so a power loss loses at most that much. An object cut
 * by a kill in the middle of its write() is reported by readers as a
 * truncated last entry.
 *
 * A write that fails (disk full, file too large, I/O error) stops the
 * recording: the file is cut back to its last complete entry, error() says
 * why, and later appends do nothing, so the file reads back cleanly up to
 * that entry while the caller goes on (mapping does not need the file). */
#pragma once

#include <mrpt/serialization/CSerializable.h>

#include <atomic>
#include <chrono>
#include <cstddef>
#include <string>

namespace gbaram_apps
{
class RawlogRecorder
{
   public:
	/** Creates (truncates) `path`. Throws std::runtime_error naming it. */
	RawlogRecorder(const std::string& path, double sync_period_s = 1.0);
	~RawlogRecorder();
	RawlogRecorder(const RawlogRecorder&) = delete;
	RawlogRecorder& operator=(const RawlogRecorder&) = delete;

	/** Appends `obj`; false when recording has stopped (this write or an
	 * earlier one failed: see error()). Not thread-safe: one writer. */
	bool append(const mrpt::serialization::CSerializable& obj);
	/** fdatasync now (a failure stops the recording, as a failed write). */
	void sync();
	/** Entries in the file (complete ones). */
	std::size_t count() const { return count_; }
	const std::string& path() const { return path_; }
	/** True once a write failed; then error() is set. */
	bool stopped() const { return stopped_; }
	/** "<path>: write failed after N entries: <why>", "" while recording. */
	std::string error() const;

   private:
	/** Stops the recording: cuts the file back to `good_bytes_`. */
	void fail(const std::string& what, int err);

	std::string path_;
	int fd_ = -1;
	double sync_period_s_;
	std::atomic<std::size_t> count_{0};
	std::atomic<bool> stopped_{false};
	std::string error_;	 //!< set before stopped_ (read after it)
	long long good_bytes_ = 0;	//!< size of the complete entries
	std::chrono::steady_clock::time_point last_sync_;
};

}  // namespace gbaram_apps
