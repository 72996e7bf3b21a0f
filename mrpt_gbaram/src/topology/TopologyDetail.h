/* mrpt_gbaram — internal: small helpers shared by the topological map
 * (TopologicalMap.cpp) and its GraphML/DOT I/O (TopologyIO.cpp). */
#pragma once

#include "topology/AngleWrap.h"
#include <mrpt_gbaram/topology/TopologicalMap.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

namespace mrpt_gbaram::topology_detail
{
/** "place <id>", as messages name a place. */
inline std::string placeName(std::size_t id)
{
	return "place " + std::to_string(id);
}

/** Messages go on one line (Boost/ptree messages may hold newlines). */
inline std::string oneLine(std::string s)
{
	std::replace(s.begin(), s.end(), '\n', ' ');
	std::replace(s.begin(), s.end(), '\r', ' ');
	return s;
}

/** The same link seen from its other end. */
inline PlaceEdge reversed(PlaceEdge pe)
{
	pe.bearing = wrapAngle(pe.bearing + M_PI);
	pe.heading_change = wrapAngle(-pe.heading_change);
	return pe;
}

}  // namespace mrpt_gbaram::topology_detail
