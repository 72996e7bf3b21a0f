/* gbaram_apps — reader of CARMEN logs. See CarmenLogReader.h for the
 * decisions (which pose is the odometry, what is an error, what is a
 * truncated file). */

#include <gbaram_apps/io/CarmenLogReader.h>
#include <mrpt/core/Clock.h>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/poses/CPose3D.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace gbaram_apps
{
namespace
{
constexpr std::size_t kChunk = 256 * 1024;
/** Longest line accepted; a 360-beam ROBOTLASER1 line is ~3 KiB. */
constexpr std::size_t kMaxLine = 4 * 1024 * 1024;
/** How far the content sniffer looks for the first message. */
constexpr std::size_t kSniffMaxLines = 1000;
/** Yaw offsets of a scan below this (rad) are below the print precision of
 * CLF files (6 decimals on start_angle and on the resolution, times N/2
 * beams) and are taken as zero, so Intel's laser stays centred. */
constexpr double kYawOffsetEpsilon = 1e-4;

/** A problem with one line; next() adds "file:line: " or decides that the
 * line is a truncated last line. */
struct LineError : std::runtime_error
{
	using std::runtime_error::runtime_error;
};

/** Streams lines out of a plain or gz file, a chunk at a time. */
class LineReader
{
   public:
	/** Throws std::runtime_error if the file cannot be opened. */
	explicit LineReader(const std::string& path)
	{
		if (!std::filesystem::is_regular_file(path) || !in_.open(path))
			throw std::runtime_error(
				"cannot open '" + path + "': no such file");
	}

	/** Next line, without its '\n' (nor a trailing '\r'). `overlong` is set
	 * when the line was longer than kMaxLine (then it is cut). False at the
	 * end of the input. */
	bool getLine(std::string& line, bool& overlong)
	{
		line.clear();
		overlong = false;
		bool any = false;
		for (;;)
		{
			if (pos_ == buf_.size() && !refill()) break;
			any = true;
			const char* b = buf_.data() + pos_;
			const char* e = buf_.data() + buf_.size();
			const auto* nl =
				static_cast<const char*>(std::memchr(b, '\n', std::size_t(e - b)));
			const char* stop = nl ? nl : e;
			append(line, b, stop, overlong);
			pos_ = std::size_t(stop - buf_.data()) + (nl ? 1 : 0);
			if (nl) break;
		}
		if (!line.empty() && line.back() == '\r') line.pop_back();
		return any;
	}

	/** True if only whitespace is left in the input (consumes it). */
	bool onlyWhitespaceLeft()
	{
		for (;;)
		{
			if (pos_ == buf_.size() && !refill()) return true;
			for (; pos_ < buf_.size(); ++pos_)
				if (!std::isspace(static_cast<unsigned char>(buf_[pos_])))
					return false;
		}
	}

	/** True if the decompressor reported an error (corrupt gz stream). */
	bool readFailed() const { return readFailed_; }

   private:
	static void append(
		std::string& line, const char* b, const char* e, bool& overlong)
	{
		const std::size_t room = kMaxLine - std::min(kMaxLine, line.size());
		const auto n = std::size_t(e - b);
		if (n > room) overlong = true;
		line.append(b, std::min(n, room));
	}

	bool refill()
	{
		if (eof_) return false;
		buf_.resize(kChunk);
		std::size_t n = 0;
		try
		{
			n = in_.Read(buf_.data(), kChunk);
		}
		catch (const std::exception&)
		{
			readFailed_ = true;
		}
		buf_.resize(n);
		pos_ = 0;
		if (n == 0) eof_ = true;
		return n != 0;
	}

	mrpt::io::CFileGZInputStream in_;
	std::vector<char> buf_;
	std::size_t pos_ = 0;
	bool eof_ = false;
	bool readFailed_ = false;
};

/** Splits on blanks (space, tab); views point into `s`. */
void split(std::string_view s, std::vector<std::string_view>& tok)
{
	tok.clear();
	std::size_t i = 0;
	while (i < s.size())
	{
		while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
		const std::size_t b = i;
		while (i < s.size() && s[i] != ' ' && s[i] != '\t') ++i;
		if (i > b) tok.push_back(s.substr(b, i - b));
	}
}

/** Message names CARMEN writes; the sniffer requires one of these on the
 * first non-comment line. */
bool isKnownCarmenMessage(std::string_view name)
{
	static constexpr std::array<std::string_view, 24> kNames = {
		"ODOM",		 "ROBOTLASER1", "ROBOTLASER2",	 "FLASER",
		"RLASER",	 "LASER3",		"LASER4",		 "RAWLASER1",
		"RAWLASER2", "RAWLASER3",	"RAWLASER4",	 "PARAM",
		"SYNC",		 "TRUEPOS",		"NMEAGGA",		 "NMEARMC",
		"SONAR",	 "BUMPER",		"SCANMARK",		 "POSITIONLASER",
		"IMU",		 "VECTORMOVE",	"ROBOTVELOCITY", "BASEVELOCITY"};
	for (const auto& n : kNames)
		if (n == name) return true;
	return false;
}

/** A message name looks like "ROBOTLASER1": upper case, digits, '_'. */
bool looksLikeMessageName(std::string_view name)
{
	if (name.empty() || !(name[0] >= 'A' && name[0] <= 'Z')) return false;
	for (char c : name)
		if (!((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
			  c == '-'))
			return false;
	return true;
}

bool isComment(std::string_view line)
{
	const auto p = line.find_first_not_of(" \t");
	return p != std::string_view::npos && line[p] == '#';
}

bool isBlank(std::string_view line)
{
	return line.find_first_not_of(" \t") == std::string_view::npos;
}

/** Parses field `i` as a number ("nan", "inf" accepted: ranges may hold
 * them). `name` names the field in the error. */
double num(
	const std::vector<std::string_view>& t, std::size_t i, const char* msg,
	const std::string& name)
{
	std::string_view s = t.at(i);
	if (!s.empty() && s[0] == '+') s.remove_prefix(1);
	double v = 0;
	const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
	if (r.ec != std::errc() || r.ptr != s.data() + s.size() || s.empty())
		throw LineError(
			std::string(msg) + ": field " + std::to_string(i) + " (" + name +
			") is not a number: '" + std::string(t[i].substr(0, 32)) + "'");
	return v;
}

/** A count field (num_readings, num_remissions): an integer in [0, 1e5]. */
std::size_t count(
	const std::vector<std::string_view>& t, std::size_t i, const char* msg,
	const std::string& name)
{
	const double v = num(t, i, msg, name);
	if (!(v >= 0 && v <= 1e5) || v != std::floor(v))
		throw LineError(
			std::string(msg) + ": field " + std::to_string(i) + " (" + name +
			") is not a valid count: '" + std::string(t[i].substr(0, 32)) +
			"'");
	return static_cast<std::size_t>(v);
}

void requireFields(
	const std::vector<std::string_view>& t, std::size_t expected,
	const char* msg, const std::string& why)
{
	if (t.size() != expected)
		throw LineError(
			std::string(msg) + ": expected " + std::to_string(expected) +
			" fields" + why + ", found " + std::to_string(t.size()));
}

/** No control characters but tab (UTF-8 bytes are fine): a text line. */
bool isText(std::string_view line)
{
	for (char c : line)
	{
		const auto u = static_cast<unsigned char>(c);
		if ((u < 0x20 && c != '\t') || u == 0x7f) return false;
	}
	return true;
}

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
	std::vector<std::string_view> tok;
	for (std::size_t n = 0; n < kSniffMaxLines; ++n)
	{
		if (!lr.getLine(line, overlong)) return Sniff::Carmen;
		if (overlong || !isText(line)) return Sniff::NotCarmen;
		if (isBlank(line) || isComment(line)) continue;
		split(line, tok);
		return isKnownCarmenMessage(tok.at(0)) ? Sniff::Carmen
											   : Sniff::NotCarmen;
	}
	return Sniff::NotCarmen;
}

/** Fills ranges [first, first+n) of the line into the scan; invalid ones
 * (NaN, inf, <= 0, >= maxRange) are marked invalid. Returns how many. */
std::size_t fillRanges(
	const std::vector<std::string_view>& t, std::size_t first, std::size_t n,
	double maxRange, const char* msg, mrpt::obs::CObservation2DRangeScan& scan)
{
	scan.resizeScan(n);
	std::size_t invalid = 0;
	for (std::size_t i = 0; i < n; ++i)
	{
		const double v = num(t, first + i, msg, "range " + std::to_string(i));
		const bool ok = std::isfinite(v) && v > 0 && v < maxRange;
		// Keep finite values as written; NaN/inf become maxRange so that no
		// consumer ever sees a non-finite float, valid or not.
		scan.setScanRange(i, static_cast<float>(std::isfinite(v) ? v : maxRange));
		scan.setScanRangeValidity(i, ok);
		if (!ok) ++invalid;
	}
	return invalid;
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
	std::vector<std::string_view> tok;

	/** Parses the current line. True if it produced a scan in `out`. */
	bool parseLine(ScanRecord& out, ScanSourceStats& st);
	bool parseRobotLaser(ScanRecord& out, ScanSourceStats& st);
	bool parseFLaser(ScanRecord& out, ScanSourceStats& st);
	void parseOdom();
	std::string where() const { return path + ":" + std::to_string(lineNo); }
};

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
		return type == "FLASER" ? parseFLaser(out, st)
								: parseRobotLaser(out, st);
	}
	if (type == "ODOM")
	{
		parseOdom();
		return false;
	}
	if (!looksLikeMessageName(type))
		throw LineError(
			"not a CARMEN message: '" + std::string(type.substr(0, 32)) + "'");
	++st.skipped_records;
	++skippedByType[std::string(type)];
	return false;
}

