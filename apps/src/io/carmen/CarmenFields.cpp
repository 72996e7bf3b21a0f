/* gbaram_apps — fields of a CARMEN line. See CarmenFields.h. */
#include "CarmenFields.h"

#include "../ScanLimits.h"

#include <mrpt/math/wrap2pi.h>

#include <charconv>
#include <cmath>
#include <limits>

namespace gbaram_apps::carmen
{
void skipIf(const std::string& why, const char* msg, const char* name)
{
	if (!why.empty()) throw SkipRecord(std::string(msg) + ": " + name + ": " + why);
}

void checkPose(const double* v, const char* const* names, const char* msg)
{
	skipIf(limits::badCoordinate(v[0]), msg, names[0]);
	skipIf(limits::badCoordinate(v[1]), msg, names[1]);
	skipIf(limits::badAngle(v[2]), msg, names[2]);
}

void checkTimestamp(double t, const char* msg, const char* name)
{
	skipIf(limits::badTimestamp(t), msg, name);
}

double wrappedAngle(double a)
{
	return std::abs(a) <= M_PI ? a : mrpt::math::wrapToPi(a);
}

void split(std::string_view s, Tokens& tok)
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

bool isKnownCarmenMessage(std::string_view name)
{
	static constexpr std::array<std::string_view, 24> kNames = {
		"ODOM",		"ROBOTLASER1",	 "ROBOTLASER2", "FLASER",	  "RLASER",		   "LASER3",
		"LASER4",	"RAWLASER1",	 "RAWLASER2",	"RAWLASER3",  "RAWLASER4",	   "PARAM",
		"SYNC",		"TRUEPOS",		 "NMEAGGA",		"NMEARMC",	  "SONAR",		   "BUMPER",
		"SCANMARK", "POSITIONLASER", "IMU",			"VECTORMOVE", "ROBOTVELOCITY", "BASEVELOCITY"};
	for (const auto& n : kNames)
		if (n == name) return true;
	return false;
}

bool looksLikeMessageName(std::string_view name)
{
	if (name.empty() || !(name[0] >= 'A' && name[0] <= 'Z')) return false;
	for (char c : name)
		if (!((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-'))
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

bool isText(std::string_view line)
{
	for (char c : line)
	{
		const auto u = static_cast<unsigned char>(c);
		if ((u < 0x20 && c != '\t') || u == 0x7f) return false;
	}
	return true;
}

double num(const Tokens& t, std::size_t i, const char* msg, const std::string& name)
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

std::size_t count(const Tokens& t, std::size_t i, const char* msg, const std::string& name)
{
	const double v = num(t, i, msg, name);
	if (!(v >= 0 && v <= 1e5) || v != std::floor(v))
		throw LineError(
			std::string(msg) + ": field " + std::to_string(i) + " (" + name +
			") is not a valid count: '" + std::string(t[i].substr(0, 32)) + "'");
	return static_cast<std::size_t>(v);
}

void requireFields(const Tokens& t, std::size_t expected, const char* msg, const std::string& why)
{
	if (t.size() != expected)
		throw LineError(
			std::string(msg) + ": expected " + std::to_string(expected) + " fields" + why +
			", found " + std::to_string(t.size()));
}

std::size_t fillRanges(
	const Tokens& t, std::size_t first, std::size_t n, double maxRange, const char* msg,
	mrpt::obs::CObservation2DRangeScan& scan)
{
	scan.resizeScan(n);
	std::size_t invalid = 0;
	for (std::size_t i = 0; i < n; ++i)
	{
		const double v = num(t, first + i, msg, "range " + std::to_string(i));
		const bool ok = std::isfinite(v) && v > 0 && v < maxRange;
		// Keep finite values as written; the others (NaN, inf, and 1e39,
		// which is inf as a float) become maxRange, so that no consumer ever
		// sees a non-finite float, valid or not.
		const bool keep = std::isfinite(v) && std::abs(v) <= std::numeric_limits<float>::max();
		scan.setScanRange(i, static_cast<float>(keep ? v : maxRange));
		scan.setScanRangeValidity(i, ok);
		if (!ok) ++invalid;
	}
	return invalid;
}

}  // namespace gbaram_apps::carmen
