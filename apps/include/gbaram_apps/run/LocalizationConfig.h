/* gbaram_apps — the [LOCALIZATION] section (TLocalizationOptions) as the
 * apps read it: gbaram-localize, and gbaram-slam --continue. */
#pragma once

#include <gbaram_apps/run/AppBase.h>
#include <mrpt/config/CConfigFileBase.h>
#include <mrpt_gbaram/localize/LocalizationOptions.h>

#include <string>

namespace gbaram_apps
{
/** {"LOCALIZATION": its keys, lower case}, for AppBase::readConfig(). */
KnownKeys localizationKnownKeys();

/** [LOCALIZATION] of `ini` (defaults for absent keys), validated. Throws
 * std::runtime_error "<iniName>: [LOCALIZATION] key: why". */
mrpt_gbaram::TLocalizationOptions loadLocalizationOptions(
	const mrpt::config::CConfigFileBase& ini, const std::string& iniName);

}  // namespace gbaram_apps
