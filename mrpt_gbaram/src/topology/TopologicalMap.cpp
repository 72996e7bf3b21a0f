/* mrpt_gbaram — topological map: see TopologicalMap.h. Its GraphML and DOT
 * I/O is in TopologyIO.cpp. */
#include "topology/TopologyDetail.h"
#include <mrpt_gbaram/topology/TopologicalMap.h>

#include <boost/graph/astar_search.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace mrpt_gbaram
{
using topology_detail::oneLine;
using topology_detail::placeName;
using topology_detail::reversed;

namespace
{
using Vertex = TopologyGraph::vertex_descriptor;
using Edge = TopologyGraph::edge_descriptor;

// ----------------------------------------------------------------- A*

struct GoalReached
{
};

/** Stops the search when the goal is taken off the open list: its distance
 * is then final (admissible heuristic; Boost re-opens closed vertices). */
class GoalVisitor : public boost::default_astar_visitor
{
   public:
	explicit GoalVisitor(Vertex goal) : goal_(goal) {}
	void examine_vertex(Vertex u, const TopologyGraph&) const
	{
		if (u == goal_) throw GoalReached{};
	}

   private:
	Vertex goal_;
};

/** Straight-line distance to the goal: never more than the remaining route,
 * because every edge is at least as long as the straight line it joins. */
class EuclideanHeuristic : public boost::astar_heuristic<TopologyGraph, double>
{
   public:
	EuclideanHeuristic(const TopologyGraph& g, Vertex goal) : g_(&g), goal_(goal) {}
	double operator()(Vertex u) const
	{
		const auto& a = (*g_)[u];
		const auto& b = (*g_)[goal_];
		return std::hypot(a.x - b.x, a.y - b.y);
	}

   private:
	const TopologyGraph* g_;
	Vertex goal_;
};
}  // namespace

// ------------------------------------------------------------ equality

bool PlaceNode::operator==(const PlaceNode& o) const
{
	return id == o.id && channels == o.channels && channel_names == o.channel_names &&
		count == o.count && prior == o.prior && x == o.x && y == o.y && theta == o.theta &&
		first_seen == o.first_seen && last_seen == o.last_seen;
}

bool PlaceEdge::operator==(const PlaceEdge& o) const
{
	return bearing == o.bearing && length == o.length && heading_change == o.heading_change &&
		count == o.count && first_traversed == o.first_traversed &&
		last_traversed == o.last_traversed && loop == o.loop;
}

bool TopologicalMap::operator==(const TopologicalMap& o) const
{
	if (numPlaces() != o.numPlaces() || numEdges() != o.numEdges()) return false;
	for (std::size_t i = 0; i < numPlaces(); ++i)
		if (graph_[i] != o.graph_[i]) return false;
	const auto a = edges(), b = o.edges();
	for (std::size_t i = 0; i < a.size(); ++i)
		if (a[i].source != b[i].source || a[i].target != b[i].target || a[i].edge != b[i].edge)
			return false;
	return true;
}

// ------------------------------------------------------------ building

void TopologicalMap::validatePlace(const PlaceNode& node)
{
	for (std::size_t k = 0; k < node.channels.size(); ++k)
		if (node.channels[k].mean.size() != node.channels[k].var.size())
			throw std::invalid_argument(
				"place channel " + std::to_string(k) + ": mean has " +
				std::to_string(node.channels[k].mean.size()) + " values, var has " +
				std::to_string(node.channels[k].var.size()));
	if (!node.channel_names.empty() && node.channel_names.size() != node.channels.size())
		throw std::invalid_argument(
			"place has " + std::to_string(node.channel_names.size()) + " channel names for " +
			std::to_string(node.channels.size()) + " channels");
	for (const auto& n : node.channel_names)
	{
		const bool bad = n.empty() || std::any_of(n.begin(), n.end(), [](char c) {
							 return std::isspace(static_cast<unsigned char>(c)) != 0;
						 });
		if (bad)
			throw std::invalid_argument(
				"channel name \"" + n + "\" must be non-empty and have no whitespace");
	}
}

void TopologicalMap::checkId(std::size_t id, const char* what) const
{
	if (id >= numPlaces())
		throw std::out_of_range(
			std::string(what) + ": " + placeName(id) + " does not exist (the map has " +
			std::to_string(numPlaces()) + " places)");
}

std::size_t TopologicalMap::addPlace(PlaceNode node)
{
	validatePlace(node);
	node.id = numPlaces();
	return boost::add_vertex(std::move(node), graph_);
}

void TopologicalMap::updatePlace(std::size_t id, PlaceNode node)
{
	checkId(id, "updatePlace");
	validatePlace(node);
	node.id = id;
	graph_[id] = std::move(node);
	for (auto [it, end] = boost::out_edges(id, graph_); it != end; ++it) refreshGeometry(*it);
}

void TopologicalMap::refreshGeometry(Edge e)
{
	// Canonical orientation: lower id -> higher id (see the header). The
	// descriptor's own source is whichever end it was reached from.
	const std::size_t a = boost::source(e, graph_), b = boost::target(e, graph_);
	const auto& s = graph_[std::min(a, b)];
	const auto& t = graph_[std::max(a, b)];
	auto& pe = graph_[e];
	const double dx = t.x - s.x, dy = t.y - s.y;
	pe.length = std::hypot(dx, dy);
	pe.bearing = std::atan2(dy, dx);  // 0 for coincident places
	pe.heading_change = wrapAngle(t.theta - s.theta);
}

void TopologicalMap::linkOrTraverse(std::size_t from, std::size_t to, double t)
{
	checkId(from, "linkOrTraverse");
	checkId(to, "linkOrTraverse");
	if (from == to) return;
	// Undirected: edge(from, to) also finds an edge stored as (to, from).
	auto [e, exists] = boost::edge(from, to, graph_);
	if (exists)
	{
		auto& pe = graph_[e];
		++pe.count;
		pe.last_traversed = std::max(pe.last_traversed, t);
	}
	else
	{
		PlaceEdge pe;
		pe.count = 1;
		pe.first_traversed = pe.last_traversed = t;
		e = boost::add_edge(std::min(from, to), std::max(from, to), pe, graph_).first;
	}
	refreshGeometry(e);
}

bool TopologicalMap::linkLoop(std::size_t a, std::size_t b, double t)
{
	checkId(a, "linkLoop");
	checkId(b, "linkLoop");
	if (a == b || boost::edge(a, b, graph_).second) return false;
	PlaceEdge pe;
	pe.count = 0;
	pe.loop = true;
	pe.first_traversed = pe.last_traversed = t;
	refreshGeometry(boost::add_edge(std::min(a, b), std::max(a, b), pe, graph_).first);
	return true;
}

// ------------------------------------------------------------ queries

std::size_t TopologicalMap::numPlaces() const
{
	return boost::num_vertices(graph_);
}
std::size_t TopologicalMap::numEdges() const
{
	return boost::num_edges(graph_);
}

const PlaceNode& TopologicalMap::place(std::size_t id) const
{
	checkId(id, "place");
	return graph_[id];
}

std::optional<PlaceEdge> TopologicalMap::edgeBetween(std::size_t a, std::size_t b) const
{
	if (a >= numPlaces() || b >= numPlaces()) return std::nullopt;
	const auto [e, exists] = boost::edge(a, b, graph_);
	if (!exists) return std::nullopt;
	PlaceEdge pe = graph_[e];
	if (a > b) pe = reversed(pe);  // stored b -> a: look the other way
	return pe;
}

std::vector<PlaceLink> TopologicalMap::edges() const
{
	std::vector<PlaceLink> out;
	out.reserve(numEdges());
	for (auto [it, end] = boost::edges(graph_); it != end; ++it)
		out.push_back({boost::source(*it, graph_), boost::target(*it, graph_), graph_[*it]});
	return out;
}

std::vector<std::size_t> TopologicalMap::neighbours(std::size_t id) const
{
	checkId(id, "neighbours");
	std::vector<std::size_t> out;
	for (auto [it, end] = boost::adjacent_vertices(id, graph_); it != end; ++it) out.push_back(*it);
	return out;
}

std::optional<std::size_t> TopologicalMap::nearestPlace(double x, double y) const
{
	std::optional<std::size_t> best;
	double bestD2 = std::numeric_limits<double>::infinity();
	for (std::size_t i = 0; i < numPlaces(); ++i)
	{
		const double dx = graph_[i].x - x, dy = graph_[i].y - y;
		const double d2 = dx * dx + dy * dy;
		if (d2 < bestD2)  // strict: ties keep the lowest id
		{
			bestD2 = d2;
			best = i;
		}
	}
	return best;
}

// ------------------------------------------------------------ planning

PlanResult TopologicalMap::shortestPath(std::size_t from, std::size_t to) const
{
	PlanResult r;
	for (const std::size_t id : {from, to})
		if (id >= numPlaces())
		{
			r.message = "no route from " + placeName(from) + " to " + placeName(to) + ": " +
				placeName(id) + " does not exist (the map has " + std::to_string(numPlaces()) +
				" places)";
			return r;
		}

	const std::size_t n = numPlaces();
	std::vector<Vertex> pred(n);
	std::vector<double> dist(n, std::numeric_limits<double>::infinity());
	const auto index = boost::get(boost::vertex_index, graph_);
	bool reached = false;
	try
	{
		boost::astar_search(
			graph_, from, EuclideanHeuristic(graph_, to),
			boost::predecessor_map(boost::make_iterator_property_map(pred.begin(), index))
				.distance_map(boost::make_iterator_property_map(dist.begin(), index))
				.weight_map(boost::get(&PlaceEdge::length, graph_))
				.visitor(GoalVisitor(to)));
	}
	catch (const GoalReached&)
	{
		reached = true;
	}
	catch (const std::exception& e)	 // e.g. boost::negative_edge
	{
		r.message = "no route from " + placeName(from) + " to " + placeName(to) +
			": A* failed: " + oneLine(e.what());
		return r;
	}
	if (!reached)
	{
		r.message = "no route from " + placeName(from) + " to " + placeName(to) +
			": they are not connected (different components of the "
			"topological map)";
		return r;
	}

	for (Vertex v = to; v != from; v = pred[v]) r.places.push_back(v);
	r.places.push_back(from);
	std::reverse(r.places.begin(), r.places.end());
	for (std::size_t i = 1; i < r.places.size(); ++i)
		r.length += graph_[boost::edge(r.places[i - 1], r.places[i], graph_).first].length;
	r.found = true;
	return r;
}

}  // namespace mrpt_gbaram
