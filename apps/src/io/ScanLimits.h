/* gbaram_apps — internal to the readers: the bounds every number read from
 * a log must meet before it reaches MRPT or the SLAM (CARMEN lines and
 * rawlog scans alike). Each check returns what is wrong, or "" if the
 * value is fine. */
#pragma once

#include <cstddef>
#include <string>

namespace gbaram_apps::limits
{
/** Poses: |x|, |y| at most 100 km. No indoor or outdoor 2D laser map is
 * 100 km across, and at the finest grid (5 mm cells) a coordinate of 1e5 m
 * is cell 2e7, well inside an int. */
constexpr double kMaxCoordinate = 1e5;
/** Angles beyond 1000 rad (160 turns) are garbage, not an unwrapped angle. */
constexpr double kMaxAngle = 1e3;
/** Maximum range of a laser: 1 km (2D lasers reach 80 m; 1 km leaves room
 * and keeps the map's growth per scan bounded). */
constexpr double kMaxRange = 1e3;
/** Beams per scan: the densest 2D lasers give 2880 (0.125 deg over 360);
 * 10 000 leaves room and bounds the work per scan. */
constexpr std::size_t kMaxBeams = 10000;
/** Timestamps [s since 1970]: below 1e11 (the year ~5100). */
constexpr double kMaxTimestamp = 1e11;
/** The widest aperture: a full turn, plus a print-precision margin. */
constexpr double kMaxAperture = 2 * 3.14159265358979323846 + 1e-3;

std::string badCoordinate(double v);
std::string badAngle(double v);
std::string badTimestamp(double t);
/** A maximum range: positive, finite, at most kMaxRange. */
std::string badMaxRange(double r);
/** An aperture or field of view: positive, finite, at most kMaxAperture. */
std::string badAperture(double a);

}  // namespace gbaram_apps::limits
