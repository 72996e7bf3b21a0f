/* gbaram_test — the SLAM builder driven around the simulated corridor loop. */
#pragma once

#include "SimWorld.h"

#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPosePDFGaussian.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>
#include <mrpt_gbaram/eval/Trajectory.h>

#include <memory>
#include <vector>

namespace gbaram_test
{
/** Laps of the corridor loop: the ground truth and the scans along it. */
struct SimLaps
{
	mrpt_gbaram::Trajectory gt;
	double lapLength = 0;  ///< [m] one lap of gt
	std::vector<mrpt::obs::CObservation2DRangeScan::Ptr> scans;	 ///< one per pose of gt
};

/** `laps` times around makeCorridorLoopWorld(`w`) (the other
 * TrajectoryOptions at their defaults), scanned by 361 beams over 270 deg
 * (fewer than a UTM-30LX, to keep the tests fast) with 1.5 cm range noise,
 * seed 1. */
inline SimLaps simulateLaps(unsigned laps, const WorldOptions& w = WorldOptions())
{
	const auto world = makeCorridorLoopWorld(w);
	TrajectoryOptions to;
	to.loops = laps;
	SimLaps r;
	r.gt = makeLoopTrajectory(to);
	r.lapLength = loopLength(to);
	ScanSimOptions so;
	so.beams = 361;
	so.rangeNoiseStd = 0.015;
	r.scans = simulateScans(world, r.gt, so);
	return r;
}

/** The parameters that made the saved maps the localization tests run on:
 * the defaults but the constant-velocity prior of the last step alone
 * (cv_velocity_median_steps = 1, the default until 2026-12-25). Those tests
 * measure the localizer on a fixed, imperfect map of lap 1 (0.2 m mean
 * error at seed 1, drifted as no loop is closed), not the mapper: how well
 * lap 1 is mapped swings with the seed and the prior (mean error 0.06-0.37
 * m over seeds 1-6 with either prior), and test_builder_sim measures that.
 * On two of those twelve maps the end of lap 1 redrew the start corridor
 * 3 deg off, and the localizer fixed in a look-alike corner 20 m away
 * (docs/ACCURACY.md, issue #13). */
inline mrpt_gbaram::TGBARAMParams savedMapParams()
{
	mrpt_gbaram::TGBARAMParams p;
	p.builder.cv_velocity_median_steps = 1;
	return p;
}

/** A builder with parameters `p`, its map started at gt's first pose. */
inline std::unique_ptr<mrpt_gbaram::CMetricMapBuilderGBARAM> builderAtStart(
	const mrpt_gbaram::Trajectory& gt,
	const mrpt_gbaram::TGBARAMParams& p = mrpt_gbaram::TGBARAMParams())
{
	auto b = std::make_unique<mrpt_gbaram::CMetricMapBuilderGBARAM>(p);
	const mrpt::poses::CPosePDFGaussian x0(mrpt::poses::CPose2D(gt.front().pose));
	b->initialize(mrpt::maps::CSimpleMap(), &x0);
	return b;
}

}  // namespace gbaram_test
