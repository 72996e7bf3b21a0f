/* gbaram_test — options that must be refused: each (key, value) alone in an
 * INI section makes loadFromConfigFile throw std::invalid_argument naming
 * the key. */
#pragma once

#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace gbaram_test
{
template <class Options>
void expectRefusedNamingTheKey(
	const std::string& section, const std::vector<std::pair<const char*, const char*>>& bad)
{
	for (const auto& [key, value] : bad)
	{
		mrpt::config::CConfigFileMemory ini;
		ini.write(section, key, value);
		Options o;
		try
		{
			o.loadFromConfigFile(ini, section);
			ADD_FAILURE() << key << " = " << value << " was accepted";
		}
		catch (const std::invalid_argument& e)
		{
			EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
		}
	}
}

}  // namespace gbaram_test
