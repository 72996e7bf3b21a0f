#include <gbaram_apps/run/GbaramConfig.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace gbaram_apps
{
void readIniFile(const std::string& path, mrpt::config::CConfigFileMemory& ini)
{
	std::ifstream f(path);
	if (!f) throw std::runtime_error("cannot open config '" + path + "': no such file");
	std::stringstream ss;
	ss << f.rdbuf();
	ini.setContent(ss.str());
}

mrpt_gbaram::TGBARAMParams loadGbaramParams(
	const mrpt::config::CConfigFileBase& ini, const std::string& iniName,
	std::vector<IcpSlamValue>* icpValues)
{
	mrpt_gbaram::TGBARAMParams params;
	try
	{
		params.loadFromConfigFile(ini);
	}
	catch (const std::exception& e)
	{
		throw std::runtime_error(iniName + ": " + e.what());
	}
	auto used = applyIcpSlamKeys(ini, iniName, params);
	if (icpValues) *icpValues = std::move(used);
	return params;
}

void validateGbaramParams(const mrpt_gbaram::TGBARAMParams& params, const std::string& iniName)
{
	try
	{
		params.validate();
	}
	catch (const std::exception& e)
	{
		throw std::runtime_error(iniName + ": " + e.what());
	}
}

}  // namespace gbaram_apps
