/* libFuzzer harness: the topological map's GraphML reader (TopologyIO.h).
 * What it accepts must write back and read again to the same bytes (the
 * header's promise: write -> read -> write is byte-identical). Seeds:
 * corpus/graphml (maps written by writeGraphML). */
#include "FuzzSupport.h"

#include <mrpt_gbaram/topology/TopologyIO.h>

#include <sstream>
#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
	mrpt_gbaram::TopologicalMap map;
	try
	{
		std::istringstream in(gbaram_fuzz::asString(data, size));
		map = mrpt_gbaram::readGraphML(in);
	}
	catch (const std::runtime_error&)
	{
		return 0;  // rejected with a message: fine
	}
	std::ostringstream first;
	mrpt_gbaram::writeGraphML(map, first);
	std::istringstream again(first.str());
	mrpt_gbaram::TopologicalMap reread;
	try
	{
		reread = mrpt_gbaram::readGraphML(again);
	}
	catch (const std::runtime_error&)
	{
		gbaram_fuzz::require(false, "readGraphML rejects what writeGraphML wrote");
	}
	gbaram_fuzz::require(reread.numPlaces() == map.numPlaces(), "place count changed");
	gbaram_fuzz::require(reread.numEdges() == map.numEdges(), "edge count changed");
	std::ostringstream second;
	mrpt_gbaram::writeGraphML(reread, second);
	gbaram_fuzz::require(first.str() == second.str(), "write -> read -> write differs");
	std::ostringstream dot;
	mrpt_gbaram::writeDot(map, dot);
	return 0;
}
