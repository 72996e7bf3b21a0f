/* gbaram_test — a saved map that covers only part of the simulated corridor
 * loop: two laps simulated, the map made from the first 2/5 of lap 1. The
 * localization tests start the robot where this map has not been. */
#pragma once

#include "SimRun.h"

#include <mrpt/maps/CSimpleMap.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>

#include <cstddef>
#include <memory>

namespace gbaram_test
{
/** Two laps simulated; the map made from the first `mapped` scans only. */
struct PartMap
{
	SimLaps sim;
	std::size_t lap = 0, mapped = 0;
	std::unique_ptr<mrpt_gbaram::CMetricMapBuilderGBARAM> mapper;
	mrpt::maps::CSimpleMap keyframes;
};

/** Made once per test program (a function-local static). */
inline const PartMap& partMap()
{
	static const PartMap m = [] {
		PartMap r;
		r.sim = simulateLaps(2);
		r.lap = r.sim.scans.size() / 2;
		r.mapped = r.lap * 2 / 5;
		r.mapper = builderAtStart(r.sim.gt, savedMapParams());
		for (std::size_t i = 0; i < r.mapped; i++) r.mapper->processScan(*r.sim.scans[i]);
		r.mapper->getCurrentlyBuiltMap(r.keyframes);
		return r;
	}();
	return m;
}

}  // namespace gbaram_test
