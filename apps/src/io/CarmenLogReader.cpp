/* gbaram_apps — reader of CARMEN logs. See CarmenLogReader.h for the
 * decisions (which pose is the odometry, what is an error, what is a
 * truncated file). The lines come from carmen/LineReader, each record type
 * is parsed in its own source (carmen/CarmenRecords.h). */

#include <gbaram_apps/io/CarmenLogReader.h>

#include "carmen/CarmenRecords.h"
#include "carmen/LineReader.h"

#include <mrpt/core/Clock.h>
#include <mrpt/core/format.h>

#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace gbaram_apps
{
using namespace carmen;

namespace
{
/** Skipped records named one by one in the warnings; the rest are
 * counted. */
constexpr std::size_t kMaxNamedSkips = 20;
/** Scan times may go back this much [s] (clock jitter of a logger): the
 * scan keeps the previous time. Further back, the line is skipped. */
constexpr double kMaxTimeBack = 1.0;

/** How far the content sniffer looks for the first message. */
constexpr std::size_t kSniffMaxLines = 1000;

enum class Sniff
{
	Carmen,
	NotCarmen
};

/** Looks at the first lines: Carmen if the first non-comment line is a known
 * message, or if there are only comments/blank lines (an empty log: next()
 * then reports "no laser scans found"). */
Sniff sniff(const std::string& path)
{
	LineReader lr(path);
	std::string line;
	bool overlong = false;
	Tokens tok;
	for (std::size_t n = 0; n < kSniffMaxLines; ++n)
	{
		if (!lr.getLine(line, overlong)) return Sniff::Carmen;
		if (overlong || !isText(line)) return Sniff::NotCarmen;
		if (isBlank(line) || isComment(line)) continue;
		split(line, tok);
		return isKnownCarmenMessage(tok.at(0)) ? Sniff::Carmen : Sniff::NotCarmen;
	}
	return Sniff::NotCarmen;
}

/** The number of scan lines of `label` (empty: of the first scan line's
 * label), from one extra pass over the (decompressed) file; only the first
 * token of each line is looked at. */
std::size_t countScanLines(const std::string& path, std::string label)
{
	LineReader lr(path);
	std::string line;
	bool overlong = false;
	std::size_t nLaser = 0, nFlaser = 0;
	const auto starts = [&line](const char* name) {
		const std::size_t k = std::strlen(name);
		return line.compare(0, k, name) == 0 && line.size() > k &&
			(line[k] == ' ' || line[k] == '\t');
	};
	while (lr.getLine(line, overlong))
	{
		if (starts("ROBOTLASER1"))
		{
			++nLaser;
			if (label.empty()) label = "LASER";
		}
		else if (starts("FLASER"))
		{
			++nFlaser;
			if (label.empty()) label = "FLASER";
		}
	}
	return label == "LASER" ? nLaser : (label == "FLASER" ? nFlaser : 0);
}

}  // namespace

struct CarmenLogReader::Impl
{
	Impl(const std::string& p, const CarmenReaderOptions& o)
		: path(p), opts(o), lines(p), label(o.sensorLabel)
	{
	}

	std::string path;
	CarmenReaderOptions opts;
	LineReader lines;
	std::string label;	//!< selected label ("LASER"/"FLASER"), empty: not yet
	std::size_t lineNo = 0;
	std::size_t total = 0;	//!< precounted scans (0: not counted)
	bool done = false;
	bool warnedFov = false;
	std::optional<mrpt::poses::CPose2D> lastOdom;
	std::size_t odomCount = 0;
	std::map<std::string, std::size_t> skippedByType;
	// Reused per line:
	std::string line;
	Tokens tok;
	/** Records skipped for unusable numbers (SkipRecord), and the
	 * timestamp of the last scan returned. */
	std::size_t badRecords = 0, timeFixes = 0;
	bool countsGiven = false;
	std::optional<double> lastTime;

	/** Warns about a skipped record (the first kMaxNamedSkips by line). */
	void skipRecord(const std::string& why, ScanSourceStats& st);
	/** Keeps scan times non-decreasing: a scan up to kMaxTimeBack earlier
	 * than the last gets the last one's time (warned about), an earlier
	 * one is skipped (SkipRecord). */
	void orderTime(ScanRecord& out, ScanSourceStats& st);
	/** At the end: how many records were skipped or retimed. */
	void finalCounts(ScanSourceStats& st) const;

	/** Parses the current line. True if it produced a scan in `out`. */
	bool parseLine(ScanRecord& out, ScanSourceStats& st);
	std::string where() const { return here().str(); }
	LinePlace here() const { return {path, lineNo}; }
};

void CarmenLogReader::Impl::skipRecord(const std::string& why, ScanSourceStats& st)
{
	++st.skipped_records;
	if (++badRecords <= kMaxNamedSkips)
		st.warnings.push_back(where() + ": " + why + " (record skipped)");
}

void CarmenLogReader::Impl::orderTime(ScanRecord& out, ScanSourceStats& st)
{
	const double t = mrpt::Clock::toDouble(out.scan->timestamp);
	if (lastTime && t < *lastTime)
	{
		if (*lastTime - t > kMaxTimeBack)
			throw SkipRecord(mrpt::format(
				"ipc_timestamp: %.6f s is %.3f s before the previous scan's", t, *lastTime - t));
		out.scan->timestamp = mrpt::Clock::fromDouble(*lastTime);
		if (++timeFixes <= kMaxNamedSkips)
			st.warnings.push_back(mrpt::format(
				"%s: ipc_timestamp %.6f s is %.3f s before the previous scan's; using the "
				"previous one",
				where().c_str(), t, *lastTime - t));
		return;
	}
	lastTime = t;
}

void CarmenLogReader::Impl::finalCounts(ScanSourceStats& st) const
{
	if (badRecords > 0)
		st.warnings.push_back(mrpt::format(
			"%s: %zu records skipped for unusable numbers%s", path.c_str(), badRecords,
			badRecords > kMaxNamedSkips ? " (the first ones named above)" : ""));
	if (timeFixes > 0)
		st.warnings.push_back(mrpt::format(
			"%s: %zu scans stamped earlier than the previous one were given its time", path.c_str(),
			timeFixes));
}

bool CarmenLogReader::Impl::parseLine(ScanRecord& out, ScanSourceStats& st)
{
	if (isBlank(line)) return false;
	if (isComment(line))
	{
		++st.skipped_records;
		return false;
	}
	split(line, tok);
	const std::string_view type = tok[0];
	if (type == "ROBOTLASER1" || type == "FLASER")
	{
		const std::string lbl = type == "FLASER" ? "FLASER" : "LASER";
		if (label.empty()) label = lbl;
		if (lbl != label)
		{
			++st.skipped_records;
			++skippedByType[std::string(type)];
			return false;
		}
		return type == "FLASER" ? parseFLaser(tok, here(), opts.flaserMaxRange, out, st)
								: parseRobotLaser1(tok, here(), warnedFov, out, st);
	}
	if (type == "ODOM")
	{
		lastOdom = parseOdom(tok);
		++odomCount;
		return false;
	}
	if (!looksLikeMessageName(type))
		throw LineError("not a CARMEN message: '" + std::string(type.substr(0, 32)) + "'");
	++st.skipped_records;
	++skippedByType[std::string(type)];
	return false;
}

CarmenLogReader::CarmenLogReader(const std::string& path)
	: CarmenLogReader(path, CarmenReaderOptions())
{
}

CarmenLogReader::CarmenLogReader(const std::string& path, const CarmenReaderOptions& opts)
{
	if (!std::filesystem::is_regular_file(path))
		throw std::runtime_error("cannot open '" + path + "': no such file");
	if (sniff(path) != Sniff::Carmen)
		throw std::runtime_error(path + ": not a CARMEN log or rawlog");
	if (!opts.sensorLabel.empty() && opts.sensorLabel != "LASER" && opts.sensorLabel != "FLASER")
		throw std::runtime_error(
			path + ": sensor label '" + opts.sensorLabel +
			"' is not one of a CARMEN log (LASER for ROBOTLASER1, FLASER)");
	impl_ = std::make_unique<Impl>(path, opts);
	if (opts.precount) impl_->total = countScanLines(path, opts.sensorLabel);
}

CarmenLogReader::~CarmenLogReader() = default;

bool CarmenLogReader::next(ScanRecord& out)
{
	Impl& d = *impl_;
	while (!d.done)
	{
		bool overlong = false;
		if (!d.lines.getLine(d.line, overlong))
		{
			d.done = true;
			break;
		}
		++d.lineNo;
		try
		{
			if (overlong) throw LineError("line too long");
			if (d.parseLine(out, stats_))
			{
				d.orderTime(out, stats_);
				++stats_.records_read;
				return true;
			}
		}
		catch (const SkipRecord& e)
		{
			d.skipRecord(e.what(), stats_);
		}
		catch (const LineError& e)
		{
			// The last line of a cut file is incomplete: keep what we have.
			if (!d.lines.onlyWhitespaceLeft())
				throw std::runtime_error(d.where() + ": " + e.what());
			stats_.truncated = true;
			stats_.warnings.push_back(
				d.where() + ": incomplete last line ignored (truncated file?): " + e.what());
			d.done = true;
		}
	}
	if (!d.countsGiven)
	{
		d.countsGiven = true;
		d.finalCounts(stats_);
	}
	if (d.lines.readFailed() && !stats_.truncated)
	{
		stats_.truncated = true;
		stats_.warnings.push_back(
			d.where() + ": read error in the compressed stream; input ends here");
	}
	if (stats_.records_read == 0)
		throw std::runtime_error(
			d.path + ": no laser scans found" +
			(d.opts.sensorLabel.empty() ? std::string() : " (label '" + d.opts.sensorLabel + "')"));
	return false;
}

std::size_t CarmenLogReader::sizeHint() const
{
	return impl_->total;
}

std::string CarmenLogReader::describe() const
{
	std::string s = impl_->path + " (CARMEN log";
	if (impl_->total) s += ", " + std::to_string(impl_->total) + " scans";
	return s + ")";
}

const std::optional<mrpt::poses::CPose2D>& CarmenLogReader::lastOdom() const
{
	return impl_->lastOdom;
}

std::size_t CarmenLogReader::odomMessages() const
{
	return impl_->odomCount;
}

const std::map<std::string, std::size_t>& CarmenLogReader::skippedByType() const
{
	return impl_->skippedByType;
}

bool CarmenLogReader::looksLikeCarmen(const std::string& path)
{
	try
	{
		return std::filesystem::is_regular_file(path) && sniff(path) == Sniff::Carmen;
	}
	catch (const std::exception&)
	{
		return false;
	}
}

}  // namespace gbaram_apps
