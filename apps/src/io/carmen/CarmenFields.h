/* gbaram_apps — internal to the CARMEN reader: a line split into fields,
 * and the checked conversion of fields (numbers, counts, field counts,
 * ranges). Every problem is a LineError; CarmenLogReader::next() adds
 * "file:line: " or decides that the line is a truncated last line. */
#pragma once

#include <mrpt/obs/CObservation2DRangeScan.h>

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace gbaram_apps::carmen
{
/** A problem with one line (message without the "file:line: " prefix). */
struct LineError : std::runtime_error
{
	using std::runtime_error::runtime_error;
};

/** A record whose numbers are unusable (a pose, an angle, a time, a range
 * out of bounds: ScanLimits.h). Not an error: the reader skips the record
 * with a warning "file:line: <message>: <field>: <what> (record skipped)".
 */
struct SkipRecord : std::runtime_error
{
	using std::runtime_error::runtime_error;
};

/** Throws SkipRecord("msg: name: why") unless `why` is empty. */
void skipIf(const std::string& why, const char* msg, const char* name);

/** Skips (SkipRecord) unless v[0], v[1] are coordinates and v[2] an angle
 * within the bounds of ScanLimits.h; names[0..2] name them. */
void checkPose(const double* v, const char* const* names, const char* msg);
/** Skips (SkipRecord) unless `t` is a timestamp within ScanLimits.h. */
void checkTimestamp(double t, const char* msg, const char* name);
/** An angle within +-pi: left as written when it already is (the usual
 * logs give the same poses to the bit), else wrapped. */
double wrappedAngle(double a);

/** The fields of one line; views into the line. */
using Tokens = std::vector<std::string_view>;

/** Splits on blanks (space, tab); views point into `s`. */
void split(std::string_view s, Tokens& tok);

/** Message names CARMEN writes; the sniffer requires one of these on the
 * first non-comment line. */
bool isKnownCarmenMessage(std::string_view name);
/** A message name looks like "ROBOTLASER1": upper case, digits, '_'. */
bool looksLikeMessageName(std::string_view name);
bool isComment(std::string_view line);
bool isBlank(std::string_view line);
/** No control characters but tab (UTF-8 bytes are fine): a text line. */
bool isText(std::string_view line);

/** Parses field `i` as a number ("nan", "inf" accepted: ranges may hold
 * them). `name` names the field in the error. */
double num(const Tokens& t, std::size_t i, const char* msg, const std::string& name);

/** A count field (num_readings, num_remissions): an integer in [0, 1e5]. */
std::size_t count(const Tokens& t, std::size_t i, const char* msg, const std::string& name);

/** Throws unless the line has exactly `expected` fields; `why` ends the
 * "expected N fields" part of the message. */
void requireFields(const Tokens& t, std::size_t expected, const char* msg, const std::string& why);

/** Fields first .. first+N-1 as numbers named `names`; a null name is a
 * field that is not a number (ipc_hostname): skipped, left 0. */
template <std::size_t N>
std::array<double, N> numbers(
	const Tokens& t, std::size_t first, const char* msg, const std::array<const char*, N>& names)
{
	std::array<double, N> v{};
	for (std::size_t k = 0; k < N; ++k)
		if (names[k]) v[k] = num(t, first + k, msg, names[k]);
	return v;
}

/** Fills ranges [first, first+n) of the line into the scan; invalid ones
 * (NaN, inf, <= 0, >= maxRange) are marked invalid, and those that are not
 * finite as a float are stored as maxRange. Returns how many are invalid. */
std::size_t fillRanges(
	const Tokens& t, std::size_t first, std::size_t n, double maxRange, const char* msg,
	mrpt::obs::CObservation2DRangeScan& scan);

}  // namespace gbaram_apps::carmen
