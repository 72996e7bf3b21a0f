/* mrpt_gbaram — GraphML and DOT for the topological map. See
 * TopologyIO.h. */
#include "topology/TopologyDetail.h"
#include <mrpt_gbaram/topology/TopologyIO.h>

#include <boost/graph/graphml.hpp>
#include <boost/graph/graphviz.hpp>
#include <boost/property_map/dynamic_property_map.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <istream>
#include <ostream>
#include <set>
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
		throw std::runtime_error(std::string("bad number \"") + tok + "\" in " + what);
	return v;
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
			throw std::runtime_error("bad channel \"" + c + "\" (expected \"means;variances\")");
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

/** Node keys of makeProperties(). */
void addNodeProperties(boost::dynamic_properties& dp, TopologyGraph* pg)
{
	auto nodeDouble = [&](const char* name, double PlaceNode::*f) {
		dp.property(
			name,
			AttrMap<Vertex, double, Precise>{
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
}

/** Edge keys of makeProperties(). */
void addEdgeProperties(boost::dynamic_properties& dp, TopologyGraph* pg)
{
	auto edgeDouble = [&](const char* name, double PlaceEdge::*f) {
		dp.property(
			name,
			AttrMap<Edge, double, Precise>{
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
		"count",
		AttrMap<Edge, long, long>{
			[pg](const Edge& e) { return static_cast<long>((*pg)[e].count); },
			[pg](const Edge& e, const long& c) {
		if (c < 0) throw std::runtime_error("negative edge count " + std::to_string(c));
		(*pg)[e].count = static_cast<std::size_t>(c);
			}});
	// "traversal" (the robot moved between the places) or "loop" (a loop
	// closure joined them); files without the key are all traversals.
	dp.property(
		"kind",
		AttrMap<Edge, std::string, std::string>{
			[pg](const Edge& e) { return std::string((*pg)[e].loop ? "loop" : "traversal"); },
			[pg](const Edge& e, const std::string& k) {
		if (k != "loop" && k != "traversal")
			throw std::runtime_error("unknown edge kind \"" + k + "\" (traversal or loop)");
		(*pg)[e].loop = k == "loop";
			}});
}

/** The one list of GraphML keys, used by both the writer and the reader so
 * that they cannot drift apart. The maps keep pointers to `g` and `format`. */
boost::dynamic_properties makeProperties(TopologyGraph& g, std::string& format)
{
	// Unknown keys (e.g. yEd's layout data) are ignored when reading.
	boost::dynamic_properties dp(boost::ignore_other_properties);
	dp.property(
		"mrpt_gbaram_format",
		AttrMap<TopologyGraph*, std::string, std::string>{
			[&format](TopologyGraph* const&) { return format; },
			[&format](TopologyGraph* const&, const std::string& v) { format = v; }});
	addNodeProperties(dp, &g);
	addEdgeProperties(dp, &g);
	return dp;
}

[[noreturn]] void fail(const std::string& what)
{
	throw std::runtime_error(oneLine("readGraphML: " + what));
}

/** The places of a map just read: ids set, each valid, finite poses. */
void checkPlaces(TopologyGraph& g)
{
	for (std::size_t i = 0; i < boost::num_vertices(g); ++i)
	{
		auto& p = g[i];
		p.id = i;  // the reader default-constructs nodes
		try
		{
			TopologicalMap::validatePlace(p);
		}
		catch (const std::invalid_argument& e)
		{
			fail(placeName(i) + ": " + e.what());
		}
		if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.theta))
			fail(placeName(i) + ": non-finite pose");
	}
}

/** Edges from other tools may run high id -> low id: store them the
 * canonical way (low -> high), in the same order, geometry seen from the
 * low id. */
void canonicalizeEdges(TopologyGraph& graph)
{
	std::vector<PlaceLink> links;
	for (auto [it, end] = boost::edges(graph); it != end; ++it)
		links.push_back({boost::source(*it, graph), boost::target(*it, graph), graph[*it]});
	if (std::none_of(
			links.begin(), links.end(), [](const PlaceLink& l) { return l.source > l.target; }))
		return;
	TopologyGraph g;
	for (std::size_t i = 0; i < boost::num_vertices(graph); ++i) boost::add_vertex(graph[i], g);
	for (const auto& l : links)
		boost::add_edge(
			std::min(l.source, l.target), std::max(l.source, l.target),
			l.source > l.target ? reversed(l.edge) : l.edge, g);
	graph = std::move(g);
}

/** No self loops, no parallel edges, finite lengths >= 0. */
void checkEdges(const TopologicalMap& m)
{
	std::set<std::pair<std::size_t, std::size_t>> seen;
	for (const auto& l : m.edges())
	{
		const std::string name = "edge " + std::to_string(l.source) + "-" +
			std::to_string(l.target);
		if (l.source == l.target) fail(name + ": self loop");
		if (!seen.insert(std::minmax(l.source, l.target)).second)
			fail(name + ": more than one edge joins these places");
		if (!std::isfinite(l.edge.length) || l.edge.length < 0)
			fail(name + ": length must be finite and >= 0");
	}
}
}  // namespace

// ------------------------------------------------------------ GraphML

void writeGraphML(const TopologicalMap& map, std::ostream& out)
{
	std::string format = kFormat;
	// write_graphml only reads through the maps; makeProperties wants a
	// mutable graph because the same maps serve the reader.
	auto dp = makeProperties(const_cast<TopologyGraph&>(map.graph()), format);
	boost::write_graphml(out, map.graph(), dp, /*ordered_vertices=*/true);
}

TopologicalMap readGraphML(std::istream& in)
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
	if (!format.empty() && format != kFormat)
		fail(
			"unknown mrpt_gbaram_format \"" + format + "\" (this build reads \"" + kFormat + "\")");
	checkPlaces(m.graph_);
	canonicalizeEdges(m.graph_);
	checkEdges(m);
	return m;
}

// ------------------------------------------------------------ DOT

void writeDot(const TopologicalMap& map, std::ostream& out)
{
	auto fmt = [](const char* f, double v) {
		char buf[64];
		std::snprintf(buf, sizeof(buf), f, v);
		return std::string(buf);
	};
	const TopologyGraph& g = map.graph();
	boost::write_graphviz(
		out, g,
		[&](std::ostream& o, Vertex v) {
		o << "[label=\"" << v << " (" << fmt("%g", g[v].count) << ")\", pos=\""
		  << fmt("%.2f", g[v].x * kDotPointsPerMetre) << ","
		  << fmt("%.2f", g[v].y * kDotPointsPerMetre) << "!\"]";
		},
		[&](std::ostream& o, Edge e) {
		o << "[label=\"" << fmt("%.2f", g[e].length) << " m x" << g[e].count << "\""
		  << (g[e].loop ? ", style=dashed" : "") << "]";
	},
		[](std::ostream& o) {
		o << "// pos in points, " << kDotPointsPerMetre
		  << " points per metre (1 m = 1 inch): draw with `neato -n`\n"
		  << "node [shape=circle, fontsize=8, margin=0];\nedge [fontsize=6];\n";
		});
}

// ------------------------------------------- TopologicalMap's members

void TopologicalMap::writeGraphML(std::ostream& out) const
{
	mrpt_gbaram::writeGraphML(*this, out);
}

TopologicalMap TopologicalMap::readGraphML(std::istream& in)
{
	return mrpt_gbaram::readGraphML(in);
}

void TopologicalMap::writeDot(std::ostream& out) const
{
	mrpt_gbaram::writeDot(*this, out);
}

}  // namespace mrpt_gbaram
