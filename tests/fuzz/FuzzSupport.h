/* tests/fuzz — what the libFuzzer harnesses share: the input bytes as a
 * file the file-only readers can open (an in-memory memfd, no disk I/O), a
 * small builder that takes what a reader returned as gbaram-slam would, and
 * a crash that libFuzzer records when a checked property does not hold. */
#pragma once

#include <gbaram_apps/io/ScanSource.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace gbaram_fuzz
{
/** The bytes as an anonymous in-memory file (memfd_create), reachable by
 * path ("/proc/self/fd/<n>") for readers that only open files. One per
 * harness, rewritten for each input. */
class MemFile
{
   public:
	MemFile();
	~MemFile();
	MemFile(const MemFile&) = delete;
	MemFile& operator=(const MemFile&) = delete;

	/** Replaces the content with `data`. */
	void assign(const uint8_t* data, std::size_t size);
	const std::string& path() const { return path_; }

   private:
	int fd_ = -1;
	std::string path_;
};

/** Parameters of gbaram-slam, with a small GA budget and a coarse grid so
 * that one input takes milliseconds. */
mrpt_gbaram::TGBARAMParams smallParams();

/** Reads up to `maxScans` scans from `src` into a builder made with
 * smallParams(), as gbaram-slam's loop does (processScan with the record's
 * odometry). Reader and builder errors (std::exception) end it quietly: an
 * error message is the right answer to a bad input; a crash is not. */
void feedScans(gbaram_apps::ScanSource& src, std::size_t maxScans);

/** A property that must hold for every input: abort() (libFuzzer saves the
 * input as a crash) with `what` on stderr when it does not. */
void require(bool ok, const char* what);

/** The bytes as a string. */
inline std::string asString(const uint8_t* data, std::size_t size)
{
	return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace gbaram_fuzz
