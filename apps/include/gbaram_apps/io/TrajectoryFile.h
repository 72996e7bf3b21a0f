/* gbaram_apps — trajectory.txt, the trajectory of a run, one line per scan:
 *   timestamp x y theta [place]
 * seconds, metres, radians ("%.6f" each) and the place that won the scan
 * ("%ld", -1: no place yet). gbaram-slam and gbaram-slam-live write the
 * fifth column for every scan that has a place entry (HybridMap.h),
 * gbaram-bench's runs write 4 columns. No header line. */
#pragma once

#include <mrpt_gbaram/eval/Trajectory.h>

#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace gbaram_apps
{
/** What trajectory.txt holds. */
struct TrajectoryFile
{
	mrpt_gbaram::Trajectory trajectory;
	/** scan_places[i]: the place of pose i; as long as the run of 5-column
	 * lines at the top of the file (read only when asked for). */
	std::vector<long> scan_places;
};

/** The text of trajectory.txt: pose i gets the fifth column when `places`
 * has an entry i. */
std::string trajectoryText(
	const mrpt_gbaram::Trajectory& traj, const std::vector<long>* places = nullptr);

/** Writes trajectoryText(traj, places) to `path` atomically (AtomicFile.h). */
void writeTrajectoryFile(
	const std::string& path, const mrpt_gbaram::Trajectory& traj,
	const std::vector<long>* places = nullptr);

/** Writes trajectoryText(traj) (4 columns) to `out`. */
void writeTrajectoryTxt(std::ostream& out, const mrpt_gbaram::Trajectory& traj);

/** Reads trajectory.txt. Blank lines and lines whose first field starts
 * with '#' are skipped, CRLF is fine; a line has 4 or 5 fields, the first
 * four finite numbers, and timestamps never go backwards.
 * With `numPlaces`, the fifth field is a place, an integer in
 * [-1, numPlaces), and the 5-field lines must come first (they make
 * scan_places); without it, the fifth field is a finite number, ignored.
 * Throws std::runtime_error with one line: "<file>: cannot open file",
 * "<file>: read error" or "<file>:<line>: <what>". */
TrajectoryFile readTrajectoryFile(
	const std::string& path, std::optional<std::size_t> numPlaces = std::nullopt);

/** The poses of trajectory.txt: readTrajectoryFile(path).trajectory. */
mrpt_gbaram::Trajectory loadTrajectoryTxt(const std::string& path);

}  // namespace gbaram_apps
