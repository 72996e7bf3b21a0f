#include <gbaram_apps/run/Progress.h>

#include <cmath>
#include <unistd.h>

namespace gbaram_apps
{
Progress::Progress(std::size_t total, bool enabled, std::FILE* out)
	: total_(total),
	  enabled_(enabled),
	  tty_(out && ::isatty(::fileno(out))),
	  out_(out),
	  start_(std::chrono::steady_clock::now()),
	  last_(start_)
{
}

std::string Progress::format(
	std::size_t done, std::size_t total, double elapsed, const std::string& extra)
{
	const double rate = elapsed > 0 ? done / elapsed : 0.0;
	char buf[256];
	if (total > 0)
	{
		const double eta = rate > 0 ? (total - std::min(done, total)) / rate : 0.0;
		const int m = static_cast<int>(eta) / 60, s = static_cast<int>(eta) % 60;
		std::snprintf(
			buf, sizeof(buf), "%zu/%zu scans (%5.1f%%)  %.0f scans/s  ETA %d:%02d", done, total,
			100.0 * done / total, rate, m, s);
	}
	else
		std::snprintf(buf, sizeof(buf), "%zu scans  %.0f scans/s", done, rate);
	std::string line(buf);
	if (!extra.empty()) line += "  " + extra;
	return line;
}

void Progress::update(std::size_t done, const std::string& extra)
{
	if (!enabled_ || !out_) return;
	const auto now = std::chrono::steady_clock::now();
	const double elapsed = std::chrono::duration<double>(now - start_).count();
	if (tty_)
	{
		if (std::chrono::duration<double>(now - last_).count() < 0.25) return;
		last_ = now;
		std::fprintf(out_, "\r\033[K%s", format(done, total_, elapsed, extra).c_str());
		std::fflush(out_);
		return;
	}
	if (total_ == 0) return;
	const int decile = static_cast<int>(10.0 * done / total_);
	if (decile == last_decile_) return;
	last_decile_ = decile;
	std::fprintf(out_, "%s\n", format(done, total_, elapsed, extra).c_str());
}

void Progress::finish(std::size_t done)
{
	if (!enabled_ || !out_) return;
	const double elapsed =
		std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
	std::fprintf(out_, "%s%s\n", tty_ ? "\r\033[K" : "", format(done, total_, elapsed, {}).c_str());
}

}  // namespace gbaram_apps