bool CarmenLogReader::Impl::parseRobotLaser(
	ScanRecord& out, ScanSourceStats& st)
{
	static const char* msg = "ROBOTLASER1";
	// Layout: name, 7 config fields, n, n ranges, m, m remissions, then 14:
	// laser pose(3) robot pose(3) tv rv fwd_safety side_safety turn_axis
	// ipc_timestamp ipc_hostname logger_timestamp.
	if (tok.size() < 10)
		throw LineError(
			std::string(msg) + ": only " + std::to_string(tok.size()) +
			" fields");
	const std::size_t n = count(tok, 8, msg, "num_readings");
	if (tok.size() < 10 + n)
		throw LineError(
			std::string(msg) + ": " + std::to_string(tok.size()) +
			" fields, too few for " + std::to_string(n) + " readings");
	const std::size_t m = count(tok, 9 + n, msg, "num_remissions");
	requireFields(
		tok, n + m + 24, msg,
		" for " + std::to_string(n) + " readings and " + std::to_string(m) +
			" remissions");

	num(tok, 1, msg, "laser_type");
	const double start = num(tok, 2, msg, "start_angle");
	const double fov = num(tok, 3, msg, "field_of_view");
	double res = num(tok, 4, msg, "angular_resolution");
	const double maxRange = num(tok, 5, msg, "maximum_range");
	const double accuracy = num(tok, 6, msg, "accuracy");
	num(tok, 7, msg, "remission_mode");
	for (std::size_t i = 0; i < m; ++i)
		num(tok, 10 + n + i, msg, "remission " + std::to_string(i));
	const std::size_t p = 10 + n + m;
	static const std::array<const char*, 14> kTail = {
		"laser_x", "laser_y", "laser_theta", "robot_x", "robot_y",
		"robot_theta", "tv", "rv", "forward_safety_dist", "side_safety_dist",
		"turn_axis", "ipc_timestamp", nullptr, "logger_timestamp"};
	std::array<double, 14> v{};
	for (std::size_t k = 0; k < kTail.size(); ++k)
		if (kTail[k]) v[k] = num(tok, p + k, msg, kTail[k]);

	if (!(std::isfinite(maxRange) && maxRange > 0))
		throw LineError(std::string(msg) + ": field 5 (maximum_range) must be > 0");
	if (n < 2)
	{
		st.warnings.push_back(
			where() + ": ROBOTLASER1 with " + std::to_string(n) +
			" readings skipped");
		++st.skipped_records;
		return false;
	}
	if (!(std::isfinite(res) && res != 0)) res = fov / double(n - 1);
	const double aperture = double(n - 1) * std::abs(res);
	if (!warnedFov && std::abs(aperture - fov) > 0.5 * std::abs(res))
	{
		warnedFov = true;
		st.warnings.push_back(
			where() + ": field_of_view " + std::to_string(fov) +
			" differs from (num_readings-1)*angular_resolution " +
			std::to_string(aperture) + "; using the latter (first such line)");
	}

	auto scan = mrpt::obs::CObservation2DRangeScan::Create();
	scan->sensorLabel = "LASER";
	scan->timestamp = mrpt::Clock::fromDouble(v[11]);
	scan->maxRange = static_cast<float>(maxRange);
	if (accuracy > 0) scan->stdError = static_cast<float>(accuracy);
	scan->aperture = static_cast<float>(aperture);
	scan->rightToLeft = res > 0;
	st.invalid_ranges += fillRanges(tok, 9, n, maxRange, msg, *scan);

	// MRPT puts beam 0 at -aperture/2 (rightToLeft) or +aperture/2; the
	// difference to start_angle is a rotation of the scan frame.
	double yawOffset = res > 0 ? start + aperture / 2 : start - aperture / 2;
	if (std::abs(yawOffset) < kYawOffsetEpsilon) yawOffset = 0;
	const mrpt::poses::CPose2D laser(v[0], v[1], v[2]);
	const mrpt::poses::CPose2D robot(v[3], v[4], v[5]);
	const mrpt::poses::CPose2D mount = laser - robot;  // robot⁻¹ ⊕ laser
	scan->sensorPose = mrpt::poses::CPose3D(
		mount + mrpt::poses::CPose2D(0, 0, yawOffset));

	out.scan = scan;
	out.odometry = robot;
	out.where = where();
	return true;
}

