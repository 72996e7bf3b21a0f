/* mrpt_gbaram — the topological half of the hybrid map (paper §II.B,
 * Algorithm 2; docs/DESIGN.md §3 "Topological map").
 *
 * A place is a node learnt by the Bayesian ARAM: its channel Gaussians, its
 * count N, its prior, the pose it stands for and when it was first and last
 * seen. An edge joins two places the robot moved between, with its geometry
 * (bearing, length, heading change) and how often it was traversed.
 *
 * Graph type: boost::adjacency_list<vecS, vecS, undirectedS, ...>.
 *  - undirected, because a corridor between two places can be driven both
 *    ways and the paper counts traversals per pair, not per direction; one
 *    edge per pair keeps `count` the number of traversals of that link and
 *    lets A* walk it in either direction. An edge is stored from the lower
 *    place id to the higher (boost::source < boost::target when iterating
 *    boost::edges; GraphML source < target) and its geometry is as seen
 *    from the lower id to the higher, whichever way it was first driven.
 *    Ids follow creation order, so that is "from the older place".
 *    edgeBetween(a, b) gives it as seen from a to b. (Do not rely on
 *    boost::source of a descriptor from boost::edge or out_edges: for an
 *    undirected graph it is the vertex you asked from.)
 *  - vecS vertices: the vertex descriptor IS the place id (0, 1, 2, ... in
 *    creation order) and PlaceNode::id always equals it. Places are never
 *    removed (removal would renumber them).
 *  - at most one edge per pair of distinct places; no self loops.
 *
 * Invariant kept by this class: every edge's length/bearing/heading change
 * are those of its end places' current poses (addPlace/updatePlace/
 * linkOrTraverse refresh them). That makes the Euclidean heuristic of
 * shortestPath admissible. A map read from GraphML keeps the file's values
 * verbatim (lossless round trip) and is not re-derived.
 *
 * No file I/O here: GraphML and DOT (TopologyIO.h) go through
 * std::istream/std::ostream; the app layer opens the files. */
#pragma once

#include <mrpt_gbaram/topology/ChannelGaussian.h>

#include <boost/graph/adjacency_list.hpp>

