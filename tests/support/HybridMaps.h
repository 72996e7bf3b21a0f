/* gbaram_test — hybrid maps to test on: the one the builder makes on two
 * laps of the simulated corridor loop, and a small one made by hand. */
#pragma once

#include "SimRun.h"

#include <gbaram_apps/io/HybridMap.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/math/TPose2D.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>
#include <mrpt_gbaram/eval/Trajectory.h>
#include <mrpt_gbaram/eval/TrajectoryError.h>
#include <mrpt_gbaram/topology/TopologicalMap.h>

#include <memory>

namespace gbaram_test
{
/** The builder driven twice around the simulated loop (fixed seeds). */
struct LoopRun
{
	std::unique_ptr<mrpt_gbaram::CMetricMapBuilderGBARAM> builder;
	gbaram_apps::HybridMap map;
	mrpt_gbaram::Trajectory gt;
	double lapLength = 0;
	mrpt::math::TPose2D alignment;	//!< estimate -> ground truth (ATE)
};

/** Made once per test program, on first use (simulateLaps(2), default
 * parameters). */
inline const LoopRun& loopRun()
{
	static const LoopRun r = [] {
		LoopRun run;
		const SimLaps sim = simulateLaps(2);
		run.gt = sim.gt;
		run.lapLength = sim.lapLength;
		run.builder = builderAtStart(sim.gt);
		for (const auto& s : sim.scans) run.builder->processScan(*s);
		run.map = gbaram_apps::hybridMapOf(*run.builder);
		run.alignment =
			mrpt_gbaram::absoluteTrajectoryError(run.builder->trajectory(), run.gt).alignment;
		return run;
	}();
	return r;
}

/** A small hand-made map: 3 places in a row, linked 0-1-2, and place 3
 * alone (unreachable); 3 poses, the last one without a place column. */
inline gbaram_apps::HybridMap smallHybridMap()
{
	gbaram_apps::HybridMap m;
	m.grid = mrpt::maps::COccupancyGridMap2D(-1, 5, -1, 3, 0.1);
	m.grid.setCell(3, 4, 0.0f);
	for (double x : {0.0, 1.5, 3.0, 3.0})
	{
		mrpt_gbaram::PlaceNode n;
		n.x = x;
		n.y = (m.topology.numPlaces() == 3) ? 2.0 : 0.0;
		m.topology.addPlace(n);
	}
	m.topology.linkOrTraverse(0, 1, 1.0);
	m.topology.linkOrTraverse(1, 2, 2.0);
	m.trajectory = {{0.0, {0, 0, 0}}, {1.0, {1.5, 0, 0}}, {2.0, {3.0, 0, 0.5}}};
	m.scan_places = {0, 1};	 // last scan: no place column
	return m;
}

}  // namespace gbaram_test
