// gbaram-bench's microbenchmark world: a simulated room and its scans
// (MRPT's laserScanSimulator; no data files).
#pragma once

#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/poses/CPose2D.h>

#include <cstddef>

namespace micro
{
/** A 20 m x 12 m room with a few boxes: occupied walls, free inside. */
mrpt::maps::COccupancyGridMap2D room();

/** A scan of `beams` beams over `aperture` [rad] taken at `pose` in `g`
 * (range noise 0.01 m, 30 m range). */
mrpt::obs::CObservation2DRangeScan scanIn(
	const mrpt::maps::COccupancyGridMap2D& g, std::size_t beams, double aperture,
	const mrpt::poses::CPose2D& pose = mrpt::poses::CPose2D(0.3, -0.2, 0.1));

/** Scan shapes: 180 beams over 180 deg (Radish SICK), 361 over 180 deg,
 * 1081 over 270 deg (Hokuyo UTM-30LX). */
double apertureFor(std::size_t beams);

}  // namespace micro
