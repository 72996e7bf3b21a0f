/* gbaram_scip — the scans an emulated laser serves: MRPT 2D scans turned
 * into SCIP ranges, from a rawlog / CARMEN log or simulated with
 * COccupancyGridMap2D::laserScanSimulator in a grid world. */
#pragma once

#include <gbaram_scip/ScipDevice.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/math/TPose2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>

#include <cstdint>
#include <string>
#include <vector>

namespace gbaram_scip
{
using ScipScanList = std::vector<std::vector<uint32_t>>;

/** SCIP ranges [mm] of `scan`, which must have device.steps() beams (else
 * std::invalid_argument). Invalid beams, and ranges outside [DMIN, DMAX],
 * become the error code 1 (no echo), which CHokuyoURG marks invalid. Beam
 * order: CHokuyoURG reports right-to-left scans, so a left-to-right scan is
 * reversed. */
std::vector<uint32_t> toScipRanges(
	const mrpt::obs::CObservation2DRangeScan& scan, const ScipDeviceInfo& device);

/** A device that serves scans like `scan`: steps = its beam count, ARES
 * chosen so that the driver's aperture (steps * 2 pi / ARES) is closest to
 * the scan's, DMAX = its max range. */
ScipDeviceInfo deviceFor(const mrpt::obs::CObservation2DRangeScan& scan);

/** Every 2D scan of a log (rawlog, .clf, .clf.gz; gbaram_apps::openScanSource)
 * with `device` set by deviceFor(first scan). Throws std::runtime_error
 * naming the file on unreadable input or scans of different sizes. */
ScipScanList scansFromLog(const std::string& path, ScipDeviceInfo& device);

/** Scans simulated at `poses` in `world` with the device's geometry (steps,
 * driverAperture(), DMAX), Gaussian range noise `noiseStd` [m] from a
 * generator seeded with `seed`. */
ScipScanList simulateScans(
	const mrpt::maps::COccupancyGridMap2D& world, const std::vector<mrpt::math::TPose2D>& poses,
	const ScipDeviceInfo& device, double noiseStd, uint32_t seed);

/** The emulator tool's built-in world: a 12 m x 8 m room with pillars and
 * boxes, and a path `laps` times round an ellipse in it at `speed` m/s
 * sampled at `rateHz`. */
mrpt::maps::COccupancyGridMap2D builtinRoom();
std::vector<mrpt::math::TPose2D> builtinRoomPath(double speed, double rateHz, unsigned laps);

}  // namespace gbaram_scip