bool CarmenLogReader::Impl::parseFLaser(ScanRecord& out, ScanSourceStats& st)
{
	static const char* msg = "FLASER";
	// Layout: name, n, n ranges, x y theta odom_x odom_y odom_theta
	// ipc_timestamp ipc_hostname logger_timestamp.
	if (tok.size() < 2) throw LineError("FLASER: no num_readings field");
	const std::size_t n = count(tok, 1, msg, "num_readings");
	requireFields(tok, n + 11, msg, " for " + std::to_string(n) + " readings");
	const std::size_t p = 2 + n;
	static const std::array<const char*, 9> kTail = {
		"x",	  "y",			   "theta",	  "odom_x",			 "odom_y",
		"odom_theta", "ipc_timestamp", nullptr, "logger_timestamp"};
	std::array<double, 9> v{};
	for (std::size_t k = 0; k < kTail.size(); ++k)
		if (kTail[k]) v[k] = num(tok, p + k, msg, kTail[k]);
	if (n < 2)
	{
		st.warnings.push_back(
			where() + ": FLASER with " + std::to_string(n) +
			" readings skipped");
		++st.skipped_records;
		return false;
	}

	auto scan = mrpt::obs::CObservation2DRangeScan::Create();
	scan->sensorLabel = "FLASER";
	scan->timestamp = mrpt::Clock::fromDouble(v[6]);
	scan->maxRange = static_cast<float>(opts.flaserMaxRange);
	scan->aperture = static_cast<float>(M_PI);	// -90°..+90°, both included
	scan->rightToLeft = true;
	st.invalid_ranges += fillRanges(tok, 2, n, opts.flaserMaxRange, msg, *scan);
	// sensorPose stays zero: see the class comment.
	out.scan = scan;
	out.odometry = mrpt::poses::CPose2D(v[3], v[4], v[5]);
	out.where = where();
	return true;
}

