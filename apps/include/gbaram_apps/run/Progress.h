/* gbaram_apps — a one-line progress display for long runs: scans done of
 * total, scans/s and ETA, redrawn in place on a terminal, a line every 10%
 * otherwise. */
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>

namespace gbaram_apps
{
class Progress
{
   public:
	/** total: 0 if unknown. Writes to `out` (stderr by default). */
	explicit Progress(std::size_t total, bool enabled = true, std::FILE* out = stderr);
	/** Reports `done` scans; `extra` is appended (e.g. "score 0.83"). */
	void update(std::size_t done, const std::string& extra = {});
	/** Final line (ends the in-place line on a terminal). */
	void finish(std::size_t done);
	/** Text of the progress line for `done` scans after `elapsed_s`. */
	static std::string format(
		std::size_t done, std::size_t total, double elapsed_s, const std::string& extra);

   private:
	std::size_t total_;
	bool enabled_, tty_;
	std::FILE* out_;
	std::chrono::steady_clock::time_point start_, last_;
	int last_decile_ = -1;
};

}  // namespace gbaram_apps