#include <cstddef>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace mrpt_gbaram
{
/** One place (ARAM node j). */
struct PlaceNode
{
	std::size_t id = 0;	 //!< == vertex descriptor; set by TopologicalMap
	std::vector<ChannelGaussian> channels;	//!< one Gaussian per ARAM channel
	/** Names of the channels, same order as `channels` (or empty). Each name
	 * is non-empty and has no whitespace (GraphML encoding, see below). */
	std::vector<std::string> channel_names;
	double count = 1;  //!< N_j: inputs learnt by this place
	double prior = 1;  //!< p(c_j), as the ARAM keeps it
	double x = 0, y = 0, theta = 0;	 //!< pose the place stands for [m, m, rad]
	double first_seen = 0, last_seen = 0;  //!< [s]

	bool operator==(const PlaceNode& o) const;
	bool operator!=(const PlaceNode& o) const { return !(*this == o); }
};

/** A link between two places; geometry as seen from the lower place id to
 * the higher. */
struct PlaceEdge
{
	double bearing = 0;	 //!< direction from source (lower id) to target [rad], world frame
	double length = 0;	//!< straight distance between the two places [m]
	double heading_change = 0;	//!< theta_target - theta_source, in (-pi, pi]
	std::size_t count = 1;	//!< traversals (either direction)
	double first_traversed = 0, last_traversed = 0;	 //!< [s]
	/** A loop link (GraphML kind "loop"): a loop closure of the keyframe
	 * graph joined scans these two places won, though the robot never
	 * moved between them (count 0 until it does). */
	bool loop = false;

	bool operator==(const PlaceEdge& o) const;
	bool operator!=(const PlaceEdge& o) const { return !(*this == o); }
};

/** The graph itself (see the file comment for the choice of selectors). */
using TopologyGraph =
	boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, PlaceNode, PlaceEdge>;

/** One edge, for iteration without Boost.Graph. */
struct PlaceLink
{
	std::size_t source = 0, target = 0;	 //!< source < target
	PlaceEdge edge;
};

/** Result of TopologicalMap::shortestPath. */
struct PlanResult
{
	std::vector<std::size_t> places;  //!< from ... to; consecutive ones share an edge
	double length = 0;	//!< sum of the edge lengths along `places` [m]
	bool found = false;
	std::string message;  //!< why not found (empty when found)
};

class TopologicalMap;
/** GraphML reader, declared here for the friend below; see TopologyIO.h. */
TopologicalMap readGraphML(std::istream& in);

class TopologicalMap
{
   public:
	/** Adds a place; returns its id (== numPlaces() before the call). The
	 * node's `id` field is overwritten with it. Throws std::invalid_argument
	 * on a malformed node (see validatePlace). */
	std::size_t addPlace(PlaceNode node);

	/** Replaces place `id` (its `id` field is kept) and refreshes the
	 * geometry of its edges. Throws std::out_of_range on a bad id,
	 * std::invalid_argument on a malformed node. */
	void updatePlace(std::size_t id, PlaceNode node);

	/** Algorithm 2's "add edge / update edge": the robot went from place
	 * `from` to place `to` at time `t` [s]. Creates the edge (count 1,
	 * geometry from the two poses, first/last_traversed = t) or increments
	 * the count of the existing one (whichever way it is stored), refreshes
	 * its geometry and sets last_traversed = max(last_traversed, t).
	 * from == to is not a traversal and does nothing. Throws
	 * std::out_of_range on a bad id. */
	void linkOrTraverse(std::size_t from, std::size_t to, double t);
	/** A loop closure joined places a and b at time t [s]: when no edge
	 * joins them yet, adds a loop link (loop = true, count 0, geometry from
	 * the poses, first/last_traversed = t) and returns true; otherwise (or
	 * a == b) changes nothing and returns false. Throws std::out_of_range on
	 * a bad id. */
	bool linkLoop(std::size_t a, std::size_t b, double t);

	std::size_t numPlaces() const;
	std::size_t numEdges() const;
	/** Throws std::out_of_range on a bad id. */
	const PlaceNode& place(std::size_t id) const;

	/** The edge joining a and b with its geometry as seen going from a to b
	 * (bearing turned by pi and heading change negated when a > b); nullopt
	 * when there is none or an id is bad. */
	std::optional<PlaceEdge> edgeBetween(std::size_t a, std::size_t b) const;
	/** All edges, in storage order. */
	std::vector<PlaceLink> edges() const;
	/** Ids of the places sharing an edge with `id`. */
	std::vector<std::size_t> neighbours(std::size_t id) const;
	/** For Boost.Graph algorithms; read-only so the invariants hold. */
	const TopologyGraph& graph() const { return graph_; }

	/** The place whose (x, y) is nearest; ties go to the lowest id; nullopt
	 * for an empty map. Linear scan: O(numPlaces()). */
	std::optional<std::size_t> nearestPlace(double x, double y) const;

	/** A* (boost::astar_search), edge weight = length, heuristic = Euclidean
	 * distance between the place positions. Never throws: bad ids and
	 * unreachable goals give found = false and a message naming the places.
	 * from == to gives the one-place path of length 0. */
	PlanResult shortestPath(std::size_t from, std::size_t to) const;

	/** GraphML and DOT, as the free functions of TopologyIO.h (which
	 * document the formats): writeGraphML(*this, out), readGraphML(in),
	 * writeDot(*this, out). */
	void writeGraphML(std::ostream& out) const;
	static TopologicalMap readGraphML(std::istream& in);
	void writeDot(std::ostream& out) const;

	/** Same places (all fields) and same edges in the same storage order. */
	bool operator==(const TopologicalMap& o) const;
	bool operator!=(const TopologicalMap& o) const { return !(*this == o); }

	/** Throws std::invalid_argument when channel sizes disagree (mean vs
	 * var), when names are given but not one per channel, or a name is empty
	 * or contains whitespace. */
	static void validatePlace(const PlaceNode& node);

   private:
	/** Fills graph_ verbatim from the file (TopologyIO.cpp). */
	friend TopologicalMap mrpt_gbaram::readGraphML(std::istream& in);

	void checkId(std::size_t id, const char* what) const;
	/** Re-derives an edge's geometry from its end places' poses. */
	void refreshGeometry(TopologyGraph::edge_descriptor e);

	TopologyGraph graph_;
};

}  // namespace mrpt_gbaram
