/* mrpt_gbaram — topological map: see TopologicalMap.h. */
#include <mrpt_gbaram/topology/TopologicalMap.h>

#include <boost/graph/astar_search.hpp>
#include <boost/graph/graphml.hpp>
#include <boost/graph/graphviz.hpp>
#include <boost/property_map/dynamic_property_map.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <istream>
#include <limits>
#include <ostream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace mrpt_gbaram
{
namespace
{
using Vertex = TopologyGraph::vertex_descriptor;
using Edge = TopologyGraph::edge_descriptor;

/** Value of the graph-level GraphML key mrpt_gbaram_format. Bump it when the
 * attribute set or an encoding changes. */
const char* const kFormat = "topology-1";

// ---------------------------------------------------------------- numbers

/** %.17g: enough digits for any double to parse back to the same bits. */
std::string formatPrecise(double v)
{
	char buf[40];
	std::snprintf(buf, sizeof(buf), "%.17g", v);
	return buf;
}

/** Parses one whole token as a double; throws std::runtime_error otherwise. */
double parseDouble(const std::string& tok, const char* what)
{
	if (tok.empty()) throw std::runtime_error(std::string("empty number in ") + what);
	char* end = nullptr;
	const double v = std::strtod(tok.c_str(), &end);
	if (end != tok.c_str() + tok.size())
		throw std::runtime_error(
			std::string("bad number \"") + tok + "\" in " + what);
	return v;
}

/** Angle to (-pi, pi]. */
double wrapAngle(double a)
{
	double r = std::remainder(a, 2 * M_PI);  // [-pi, pi]
	if (r <= -M_PI) r += 2 * M_PI;
	return r;
}

/** Splits on one separator character, keeping empty pieces. */
std::vector<std::string> split(const std::string& s, char sep)
{
	std::vector<std::string> out;
	std::string cur;
	for (char c : s)
	{
		if (c == sep)
		{
			out.push_back(cur);
			cur.clear();
		}
		else
			cur += c;
	}
	out.push_back(cur);
	return out;
}

/** Messages go on one line (Boost/ptree messages may hold newlines). */
std::string oneLine(std::string s)
{
	std::replace(s.begin(), s.end(), '\n', ' ');
	std::replace(s.begin(), s.end(), '\r', ' ');
	return s;
}

// ------------------------------------------------------ channel encoding

/** "m0 m1;v0 v1|m0;v0": channels joined by '|', mean and var by ';',
 * numbers by one space. No channels = "". */
std::string encodeChannels(const std::vector<ChannelGaussian>& chans)
{
	std::string s;
	for (std::size_t k = 0; k < chans.size(); ++k)
	{
		if (k) s += '|';
		for (std::size_t i = 0; i < chans[k].mean.size(); ++i)
			s += (i ? " " : "") + formatPrecise(chans[k].mean[i]);
		s += ';';
		for (std::size_t i = 0; i < chans[k].var.size(); ++i)
			s += (i ? " " : "") + formatPrecise(chans[k].var[i]);
	}
	return s;
}

std::vector<double> decodeNumbers(const std::string& s)
{
	std::vector<double> v;
	if (s.empty()) return v;
	for (const auto& tok : split(s, ' ')) v.push_back(parseDouble(tok, "channels"));
	return v;
}

std::vector<ChannelGaussian> decodeChannels(const std::string& s)
{
	std::vector<ChannelGaussian> chans;
	if (s.empty()) return chans;
	for (const auto& c : split(s, '|'))
	{
		const auto parts = split(c, ';');
		if (parts.size() != 2)
			throw std::runtime_error(
				"bad channel \"" + c + "\" (expected \"means;variances\")");
		chans.push_back({decodeNumbers(parts[0]), decodeNumbers(parts[1])});
	}
	return chans;
}

std::string encodeNames(const std::vector<std::string>& names)
{
	std::string s;
	for (std::size_t k = 0; k < names.size(); ++k) s += (k ? " " : "") + names[k];
	return s;
}

std::vector<std::string> decodeNames(const std::string& s)
{
	if (s.empty()) return {};
	return split(s, ' ');  // empty pieces are caught by validatePlace
}

// --------------------------------------------------- GraphML property maps

/** Wraps a double so that dynamic_property_map's `ostringstream << value`
 * (default precision 6!) prints all 17 significant digits instead. */
struct Precise
{
	double v;
};
std::ostream& operator<<(std::ostream& o, const Precise& p)
{
	return o << formatPrecise(p.v);
}

/** A read/write property map from callbacks. `Wire` is the value type the
 * GraphML reader hands over (it decides attr.type on writing); `Out` is what
 * get() returns and is streamed by the writer. */
template <class Key, class Wire, class Out>
struct AttrMap
{
	using key_type = Key;
	using value_type = Wire;
	using reference = Out;
	using category = boost::read_write_property_map_tag;
	std::function<Out(const Key&)> getter;
	std::function<void(const Key&, const Wire&)> setter;
};
template <class K, class W, class O>
O get(const AttrMap<K, W, O>& m, const K& k)
{
	return m.getter(k);
}
template <class K, class W, class O>
void put(const AttrMap<K, W, O>& m, const K& k, const W& v)
{
	m.setter(k, v);
}

/** The one list of GraphML keys, used by both the writer and the reader so
 * that they cannot drift apart. The maps keep pointers to `g` and `format`. */
boost::dynamic_properties makeProperties(TopologyGraph& g, std::string& format)
{
	// Unknown keys (e.g. yEd's layout data) are ignored when reading.
	boost::dynamic_properties dp(boost::ignore_other_properties);
	TopologyGraph* pg = &g;

	dp.property(
		"mrpt_gbaram_format",
		AttrMap<TopologyGraph*, std::string, std::string>{
			[&format](TopologyGraph* const&) { return format; },
			[&format](TopologyGraph* const&, const std::string& v) { format = v; }});

	auto nodeDouble = [&](const char* name, double PlaceNode::*f) {
		dp.property(
			name, AttrMap<Vertex, double, Precise>{
					  [pg, f](const Vertex& v) { return Precise{(*pg)[v].*f}; },
					  [pg, f](const Vertex& v, const double& d) { (*pg)[v].*f = d; }});
	};
	nodeDouble("x", &PlaceNode::x);
	nodeDouble("y", &PlaceNode::y);
	nodeDouble("theta", &PlaceNode::theta);
	nodeDouble("count", &PlaceNode::count);
	nodeDouble("prior", &PlaceNode::prior);
	nodeDouble("first_seen", &PlaceNode::first_seen);
	nodeDouble("last_seen", &PlaceNode::last_seen);
	dp.property(
		"channels",
		AttrMap<Vertex, std::string, std::string>{
			[pg](const Vertex& v) { return encodeChannels((*pg)[v].channels); },
			[pg](const Vertex& v, const std::string& s) {
				(*pg)[v].channels = decodeChannels(s);
			}});
	dp.property(
		"channel_names",
		AttrMap<Vertex, std::string, std::string>{
			[pg](const Vertex& v) { return encodeNames((*pg)[v].channel_names); },
			[pg](const Vertex& v, const std::string& s) {
				(*pg)[v].channel_names = decodeNames(s);
			}});

	auto edgeDouble = [&](const char* name, double PlaceEdge::*f) {
		dp.property(
			name, AttrMap<Edge, double, Precise>{
					  [pg, f](const Edge& e) { return Precise{(*pg)[e].*f}; },
					  [pg, f](const Edge& e, const double& d) { (*pg)[e].*f = d; }});
	};
	edgeDouble("bearing", &PlaceEdge::bearing);
	edgeDouble("length", &PlaceEdge::length);
	edgeDouble("heading_change", &PlaceEdge::heading_change);
	edgeDouble("first_traversed", &PlaceEdge::first_traversed);
	edgeDouble("last_traversed", &PlaceEdge::last_traversed);
	// GraphML has no unsigned type: "long" on the wire.
	dp.property(
		"count", AttrMap<Edge, long, long>{
					 [pg](const Edge& e) { return static_cast<long>((*pg)[e].count); },
					 [pg](const Edge& e, const long& c) {
						 if (c < 0)
							 throw std::runtime_error(
								 "negative edge count " + std::to_string(c));
						 (*pg)[e].count = static_cast<std::size_t>(c);
					 }});
	return dp;
}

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

std::string placeName(std::size_t id) { return "place " + std::to_string(id); }

/** The same link seen from its other end. */
PlaceEdge reversed(PlaceEdge pe)
{
	pe.bearing = wrapAngle(pe.bearing + M_PI);
	pe.heading_change = wrapAngle(-pe.heading_change);
	return pe;
}

}  // namespace

// ------------------------------------------------------------ equality

bool PlaceNode::operator==(const PlaceNode& o) const
{
	return id == o.id && channels == o.channels && channel_names == o.channel_names &&
		   count == o.count && prior == o.prior && x == o.x && y == o.y &&
		   theta == o.theta && first_seen == o.first_seen && last_seen == o.last_seen;
}

bool PlaceEdge::operator==(const PlaceEdge& o) const
{
	return bearing == o.bearing && length == o.length &&
		   heading_change == o.heading_change && count == o.count &&
		   first_traversed == o.first_traversed && last_traversed == o.last_traversed;
}

bool TopologicalMap::operator==(const TopologicalMap& o) const
{
	if (numPlaces() != o.numPlaces() || numEdges() != o.numEdges()) return false;
	for (std::size_t i = 0; i < numPlaces(); ++i)
		if (graph_[i] != o.graph_[i]) return false;
	const auto a = edges(), b = o.edges();
	for (std::size_t i = 0; i < a.size(); ++i)
		if (a[i].source != b[i].source || a[i].target != b[i].target ||
			a[i].edge != b[i].edge)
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
			"place has " + std::to_string(node.channel_names.size()) +
			" channel names for " + std::to_string(node.channels.size()) + " channels");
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
	for (auto [it, end] = boost::out_edges(id, graph_); it != end; ++it)
		refreshGeometry(*it);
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

// ------------------------------------------------------------ queries

std::size_t TopologicalMap::numPlaces() const { return boost::num_vertices(graph_); }
std::size_t TopologicalMap::numEdges() const { return boost::num_edges(graph_); }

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
	for (auto [it, end] = boost::adjacent_vertices(id, graph_); it != end; ++it)
		out.push_back(*it);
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
			r.message = "no route from " + placeName(from) + " to " + placeName(to) +
						": " + placeName(id) + " does not exist (the map has " +
						std::to_string(numPlaces()) + " places)";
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
	catch (const std::exception& e)  // e.g. boost::negative_edge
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

// ------------------------------------------------------------ GraphML

void TopologicalMap::writeGraphML(std::ostream& out) const
{
	std::string format = kFormat;
	// write_graphml only reads through the maps; makeProperties wants a
	// mutable graph because the same maps serve the reader.
	auto dp = makeProperties(const_cast<TopologyGraph&>(graph_), format);
	boost::write_graphml(out, graph_, dp, /*ordered_vertices=*/true);
}

TopologicalMap TopologicalMap::readGraphML(std::istream& in)
{
	TopologicalMap m;
	std::string format;
	try
	{
		auto dp = makeProperties(m.graph_, format);
		boost::read_graphml(in, m.graph_, dp);
	}
	catch (const std::exception& e)
	{
		throw std::runtime_error(oneLine(std::string("readGraphML: ") + e.what()));
	}
	auto fail = [](const std::string& what) {
		throw std::runtime_error(oneLine("readGraphML: " + what));
	};
	if (!format.empty() && format != kFormat)
		fail(
			"unknown mrpt_gbaram_format \"" + format + "\" (this build reads \"" +
			kFormat + "\")");

	for (std::size_t i = 0; i < m.numPlaces(); ++i)
	{
		auto& p = m.graph_[i];
		p.id = i;  // the reader default-constructs nodes
		try
		{
			validatePlace(p);
		}
		catch (const std::invalid_argument& e)
		{
			fail(placeName(i) + ": " + e.what());
		}
		if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.theta))
			fail(placeName(i) + ": non-finite pose");
	}
	// Edges from other tools may run high id -> low id: store them the
	// canonical way (low -> high), in the same order, geometry seen from the
	// low id.
	const auto links = m.edges();
	if (std::any_of(links.begin(), links.end(), [](const PlaceLink& l) {
			return l.source > l.target;
		}))
	{
		TopologyGraph g;
		for (std::size_t i = 0; i < m.numPlaces(); ++i) boost::add_vertex(m.graph_[i], g);
		for (const auto& l : links)
			boost::add_edge(
				std::min(l.source, l.target), std::max(l.source, l.target),
				l.source > l.target ? reversed(l.edge) : l.edge, g);
		m.graph_ = std::move(g);
	}
	std::set<std::pair<std::size_t, std::size_t>> seen;
	for (const auto& l : m.edges())
	{
		const std::string name =
			"edge " + std::to_string(l.source) + "-" + std::to_string(l.target);
		if (l.source == l.target) fail(name + ": self loop");
		if (!seen.insert(std::minmax(l.source, l.target)).second)
			fail(name + ": more than one edge joins these places");
		if (!std::isfinite(l.edge.length) || l.edge.length < 0)
			fail(name + ": length must be finite and >= 0");
	}
	return m;
}

// ------------------------------------------------------------ DOT

void TopologicalMap::writeDot(std::ostream& out) const
{
	auto fmt = [](const char* f, double v) {
		char buf[64];
		std::snprintf(buf, sizeof(buf), f, v);
		return std::string(buf);
	};
	const TopologyGraph& g = graph_;
	boost::write_graphviz(
		out, g,
		[&](std::ostream& o, Vertex v) {
			o << "[label=\"" << v << " (" << fmt("%g", g[v].count) << ")\", pos=\""
			  << fmt("%.3f", g[v].x) << "," << fmt("%.3f", g[v].y) << "!\"]";
		},
		[&](std::ostream& o, Edge e) {
			o << "[label=\"" << fmt("%.2f", g[e].length) << " m x" << g[e].count << "\"]";
		},
		[](std::ostream& o) { o << "node [shape=circle];\n"; });
}

}  // namespace mrpt_gbaram
