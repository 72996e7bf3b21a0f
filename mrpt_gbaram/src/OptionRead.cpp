/* mrpt_gbaram — checked reading of INI values. See OptionRead.h. */
#include "OptionRead.h"

#include <mrpt/core/format.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace mrpt_gbaram::options
{
namespace
{
std::string shown(const std::string& text)
{
	return text.size() > 40 ? text.substr(0, 40) + "..." : text;
}

/** Parses all of `text` as a double; false if it is not one number. */
bool parseDouble(const std::string& text, double& v)
{
	std::string_view t = text;
	if (!t.empty() && t[0] == '+') t.remove_prefix(1);
	if (t.empty()) return false;
	const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
	return r.ec == std::errc() && r.ptr == t.data() + t.size();
}
}  // namespace

std::string readText(
	const mrpt::config::CConfigFileBase& c, const std::string& s, const std::string& key)
{
	std::string v = c.read_string(s, key, "");
	if (const auto cut = v.find("//"); cut != std::string::npos) v.resize(cut);
	while (!v.empty() && std::isspace(static_cast<unsigned char>(v.back()))) v.pop_back();
	std::size_t b = 0;
	while (b < v.size() && std::isspace(static_cast<unsigned char>(v[b]))) ++b;
	return v.substr(b);
}

double readNumber(
	const mrpt::config::CConfigFileBase& c, const std::string& s, const std::string& key,
	double def)
{
	const std::string text = readText(c, s, key);
	if (text.empty()) return def;
	double v = 0;
	if (!parseDouble(text, v))
		throw std::invalid_argument(
			"[" + s + "] " + key + ": '" + shown(text) + "' is not a number");
	return v;
}

std::uint64_t readWhole(
	const mrpt::config::CConfigFileBase& c, const std::string& s, const std::string& key,
	std::uint64_t def, std::uint64_t max)
{
	const std::string text = readText(c, s, key);
	if (text.empty()) return def;
	// Exact digits first (a 64-bit seed does not survive a double).
	std::uint64_t u = 0;
	const auto r = std::from_chars(text.data(), text.data() + text.size(), u);
	const bool exact = r.ec == std::errc() && r.ptr == text.data() + text.size();
	double v = 0;
	if (!exact && !parseDouble(text, v))
		throw std::invalid_argument(
			"[" + s + "] " + key + ": '" + shown(text) + "' is not a number");
	if (!exact && v < 0)
		throw std::invalid_argument(
			"[" + s + "] " + key + ": must be a whole number >= 0, got '" + shown(text) + "'");
	// 2^64 is where a double stops fitting in uint64 (UINT64_MAX rounds up to it).
	if (!exact &&
		!(std::isfinite(v) && v == std::floor(v) && v <= static_cast<double>(max) &&
		  v < 18446744073709551616.0))
		throw std::invalid_argument(
			"[" + s + "] " + key + ": must be a whole number in [0, " + std::to_string(max) +
			"], got '" + shown(text) + "'");
	if (!exact) u = static_cast<std::uint64_t>(v);
	if (u > max)
		throw std::invalid_argument(
			"[" + s + "] " + key + ": must be a whole number in [0, " + std::to_string(max) +
			"], got '" + shown(text) + "'");
	return u;
}

void requireIn(
	const std::string& s, const std::string& key, double v, double lo, double hi,
	const std::string& unit, double scale)
{
	if (v >= lo && v <= hi) return;
	throw std::invalid_argument(mrpt::format(
		"[%s] %s: must be in [%g, %g]%s%s, got %g", s.c_str(), key.c_str(), lo / scale, hi / scale,
		unit.empty() ? "" : " ", unit.c_str(), v / scale));
}

void requirePositive(
	const std::string& s, const std::string& key, double v, double hi, const std::string& unit,
	double scale)
{
	if (v > 0 && v <= hi) return;
	throw std::invalid_argument(mrpt::format(
		"[%s] %s: must be in (0, %g]%s%s, got %g", s.c_str(), key.c_str(), hi / scale,
		unit.empty() ? "" : " ", unit.c_str(), v / scale));
}

}  // namespace mrpt_gbaram::options
