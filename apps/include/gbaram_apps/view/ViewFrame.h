/* gbaram_apps — what gbaram-view draws at one moment (a replay after some
 * scans, or a saved map being explored), and which layers are on. Plain
 * data: ViewScene turns it into an MRPT 3D scene. */
#pragma once

#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TPose2D.h>
#include <mrpt_gbaram/eval/Trajectory.h>
#include <mrpt_gbaram/metric/KeyframeGraph.h>
#include <mrpt_gbaram/metric/ScanMatcher.h>
#include <mrpt_gbaram/topology/TopologicalMap.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace gbaram_apps
{
/** The layers of the view, each can be switched off. */
struct ViewLayers
{
	bool grid = true;  //!< the occupancy grid
	bool path = true;  //!< the trajectory so far
	bool scan = true;  //!< the current scan's endpoints at the estimated pose
	bool population = true;	 //!< the SSGA's final population, coloured by fitness
	bool prediction = true;	 //!< the motion prior's prediction and the estimated pose
	bool places = true;	 //!< places (discs) with their ids
	bool links = true;	//!< links between places
	bool loops = true;	//!< loop-closure searches: accepted, proposed, rejected
	bool route = true;	//!< the planned route (explore mode)
};

/** The layer names of --hide, in ViewLayers' order. */
const std::vector<std::string>& viewLayerNames();
/** Switches off the layers named in `csv` ("scan,population"); throws
 * std::invalid_argument naming an unknown layer. */
void hideLayers(ViewLayers& layers, const std::string& csv);
/** The flag of layer `name` (one of viewLayerNames()), or nullptr. */
bool* layerFlag(ViewLayers& layers, const std::string& name);

/** A loop-closure search drawn as a line from the new keyframe to the old
 * one it was matched against (at their current poses). */
struct LoopLine
{
	mrpt::math::TPoint2D from, to;
	mrpt_gbaram::LoopAttempt::Outcome outcome = mrpt_gbaram::LoopAttempt::Outcome::Proposed;
};

struct ViewFrame
{
	const mrpt::maps::COccupancyGridMap2D* grid = nullptr;	//!< not owned; may be null
	mrpt_gbaram::Trajectory path;
	std::vector<mrpt::math::TPoint2D> scan;	 //!< endpoints, world frame
	std::vector<mrpt_gbaram::MatchCandidate> population;
	std::optional<mrpt::math::TPose2D> pose, predicted;
	mrpt_gbaram::TopologicalMap topology;
	std::vector<LoopLine> loops;
	std::vector<std::size_t> route;	 //!< place ids along the planned route
	std::vector<std::size_t> selected;	//!< places clicked (explore mode)
	/** The text of the side panel, one line each. */
	std::vector<std::string> panel;
	/** Bumped whenever `grid` changed (the scene rebuilds its texture then). */
	std::size_t grid_version = 0;
};

}  // namespace gbaram_apps
