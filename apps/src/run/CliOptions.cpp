#include <gbaram_apps/run/CliOptions.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

namespace gbaram_apps
{
bool parseOnOffArg(const std::string& v, const std::string& opt)
{
	if (v == "on" || v == "true" || v == "1") return true;
	if (v == "off" || v == "false" || v == "0") return false;
	throw std::invalid_argument(opt + ": expected 'on' or 'off', got '" + v + "'");
}

uint64_t parseUnsignedArg(const std::string& v, const std::string& opt)
{
	const bool digits = !v.empty() &&
		std::all_of(v.begin(), v.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
	if (!digits)
		throw std::invalid_argument(opt + ": expected a non-negative integer, got '" + v + "'");
	try
	{
		return std::stoull(v, nullptr, 10);
	}
	catch (const std::out_of_range&)
	{
		throw std::invalid_argument(opt + ": integer out of range, got '" + v + "'");
	}
}

namespace
{
/** The number `v` spells, or NaN unless all of it is one finite number. */
double finiteNumber(const std::string& v)
{
	std::size_t used = 0;
	double d = 0;
	try
	{
		d = std::stod(v, &used);
	}
	catch (const std::exception&)
	{
		return NAN;
	}
	return (used == v.size() && std::isfinite(d)) ? d : NAN;
}
}  // namespace

double parsePositiveArg(const std::string& v, const std::string& opt, const std::string& what)
{
	const double d = finiteNumber(v);
	if (!(d > 0)) throw std::invalid_argument(opt + ": expected " + what + " > 0, got '" + v + "'");
	return d;
}

double parseNonNegativeArg(const std::string& v, const std::string& opt)
{
	const double d = finiteNumber(v);
	if (!(d >= 0))
		throw std::invalid_argument(opt + ": expected a non-negative number, got '" + v + "'");
	return d;
}

CLI::Option* addTextOption(
	CLI::App& app, const std::string& name, std::string& target, const std::string& typeName,
	const std::string& help)
{
	return addParsedOption(app, name, target, typeName, help, [name](const std::string& v) {
		if (v.empty()) throw std::invalid_argument(name + ": empty value");
		return v;
	});
}

}  // namespace gbaram_apps
