#include <gbaram_apps/run/GbaramConfig.h>

#include <algorithm>
#include <cctype>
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

namespace
{
std::string trimmed(const std::string& s)
{
	const auto b = s.find_first_not_of(" \t\r");
	if (b == std::string::npos) return "";
	return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::string lower(std::string s)
{
	for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
	return s;
}
}  // namespace

std::string replaceIniValues(const std::string& iniText, const IniValues& values)
{
	std::istringstream in(iniText);
	std::ostringstream out;
	std::string line, section;
	while (std::getline(in, line))
	{
		const std::string t = trimmed(line);
		const auto eq = line.find('=');
		if (t.size() >= 2 && t.front() == '[' && t.back() == ']')
			section = t.substr(1, t.size() - 2);
		else if (eq != std::string::npos && t[0] != '#' && t[0] != ';')
		{
			const auto v = values.find({section, lower(trimmed(line.substr(0, eq)))});
			if (v != values.end())
			{
				const auto comment = line.find("//", eq);
				std::string value = "  " + v->second;
				if (comment != std::string::npos)
				{
					value.resize(std::max(value.size() + 1, comment - eq - 1), ' ');
					value += line.substr(comment);
				}
				line = line.substr(0, eq + 1) + value;
			}
		}
		out << line << "\n";
	}
	return out.str();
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
