/* mrpt_gbaram — internal: the robust back end of the keyframe graph. A 2D
 * pose graph solved with Ceres, whose loop edges are switchable constraints
 * (Sünderhauf & Protzel, IROS 2012): each loop edge has a switch s in [0, 1]
 * that scales its residual, and a prior pulls s to 1 with std switch_sigma.
 * A loop edge the rest of the graph contradicts costs less switched off
 * than on, so one wrong loop edge cannot fold the map. Ceres stays inside
 * the library (this header is not installed). */
#pragma once

#include <mrpt/math/TPose2D.h>
#include <mrpt_gbaram/metric/KeyframeGraph.h>

#include <string>
#include <vector>

namespace mrpt_gbaram::detail
{
struct PoseGraphSolution
{
	bool ok = false;  //!< usable: converged or stopped with finite values
	std::vector<mrpt::math::TPose2D> poses;	 //!< one per node
	std::vector<double> weights;  //!< one per edge: its switch (1 if not a loop edge)
	std::string message;  //!< why it is not ok
};

/** Optimizes the poses `init` (node 0 fixed) under `edges`. Never throws on
 * numeric trouble: a non-finite start, a solver failure or a non-finite
 * result gives ok = false and the reason. */
PoseGraphSolution solveRobustPoseGraph(
	const std::vector<mrpt::math::TPose2D>& init, const std::vector<GraphEdge>& edges,
	double switch_sigma, unsigned max_iterations);

}  // namespace mrpt_gbaram::detail
