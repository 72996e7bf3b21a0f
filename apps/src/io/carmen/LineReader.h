/* gbaram_apps — internal to the CARMEN reader: the lines of a plain or gz
 * file, a chunk at a time (the file is never held in memory). */
#pragma once

#include <mrpt/io/CFileGZInputStream.h>

#include <cstddef>
#include <string>
#include <vector>

namespace gbaram_apps::carmen
{
/** Longest line accepted; a 360-beam ROBOTLASER1 line is ~3 KiB. */
constexpr std::size_t kMaxLine = 4 * 1024 * 1024;

class LineReader
{
   public:
	/** Throws std::runtime_error if the file cannot be opened. */
	explicit LineReader(const std::string& path);

	/** Next line, without its '\n' (nor a trailing '\r'). `overlong` is set
	 * when the line was longer than kMaxLine (then it is cut). False at the
	 * end of the input. */
	bool getLine(std::string& line, bool& overlong);

	/** True if only whitespace is left in the input (consumes it). */
	bool onlyWhitespaceLeft();

	/** True if the decompressor reported an error (corrupt gz stream). */
	bool readFailed() const { return readFailed_; }

   private:
	bool refill();

	mrpt::io::CFileGZInputStream in_;
	std::vector<char> buf_;
	std::size_t pos_ = 0;
	bool eof_ = false;
	bool readFailed_ = false;
};

}  // namespace gbaram_apps::carmen
