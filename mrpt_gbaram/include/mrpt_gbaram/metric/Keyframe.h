/* mrpt_gbaram — a keyframe: a scan kept with the pose it was taken at. The
 * nodes of the loop closer's pose graph (LoopCloser.h) and of the builder's
 * CSimpleMap (CMetricMapBuilderGBARAM.h). */
#pragma once

#include <mrpt/math/TPose2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt_gbaram/metric/ScanBeams.h>

namespace mrpt_gbaram
{
/** A keyframe: a scan and the pose it was taken at. */
struct Keyframe
{
	double t = 0;  //!< scan time [s]
	mrpt::math::TPose2D pose;
	ScanBeams beams;  //!< the scan's valid beams, robot frame
	mrpt::obs::CObservation2DRangeScan::Ptr scan;
};

}  // namespace mrpt_gbaram
