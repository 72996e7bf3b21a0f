#include <gbaram_apps/io/JsonText.h>

#include <cstdio>
#include <cstdlib>

namespace gbaram_apps
{
std::string jsonText(const Json& j)
{
	return j.dump(2) + "\n";
}

double roundedFixed(double v, int decimals)
{
	char b[400];
	std::snprintf(b, sizeof(b), "%.*f", decimals, v);
	return std::strtod(b, nullptr);
}

double roundedSignificant(double v, int digits)
{
	char b[64];
	std::snprintf(b, sizeof(b), "%.*g", digits, v);
	return std::strtod(b, nullptr);
}

}  // namespace gbaram_apps
