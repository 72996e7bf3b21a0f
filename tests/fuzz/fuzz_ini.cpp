/* libFuzzer harness: the INI options as the apps load them (AppBase's
 * readConfig: unknown-key warnings, loadGbaramParams, validate; the live
 * app's [LIVE] section), then a builder made from them mapping two scans.
 * Seeds: corpus/ini (small INI files like those of config/). */
#include "FuzzSupport.h"

#include <gbaram_apps/live/LiveOptions.h>
#include <gbaram_apps/run/AppBase.h>
#include <gbaram_apps/run/GbaramConfig.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/obs/CObservation2DRangeScan.h>

#include <cmath>

namespace
{
/** A scan of a room whose walls are at 2..4 m, 181 beams over 180 deg. */
mrpt::obs::CObservation2DRangeScan roomScan()
{
	mrpt::obs::CObservation2DRangeScan s;
	s.aperture = static_cast<float>(M_PI);
	s.maxRange = 30.0f;
	s.resizeScan(181);
	for (std::size_t i = 0; i < 181; ++i)
		s.setScanRange(i, 3.0f + std::sin(static_cast<float>(i) * 0.1f)),
			s.setScanRangeValidity(i, true);
	return s;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
	try
	{
		mrpt::config::CConfigFileMemory ini;
		ini.setContent(gbaram_fuzz::asString(data, size));
		const std::string name = "fuzz.ini";
		gbaram_apps::warnUnknownKeys(ini, name);
		const auto params = gbaram_apps::loadGbaramParams(ini, name);
		gbaram_apps::validateGbaramParams(params, name);
		gbaram_apps::TLiveOptions live;
		live.loadFromConfigFile(ini, "LIVE");
		mrpt_gbaram::CMetricMapBuilderGBARAM builder(params);
		builder.setMinLoggingLevel(mrpt::system::LVL_ERROR);
		const auto scan = roomScan();
		builder.processScan(scan);
		builder.processScan(scan);
	}
	catch (const std::exception&)
	{
		// A one-line error naming the key is the expected answer.
	}
	return 0;
}
