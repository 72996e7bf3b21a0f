/* mrpt_gbaram — checked reading of INI values, for the options structs and
 * the apps. MRPT's read_uint64_t() turns "-1" into 2^64-1 and "1e9" into 1,
 * and read_int() / read_double() turn "12abc" into 12: these read the text
 * and refuse what is not a number, naming the key. The range checks are the
 * options' validate(), with requireIn(). */
#pragma once

#include <mrpt/config/CConfigFileBase.h>

#include <cstdint>
#include <limits>
#include <string>

namespace mrpt_gbaram::options
{
/** [s] key's text without a trailing `// comment` and the blanks around it;
 * "" when the key is absent. MRPT's read_string() drops such a comment only
 * after a value: for `key =  // comment` it returns the comment itself. */
std::string readText(
	const mrpt::config::CConfigFileBase& c, const std::string& s, const std::string& key);

/** [s] key as a number; `def` when the key is absent or empty. "nan" and
 * "inf" are read as such (the range checks refuse them). Throws
 * std::invalid_argument("[s] key: 'text' is not a number"). */
double readNumber(
	const mrpt::config::CConfigFileBase& c, const std::string& s, const std::string& key,
	double def);

/** [s] key as a whole number in [0, max] ("1e3" is 1000); `def` when absent
 * or empty. Negative, fractional, non-finite or larger values throw
 * std::invalid_argument naming the key: never wrapped around. */
std::uint64_t readWhole(
	const mrpt::config::CConfigFileBase& c, const std::string& s, const std::string& key,
	std::uint64_t def, std::uint64_t max = std::numeric_limits<std::uint32_t>::max());

/** Throws std::invalid_argument("[s] key: must be in [lo, hi] unit, got v")
 * unless lo <= v <= hi (NaN fails). `scale` divides v, lo and hi in the
 * message (e.g. radians shown in degrees: pi / 180). */
void requireIn(
	const std::string& s, const std::string& key, double v, double lo, double hi,
	const std::string& unit = "", double scale = 1.0);

/** As requireIn(), for the range (0, hi]. */
void requirePositive(
	const std::string& s, const std::string& key, double v, double hi, const std::string& unit = "",
	double scale = 1.0);

}  // namespace mrpt_gbaram::options
