/* gbaram_apps — gbaram-bench's pictures of one log: every run's trajectory
 * over this plugin's grid, and the relation error over time. Rendering
 * only; the caller saves them (saveImageAtomically). */
#pragma once

#include <mrpt/img/CImage.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt_gbaram/eval/Trajectory.h>

#include <string>
#include <utility>
#include <vector>

namespace gbaram_apps
{
/** A run's label and its data, drawn in the colour benchColor(index). */
struct LabelledTrajectory
{
	std::string label;
	mrpt_gbaram::Trajectory trajectory;
};
struct ErrorSeries
{
	std::string label;
	std::vector<std::pair<double, double>> t_err;  //!< (t2 in s, translational error in m)
};

/** The colour of the i-th run in both pictures. */
mrpt::img::TColor benchColor(std::size_t i);

/** The grid with every trajectory drawn on it in benchColor(i) and the
 * first one's start, in MapPicture.h's style (cropped, scale bar, legend
 * naming the runs, `title` at the top of the panel). */
mrpt::img::CImage trajectoriesImage(
	const mrpt::maps::COccupancyGridMap2D& grid, const std::vector<LabelledTrajectory>& runs,
	const std::string& title);

/** A plot of translational relation error (log scale, m) against time
 * since the first relation (s): one line per run, each point the median of
 * a window of `window` relations. */
mrpt::img::CImage errorPlotImage(
	const std::vector<ErrorSeries>& series, const std::string& title, std::size_t window = 25);

}  // namespace gbaram_apps
