#include <gbaram_apps/run/ArgParse.h>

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
		return std::stoull(v);
	}
	catch (const std::out_of_range&)
	{
		throw std::invalid_argument(opt + ": integer out of range, got '" + v + "'");
	}
}

double parsePositiveArg(const std::string& v, const std::string& opt, const std::string& what)
{
	std::size_t used = 0;
	double d = -1;
	try
	{
		d = std::stod(v, &used);
	}
	catch (const std::exception&)
	{
		used = 0;
	}
	if (used == 0 || used != v.size() || !std::isfinite(d) || !(d > 0))
		throw std::invalid_argument(opt + ": expected " + what + " > 0, got '" + v + "'");
	return d;
}

}  // namespace gbaram_apps
