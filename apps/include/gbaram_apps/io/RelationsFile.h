/* gbaram_apps — text files of the evaluation: Kümmerle relations and MRPT
 * simulated ground-truth paths; our own trajectory.txt, the third file an
 * evaluation reads, is TrajectoryFile.h (included here).
 *
 * All loaders skip blank lines and lines whose first non-blank character is
 * '#', and throw std::runtime_error with a one-line message
 * "<file>:<line>: <what>" on a bad line (too few / too many fields, a field
 * that is not a number, NaN or infinity, time going backwards), or
 * "<file>: cannot open file" if the file cannot be read. */
#pragma once

#include <gbaram_apps/io/TrajectoryFile.h>
#include <mrpt_gbaram/eval/RelationMetric.h>
#include <mrpt_gbaram/eval/Trajectory.h>

#include <iosfwd>
#include <string>
#include <vector>

namespace gbaram_apps
{
/** Relations, one a line: `t1 t2 x y z roll pitch yaw` (exactly 8 fields;
 * seconds, metres, radians). Only x, y and yaw are kept (delta). Order is
 * kept as in the file (relations need not be sorted). */
std::vector<mrpt_gbaram::Relation> loadRelations(const std::string& path);
/** As loadRelations(path), from a stream; `name` stands for the file in
 * messages ("<name>:<line>: <what>"). */
std::vector<mrpt_gbaram::Relation> loadRelations(std::istream& in, const std::string& name);

/** MRPT simulated ground truth (`<dataset>.rawlog.GT.txt` of
 * graphslam-engine-demos): `timestamp x y phi` per line (seconds, metres,
 * radians). Extra numeric columns after the fourth (up to 64 fields in all)
 * are read and ignored. Timestamps must be non-decreasing. Checked against
 * simul.rawlog.GT.txt and range_030_bearing_015.rawlog.GT.txt of MRPT 2.5:
 * both have exactly these 4 columns, no header. */
mrpt_gbaram::Trajectory loadGroundTruthPath(const std::string& path);
/** As loadGroundTruthPath(path), from a stream named `name` in messages. */
mrpt_gbaram::Trajectory loadGroundTruthPath(std::istream& in, const std::string& name);

}  // namespace gbaram_apps
