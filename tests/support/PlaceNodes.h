/* gbaram_test — topological places made by hand. */
#pragma once

#include <mrpt_gbaram/topology/TopologicalMap.h>

namespace gbaram_test
{
/** A place at (x, y, theta), everything else left at its default. */
inline mrpt_gbaram::PlaceNode placeAt(double x, double y, double theta = 0)
{
	mrpt_gbaram::PlaceNode n;
	n.x = x;
	n.y = y;
	n.theta = theta;
	return n;
}

}  // namespace gbaram_test
