/* gbaram_apps — session.rawlog: every observation appended as it arrives
 * (MRPT serialization, the "observations only" rawlog format that
 * RawlogScanSource, RawLogViewer and gbaram-slam read). Each observation is
 * written to the file with one write() — a crash of the program loses
 * nothing already appended — and the file is fdatasync()'ed at most every
 * `sync_period_s`, so a power loss loses at most that much. An object cut
 * by a kill in the middle of its write() is reported by readers as a
 * truncated last entry. */
#pragma once

#include <mrpt/serialization/CSerializable.h>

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

	/** Appends `obj`. Throws std::runtime_error naming the file on a write
	 * error (disk full...). */
	void append(const mrpt::serialization::CSerializable& obj);
	/** fdatasync now. */
	void sync();
	std::size_t count() const { return count_; }
	const std::string& path() const { return path_; }

   private:
	std::string path_;
	int fd_ = -1;
	double sync_period_s_;
	std::size_t count_ = 0;
	std::chrono::steady_clock::time_point last_sync_;
};

}  // namespace gbaram_apps
