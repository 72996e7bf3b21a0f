/* gbaram_apps — internal to the CARMEN reader: the record types it reads,
 * one parser each (RobotLaserRecord.cpp, FLaserRecord.cpp, OdomRecord.cpp).
 * The layouts and decisions are those of CarmenLogReader.h; problems are
 * LineErrors. */
#pragma once

#include "CarmenFields.h"

#include <gbaram_apps/io/ScanSource.h>
#include <mrpt/poses/CPose2D.h>

#include <cstddef>
#include <string>

namespace gbaram_apps::carmen
{
/** The line being parsed, for warnings and ScanRecord::where. */
struct LinePlace
{
	const std::string& path;
	std::size_t lineNo;
	std::string str() const { return path + ":" + std::to_string(lineNo); }
};

/** A ROBOTLASER1 line: true and the scan (sensorLabel "LASER") in `out`,
 * or false for a line of fewer than 2 readings (skipped, with a warning).
 * `warnedFov` is set by the first field_of_view mismatch warning. */
bool parseRobotLaser1(
	const Tokens& tok, const LinePlace& at, bool& warnedFov, ScanRecord& out, ScanSourceStats& st);

/** A FLASER line: as parseRobotLaser1, sensorLabel "FLASER"; its readings
 * are invalid from `maxRange` on. */
bool parseFLaser(
	const Tokens& tok, const LinePlace& at, double maxRange, ScanRecord& out, ScanSourceStats& st);

/** An ODOM line: every field checked; the pose. */
mrpt::poses::CPose2D parseOdom(const Tokens& tok);

}  // namespace gbaram_apps::carmen
