/* mrpt_gbaram — GraphML and Graphviz DOT for the topological map
 * (TopologicalMap.h). Streams only: the app layer opens the files. */
#pragma once

#include <mrpt_gbaram/topology/TopologicalMap.h>

#include <iosfwd>

namespace mrpt_gbaram
{
/** GraphML through boost::write_graphml. Keys (attr.name):
 *  graph: mrpt_gbaram_format (string, "topology-1")
 *  node:  x, y, theta, count, prior, first_seen, last_seen (double);
 *         channel_names (string: names joined by one space);
 *         channels (string: channels joined by '|', each
 *         "mean0 mean1 ...;var0 var1 ...", no channels = "")
 *  edge:  bearing, length, heading_change, first_traversed,
 *         last_traversed (double); count (long); kind (string:
 *         "traversal" or "loop", PlaceEdge::loop; absent in files from
 *         before loop links = "traversal")
 * Node ids are "n<place id>". Every double is written with %.17g, so
 * write -> read -> write is byte-identical. */
void writeGraphML(const TopologicalMap& map, std::ostream& out);

/** Reads what writeGraphML writes (boost::read_graphml; attributes the
 * map does not know are ignored, missing ones keep their defaults).
 * Throws std::runtime_error with a one-line message ("readGraphML: ...")
 * on malformed input: bad XML, bad numbers or channel strings, self loops,
 * parallel edges, negative or non-finite edge lengths, non-finite poses, an
 * unknown mrpt_gbaram_format. Place ids are the node order in the file. An
 * edge written with source > target (other tools) is stored the other way
 * round with its bearing turned by pi and its heading change negated. The
 * edge geometry is kept verbatim, not re-derived from the poses.
 * Note: boost::read_graphml silently creates a node for an edge end that
 * names no declared node (it gets default attributes). */
TopologicalMap readGraphML(std::istream& in);

/** Scale of writeDot's positions: points (1/72 inch) per metre. */
constexpr double kDotPointsPerMetre = 72.0;

/** Graphviz DOT (boost::write_graphviz): a comment line stating the scale,
 * node label "id (N)", pos="X,Y!" in points (X = x * kDotPointsPerMetre,
 * two decimals), pinned; edge label "<length> m x<count>", loop links dashed; small fonts
 * (places are about a metre apart, an inch in the drawing). `neato -n -Tpng
 * topology.dot` draws the places at their metric positions, 1 m = 1 inch
 * (-n: positions given, in points). */
void writeDot(const TopologicalMap& map, std::ostream& out);

}  // namespace mrpt_gbaram