void CarmenLogReader::Impl::parseOdom()
{
	static const char* msg = "ODOM";
	// ODOM x y theta tv rv accel ipc_timestamp ipc_hostname logger_timestamp
	requireFields(tok, 10, msg, "");
	static const std::array<const char*, 9> kNames = {
		"x", "y", "theta", "tv", "rv", "accel", "ipc_timestamp", nullptr,
		"logger_timestamp"};
	std::array<double, 9> v{};
	for (std::size_t k = 0; k < kNames.size(); ++k)
		if (kNames[k]) v[k] = num(tok, 1 + k, msg, kNames[k]);
	lastOdom = mrpt::poses::CPose2D(v[0], v[1], v[2]);
	++odomCount;
}

CarmenLogReader::CarmenLogReader(const std::string& path)
	: CarmenLogReader(path, CarmenReaderOptions())
{
}

CarmenLogReader::CarmenLogReader(
	const std::string& path, const CarmenReaderOptions& opts)
{
	if (!std::filesystem::is_regular_file(path))
		throw std::runtime_error("cannot open '" + path + "': no such file");
	if (sniff(path) != Sniff::Carmen)
		throw std::runtime_error(path + ": not a CARMEN log or rawlog");
	if (!opts.sensorLabel.empty() && opts.sensorLabel != "LASER" &&
		opts.sensorLabel != "FLASER")
		throw std::runtime_error(
			path + ": sensor label '" + opts.sensorLabel +
			"' is not one of a CARMEN log (LASER for ROBOTLASER1, FLASER)");
	impl_ = std::make_unique<Impl>(path, opts);
	if (opts.precount)
	{
		// One extra pass over the (decompressed) file; only the first token
		// of each line is looked at.
		LineReader lr(path);
		std::string line;
		bool overlong = false;
		std::size_t nLaser = 0, nFlaser = 0;
		std::string firstLabel = opts.sensorLabel;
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
				if (firstLabel.empty()) firstLabel = "LASER";
			}
			else if (starts("FLASER"))
			{
				++nFlaser;
				if (firstLabel.empty()) firstLabel = "FLASER";
			}
		}
		impl_->total = firstLabel == "LASER"
						   ? nLaser
						   : (firstLabel == "FLASER" ? nFlaser : 0);
	}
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
				++stats_.records_read;
				return true;
			}
		}
		catch (const LineError& e)
		{
			// The last line of a cut file is incomplete: keep what we have.
			if (!d.lines.onlyWhitespaceLeft())
				throw std::runtime_error(d.where() + ": " + e.what());
			stats_.truncated = true;
			stats_.warnings.push_back(
				d.where() + ": incomplete last line ignored (truncated file?): " +
				e.what());
			d.done = true;
		}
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
			(d.opts.sensorLabel.empty()
				 ? std::string()
				 : " (label '" + d.opts.sensorLabel + "')"));
	return false;
}

std::size_t CarmenLogReader::sizeHint() const { return impl_->total; }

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

std::size_t CarmenLogReader::odomMessages() const { return impl_->odomCount; }

const std::map<std::string, std::size_t>& CarmenLogReader::skippedByType()
	const
{
	return impl_->skippedByType;
}

bool CarmenLogReader::looksLikeCarmen(const std::string& path)
{
	try
	{
		return std::filesystem::is_regular_file(path) &&
			   sniff(path) == Sniff::Carmen;
	}
	catch (const std::exception&)
	{
		return false;
	}
}

}  // namespace gbaram_apps
