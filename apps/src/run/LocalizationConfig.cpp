/* gbaram_apps — [LOCALIZATION] in the apps. See LocalizationConfig.h. */
#include <gbaram_apps/run/LocalizationConfig.h>
#include <mrpt/config/CConfigFileMemory.h>

#include <cctype>
#include <stdexcept>

namespace gbaram_apps
{
KnownKeys localizationKnownKeys()
{
	mrpt::config::CConfigFileMemory m;
	mrpt_gbaram::TLocalizationOptions().saveToConfigFile(m, "LOCALIZATION");
	std::vector<std::string> keys;
	m.getAllKeys("LOCALIZATION", keys);
	std::set<std::string> out;
	for (auto k : keys)
	{
		// saveToConfigFile() pads the names.
		k = k.substr(0, k.find_last_not_of(" \t") + 1);
		for (auto& c : k) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
		out.insert(k);
	}
	return {{"LOCALIZATION", out}};
}

mrpt_gbaram::TLocalizationOptions loadLocalizationOptions(
	const mrpt::config::CConfigFileBase& ini, const std::string& iniName)
{
	mrpt_gbaram::TLocalizationOptions o;
	try
	{
		o.loadFromConfigFile(ini, "LOCALIZATION");
	}
	catch (const std::exception& e)
	{
		throw std::runtime_error(iniName + ": " + e.what());
	}
	return o;
}

}  // namespace gbaram_apps
