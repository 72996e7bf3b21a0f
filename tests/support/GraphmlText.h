/* gbaram_test — a topological map to and from GraphML text in memory. */
#pragma once

#include <mrpt_gbaram/topology/TopologicalMap.h>

#include <sstream>
#include <string>

namespace gbaram_test
{
/** The GraphML that TopologicalMap::writeGraphML() writes for m. */
inline std::string graphml(const mrpt_gbaram::TopologicalMap& m)
{
	std::ostringstream os;
	m.writeGraphML(os);
	return os.str();
}

/** TopologicalMap::readGraphML() of the text s. */
inline mrpt_gbaram::TopologicalMap fromGraphml(const std::string& s)
{
	std::istringstream is(s);
	return mrpt_gbaram::TopologicalMap::readGraphML(is);
}

}  // namespace gbaram_test
