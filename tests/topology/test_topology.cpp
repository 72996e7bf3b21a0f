/* TopologicalMap: places and edges, GraphML/DOT, A* (mrpt_gbaram). */
#include <gtest/gtest.h>
#include <mrpt_gbaram/topology/TopologicalMap.h>

#include <boost/graph/dijkstra_shortest_paths.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>
#include <string>

using namespace mrpt_gbaram;

namespace
{
PlaceNode at(double x, double y, double theta = 0)
{
	PlaceNode n;
	n.x = x;
	n.y = y;
	n.theta = theta;
	return n;
}

std::string graphml(const TopologicalMap& m)
{
	std::ostringstream os;
	m.writeGraphML(os);
	return os.str();
}

TopologicalMap fromGraphml(const std::string& s)
{
	std::istringstream is(s);
	return TopologicalMap::readGraphML(is);
}

/** Bitwise equality: tells 0.1 from 0.1 + 1 ulp, and -0.0 from 0.0. */
bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/** A map with awkward doubles everywhere and two named channels. */
TopologicalMap richMap()
{
	TopologicalMap m;
	std::mt19937 rng(7);
	std::uniform_real_distribution<double> u(-50, 50);
	for (int i = 0; i < 6; ++i)
	{
		PlaceNode n = at(u(rng) / 3.0, u(rng) / 7.0, u(rng) / 17.0);
		n.count = 1 + i / 3.0;
		n.prior = 1.0 / (i + 3);
		n.first_seen = 1136073600.123456789 + i * 0.1;
		n.last_seen = n.first_seen + 1e-9 * i;
		n.channel_names = {"pose", "scan"};
		n.channels.push_back({{n.x, n.y, n.theta}, {0.1 + 0.2, 1e-300, 1.0 / 3}});
		ChannelGaussian scan;
		for (int k = 0; k < 5; ++k)
		{
			scan.mean.push_back(u(rng) * 1e-5);
			scan.var.push_back(std::exp(u(rng) / 5));
		}
		n.channels.push_back(scan);
		m.addPlace(n);
	}
	PlaceNode neg = at(-0.0, 2.5e-17, -M_PI);  // no channels, no names
	m.addPlace(neg);
	m.linkOrTraverse(0, 1, 10.5);
	m.linkOrTraverse(1, 2, 11.25);
	m.linkOrTraverse(2, 0, 12.0);
	m.linkOrTraverse(1, 0, 13.0 / 3);
	m.linkOrTraverse(3, 4, 14);
	m.linkOrTraverse(4, 6, 15);
	return m;
}

/** The ids in a DOT edge line: "a--b ..." */
bool dotHasEdge(const std::string& dot, std::size_t a, std::size_t b)
{
	return dot.find(std::to_string(a) + "--" + std::to_string(b) + " ") != std::string::npos;
}
}  // namespace

// ------------------------------------------------------------ building

TEST(TopologicalMap, AddPlaceGivesSequentialIds)
{
	TopologicalMap m;
	EXPECT_EQ(m.numPlaces(), 0u);
	PlaceNode n = at(1, 2);
	n.id = 42;  // ignored
	EXPECT_EQ(m.addPlace(n), 0u);
	EXPECT_EQ(m.addPlace(at(3, 4)), 1u);
	EXPECT_EQ(m.numPlaces(), 2u);
	EXPECT_EQ(m.place(0).id, 0u);
	EXPECT_EQ(m.place(1).id, 1u);
	EXPECT_EQ(m.place(1).x, 3);
	EXPECT_THROW(m.place(2), std::out_of_range);
}

TEST(TopologicalMap, RepeatedLinksCountTraversalsBothWays)
{
	TopologicalMap m;
	m.addPlace(at(0, 0));
	m.addPlace(at(1, 0));
	m.addPlace(at(2, 0));
	m.linkOrTraverse(0, 1, 5.0);
	ASSERT_EQ(m.numEdges(), 1u);
	EXPECT_EQ(m.edgeBetween(0, 1)->count, 1u);
	m.linkOrTraverse(0, 1, 6.0);
	m.linkOrTraverse(1, 0, 7.0);  // the other way: same edge
	EXPECT_EQ(m.numEdges(), 1u);
	const auto e = m.edgeBetween(1, 0);
	ASSERT_TRUE(e);
	EXPECT_EQ(e->count, 3u);
	EXPECT_EQ(e->first_traversed, 5.0);
	EXPECT_EQ(e->last_traversed, 7.0);
	m.linkOrTraverse(1, 0, 1.0);  // out of order: last_traversed keeps the latest
	EXPECT_EQ(m.edgeBetween(0, 1)->last_traversed, 7.0);

	m.linkOrTraverse(2, 2, 8.0);  // not a traversal
	EXPECT_EQ(m.numEdges(), 1u);
	m.linkOrTraverse(1, 2, 9.0);
	EXPECT_EQ(m.numEdges(), 2u);
	EXPECT_FALSE(m.edgeBetween(0, 2));
	EXPECT_EQ(m.neighbours(1).size(), 2u);
	EXPECT_THROW(m.linkOrTraverse(0, 3, 1.0), std::out_of_range);

	const auto links = m.edges();
	ASSERT_EQ(links.size(), 2u);
	EXPECT_EQ(links[0].source, 0u);
	EXPECT_EQ(links[0].target, 1u);
	EXPECT_EQ(links[0].edge.count, 4u);
	EXPECT_EQ(links[1].source, 1u);
	EXPECT_EQ(links[1].target, 2u);
}

TEST(TopologicalMap, EdgeGeometryOfHandPlacedNodes)
{
	TopologicalMap m;
	m.addPlace(at(0, 0, 0));  // A
	m.addPlace(at(3, 4, M_PI / 2));  // B
	m.linkOrTraverse(0, 1, 0);
	const auto ab = m.edgeBetween(0, 1);
	ASSERT_TRUE(ab);
	EXPECT_NEAR(ab->length, 5.0, 1e-12);
	EXPECT_NEAR(ab->bearing, std::atan2(4.0, 3.0), 1e-12);
	EXPECT_NEAR(ab->heading_change, M_PI / 2, 1e-12);
	// Seen from B: the opposite direction and the opposite turn.
	const auto ba = m.edgeBetween(1, 0);
	ASSERT_TRUE(ba);
	EXPECT_NEAR(ba->length, 5.0, 1e-12);
	EXPECT_NEAR(ba->bearing, std::atan2(-4.0, -3.0), 1e-12);
	EXPECT_NEAR(ba->heading_change, -M_PI / 2, 1e-12);
	EXPECT_EQ(ba->count, ab->count);
}

TEST(TopologicalMap, HeadingChangeIsWrapped)
{
	TopologicalMap m;
	m.addPlace(at(0, 0, 3.0));
	m.addPlace(at(0, -2, -3.0));
	m.linkOrTraverse(0, 1, 0);
	const auto e = m.edgeBetween(0, 1);
	// -3 - 3 = -6 rad is a left turn of 2 pi - 6 rad.
	EXPECT_NEAR(e->heading_change, 2 * M_PI - 6.0, 1e-12);
	EXPECT_NEAR(e->bearing, -M_PI / 2, 1e-12);
	EXPECT_NEAR(m.edgeBetween(1, 0)->bearing, M_PI / 2, 1e-12);
}

TEST(TopologicalMap, HalfTurnIsPlusPiBothWays)
{
	// (-pi, pi]: a half turn is +pi whichever way the edge is looked at.
	TopologicalMap m;
	m.addPlace(at(0, 0, 0));
	m.addPlace(at(0, 1, M_PI));
	m.linkOrTraverse(1, 0, 0);
	EXPECT_DOUBLE_EQ(m.edgeBetween(0, 1)->heading_change, M_PI);
	EXPECT_DOUBLE_EQ(m.edgeBetween(1, 0)->heading_change, M_PI);
	EXPECT_DOUBLE_EQ(m.edgeBetween(0, 1)->bearing, M_PI / 2);
	EXPECT_DOUBLE_EQ(m.edgeBetween(1, 0)->bearing, -M_PI / 2);
}

TEST(TopologicalMap, UpdatePlaceRefreshesItsEdges)
{
	TopologicalMap m;
	m.addPlace(at(0, 0));
	m.addPlace(at(1, 0));
	m.addPlace(at(0, 1));
	m.linkOrTraverse(0, 1, 0);
	m.linkOrTraverse(2, 0, 0);
	PlaceNode moved = at(6, 8, 1.0);
	moved.count = 3;
	m.updatePlace(0, moved);
	EXPECT_EQ(m.place(0).id, 0u);
	EXPECT_EQ(m.place(0).count, 3);
	EXPECT_NEAR(m.edgeBetween(0, 1)->length, std::hypot(5.0, 8.0), 1e-12);
	EXPECT_NEAR(m.edgeBetween(0, 2)->length, std::hypot(6.0, 7.0), 1e-12);
	EXPECT_NEAR(m.edgeBetween(0, 1)->heading_change, -1.0, 1e-12);
	EXPECT_THROW(m.updatePlace(3, moved), std::out_of_range);
}

TEST(TopologicalMap, MalformedPlacesAreRejected)
{
	TopologicalMap m;
	PlaceNode n = at(0, 0);
	n.channels.push_back({{1, 2}, {1}});
	EXPECT_THROW(m.addPlace(n), std::invalid_argument);
	n.channels[0].var.push_back(1);
	n.channel_names = {"a", "b"};  // two names, one channel
	EXPECT_THROW(m.addPlace(n), std::invalid_argument);
	n.channel_names = {"has space"};
	EXPECT_THROW(m.addPlace(n), std::invalid_argument);
	n.channel_names = {""};
	EXPECT_THROW(m.addPlace(n), std::invalid_argument);
	n.channel_names = {"pose"};
	EXPECT_NO_THROW(m.addPlace(n));
	EXPECT_EQ(m.numPlaces(), 1u);
}

TEST(TopologicalMap, NearestPlace)
{
	TopologicalMap m;
	EXPECT_FALSE(m.nearestPlace(0, 0));
	m.addPlace(at(0, 0));
	m.addPlace(at(10, 0));
	m.addPlace(at(10, 10));
	m.addPlace(at(0, 0));  // same spot as 0: ties go to the lowest id
	EXPECT_EQ(m.nearestPlace(1, 1), 0u);
	EXPECT_EQ(m.nearestPlace(9, 2), 1u);
	EXPECT_EQ(m.nearestPlace(100, 100), 2u);
	EXPECT_EQ(m.nearestPlace(-3, 0.1), 0u);
}

// ------------------------------------------------------------ GraphML

TEST(TopologyGraphML, RoundTripIsByteIdentical)
{
	const auto m = richMap();
	const std::string first = graphml(m);
	const std::string second = graphml(fromGraphml(first));
	EXPECT_EQ(first, second);
	// Full precision is on the wire (default ostream precision would give 0.3).
	EXPECT_NE(first.find("0.30000000000000004"), std::string::npos);
}

TEST(TopologyGraphML, ReadBackEqualsOriginal)
{
	const auto m = richMap();
	const auto r = fromGraphml(graphml(m));
	ASSERT_EQ(r.numPlaces(), m.numPlaces());
	ASSERT_EQ(r.numEdges(), m.numEdges());
	EXPECT_TRUE(r == m);
	for (std::size_t i = 0; i < m.numPlaces(); ++i)
	{
		const auto &a = m.place(i), &b = r.place(i);
		EXPECT_EQ(b.id, i);
		EXPECT_TRUE(sameBits(a.x, b.x)) << i;
		EXPECT_TRUE(sameBits(a.y, b.y)) << i;
		EXPECT_TRUE(sameBits(a.theta, b.theta)) << i;
		EXPECT_TRUE(sameBits(a.count, b.count)) << i;
		EXPECT_TRUE(sameBits(a.prior, b.prior)) << i;
		EXPECT_TRUE(sameBits(a.first_seen, b.first_seen)) << i;
		EXPECT_TRUE(sameBits(a.last_seen, b.last_seen)) << i;
		EXPECT_EQ(a.channel_names, b.channel_names) << i;
		ASSERT_EQ(a.channels.size(), b.channels.size()) << i;
		for (std::size_t k = 0; k < a.channels.size(); ++k)
		{
			ASSERT_EQ(a.channels[k].mean.size(), b.channels[k].mean.size());
			ASSERT_EQ(a.channels[k].var.size(), b.channels[k].var.size());
			for (std::size_t d = 0; d < a.channels[k].mean.size(); ++d)
			{
				EXPECT_TRUE(sameBits(a.channels[k].mean[d], b.channels[k].mean[d]));
				EXPECT_TRUE(sameBits(a.channels[k].var[d], b.channels[k].var[d]));
			}
		}
	}
	EXPECT_TRUE(sameBits(r.place(6).x, -0.0));
	const auto ea = m.edges(), eb = r.edges();
	for (std::size_t i = 0; i < ea.size(); ++i)
	{
		EXPECT_EQ(ea[i].source, eb[i].source);
		EXPECT_EQ(ea[i].target, eb[i].target);
		EXPECT_TRUE(sameBits(ea[i].edge.bearing, eb[i].edge.bearing));
		EXPECT_TRUE(sameBits(ea[i].edge.length, eb[i].edge.length));
		EXPECT_TRUE(sameBits(ea[i].edge.heading_change, eb[i].edge.heading_change));
		EXPECT_TRUE(sameBits(ea[i].edge.first_traversed, eb[i].edge.first_traversed));
		EXPECT_TRUE(sameBits(ea[i].edge.last_traversed, eb[i].edge.last_traversed));
		EXPECT_EQ(ea[i].edge.count, eb[i].edge.count);
	}
	EXPECT_EQ(r.edgeBetween(0, 1)->count, 2u);
}

TEST(TopologyGraphML, AttributeNamesAndTypes)
{
	const std::string s = graphml(richMap());
	for (const char* name : {"x", "y", "theta", "count", "prior", "first_seen", "last_seen"})
		EXPECT_NE(
			s.find(std::string("for=\"node\" attr.name=\"") + name + "\" attr.type=\"double\""),
			std::string::npos)
			<< name;
	for (const char* name : {"channels", "channel_names"})
		EXPECT_NE(
			s.find(std::string("for=\"node\" attr.name=\"") + name + "\" attr.type=\"string\""),
			std::string::npos)
			<< name;
	for (const char* name :
		 {"bearing", "length", "heading_change", "first_traversed", "last_traversed"})
		EXPECT_NE(
			s.find(std::string("for=\"edge\" attr.name=\"") + name + "\" attr.type=\"double\""),
			std::string::npos)
			<< name;
	EXPECT_NE(s.find("for=\"edge\" attr.name=\"count\" attr.type=\"long\""), std::string::npos);
	EXPECT_NE(s.find("edgedefault=\"undirected\""), std::string::npos);
	EXPECT_NE(s.find(">pose scan<"), std::string::npos);
}

TEST(TopologyGraphML, EmptyMapRoundTrips)
{
	TopologicalMap m;
	const std::string s = graphml(m);
	const auto r = fromGraphml(s);
	EXPECT_EQ(r.numPlaces(), 0u);
	EXPECT_EQ(graphml(r), s);
}

TEST(TopologyGraphML, ForeignFileWithUnknownKeysIsRead)
{
	// As NetworkX or yEd might write it: no format key, extra attributes,
	// arbitrary node ids, missing attributes keep their defaults.
	const std::string s = R"(<?xml version="1.0" encoding="UTF-8"?>
<graphml xmlns="http://graphml.graphdrawing.org/xmlns">
  <key id="d0" for="node" attr.name="x" attr.type="double"/>
  <key id="d1" for="node" attr.name="color" attr.type="string"/>
  <key id="d2" for="edge" attr.name="length" attr.type="double"/>
  <key id="d3" for="edge" attr.name="bearing" attr.type="double"/>
  <graph id="G" edgedefault="undirected">
    <node id="a"><data key="d0">1.5</data><data key="d1">red</data></node>
    <node id="b"><data key="d0">-2</data></node>
    <node id="c"/>
    <edge source="a" target="b"><data key="d2">3.5</data></edge>
    <edge source="c" target="a"><data key="d3">0.5</data><data key="d2">1</data></edge>
  </graph>
</graphml>
)";
	const auto m = fromGraphml(s);
	ASSERT_EQ(m.numPlaces(), 3u);
	EXPECT_EQ(m.place(0).x, 1.5);
	EXPECT_EQ(m.place(1).x, -2);
	EXPECT_EQ(m.place(1).id, 1u);
	EXPECT_EQ(m.place(1).count, 1);
	ASSERT_EQ(m.numEdges(), 2u);
	EXPECT_EQ(m.edgeBetween(0, 1)->length, 3.5);
	// c -> a was written high id -> low id: stored as a -> c, bearing turned.
	const auto links = m.edges();
	EXPECT_EQ(links[1].source, 0u);
	EXPECT_EQ(links[1].target, 2u);
	EXPECT_NEAR(links[1].edge.bearing, 0.5 - M_PI, 1e-12);
	EXPECT_NEAR(m.edgeBetween(2, 0)->bearing, 0.5, 1e-12);
	EXPECT_EQ(links[1].edge.length, 1);
}

TEST(TopologyGraphML, MalformedInputThrowsOneLineMessage)
{
	const std::string good = graphml(richMap());
	auto replaced = [&](const std::string& from, const std::string& to) {
		std::string s = good;
		const auto p = s.find(from);
		EXPECT_NE(p, std::string::npos) << from;
		if (p != std::string::npos) s.replace(p, from.size(), to);
		return s;
	};
	const auto k = [&](const char* forWhat, const char* name) {
		// The key id of an attribute, e.g. "key12".
		const std::string tag =
			std::string("for=\"") + forWhat + "\" attr.name=\"" + name + "\"";
		const auto p = good.find(tag);
		const auto q = good.rfind("id=\"", p) + 4;
		return good.substr(q, good.find('"', q) - q);
	};
	const std::string lengthKey = k("edge", "length");
	const std::string xKey = k("node", "x");
	const std::string chKey = k("node", "channels");

	const std::vector<std::pair<std::string, std::string>> cases = {
		{"not XML", "this is not <graphml"},
		{"truncated", good.substr(0, good.size() / 2)},
		{"bad number", replaced("<data key=\"" + xKey + "\">", "<data key=\"" + xKey + "\">abc")},
		{"bad channel", replaced("<data key=\"" + chKey + "\">", "<data key=\"" + chKey + "\">1 2|")},
		{"bad channel number",
		 replaced("<data key=\"" + chKey + "\">", "<data key=\"" + chKey + "\">x1")},
		{"negative length",
		 replaced("<data key=\"" + lengthKey + "\">", "<data key=\"" + lengthKey + "\">-")},
		{"self loop", replaced("source=\"n0\" target=\"n1\"", "source=\"n1\" target=\"n1\"")},
		{"parallel edge", replaced("source=\"n1\" target=\"n2\"", "source=\"n1\" target=\"n0\"")},
		{"format", replaced(">topology-1<", ">topology-99<")},
	};
	for (const auto& [what, text] : cases)
	{
		try
		{
			fromGraphml(text);
			ADD_FAILURE() << what << ": no exception";
		}
		catch (const std::runtime_error& e)
		{
			const std::string msg = e.what();
			EXPECT_EQ(msg.rfind("readGraphML: ", 0), 0u) << what << ": " << msg;
			EXPECT_GT(msg.size(), std::strlen("readGraphML: ")) << what;
			EXPECT_EQ(msg.find('\n'), std::string::npos) << what << ": " << msg;
		}
		catch (...)
		{
			ADD_FAILURE() << what << ": not a std::runtime_error";
		}
	}
}

// ------------------------------------------------------------ DOT

TEST(TopologyDot, ContainsEveryNodeAndEdge)
{
	auto m = richMap();
	PlaceNode p = at(3, -4.5);
	p.count = 7;
	const auto id = m.addPlace(p);
	std::ostringstream os;
	m.writeDot(os);
	const std::string dot = os.str();
	EXPECT_EQ(dot.rfind("graph G {", 0), 0u) << dot;
	for (std::size_t i = 0; i < m.numPlaces(); ++i)
		EXPECT_NE(dot.find("\n" + std::to_string(i) + "[label=\"" + std::to_string(i) + " ("),
				  std::string::npos)
			<< i << "\n"
			<< dot;
	EXPECT_NE(
		dot.find(std::to_string(id) + "[label=\"" + std::to_string(id) +
				 " (7)\", pos=\"3.000,-4.500!\"]"),
		std::string::npos)
		<< dot;
	for (const auto& l : m.edges()) EXPECT_TRUE(dotHasEdge(dot, l.source, l.target)) << dot;
	EXPECT_NE(dot.find(" m x2\""), std::string::npos) << dot;  // edge 0-1, traversed twice
}

// ------------------------------------------------------------ A*

namespace
{
/** Square A B C D with the diagonal A-C, a dead end E off B, and a separate
 * component F-G:
 *
 *     D(0,2) ------------ C(4,3)
 *      |           /       |
 *      |      /            |
 *     A(0,0) ------------ B(4,0) -- E(6,0)        F(10,10) -- G(11,10)
 */
enum : std::size_t
{
	A,
	B,
	C,
	D,
	E,
	F,
	G
};
TopologicalMap squareMap()
{
	TopologicalMap m;
	for (auto [x, y] : std::vector<std::pair<double, double>>{
			 {0, 0}, {4, 0}, {4, 3}, {0, 2}, {6, 0}, {10, 10}, {11, 10}})
		m.addPlace(at(x, y));
	m.linkOrTraverse(A, B, 0);
	m.linkOrTraverse(B, C, 0);
	m.linkOrTraverse(C, D, 0);
	m.linkOrTraverse(D, A, 0);
	m.linkOrTraverse(A, C, 0);
	m.linkOrTraverse(B, E, 0);
	m.linkOrTraverse(F, G, 0);
	return m;
}

void expectConnectedPath(const TopologicalMap& m, const PlanResult& r)
{
	double sum = 0;
	for (std::size_t i = 1; i < r.places.size(); ++i)
	{
		const auto e = m.edgeBetween(r.places[i - 1], r.places[i]);
		ASSERT_TRUE(e) << r.places[i - 1] << " and " << r.places[i] << " are not joined";
		sum += e->length;
	}
	EXPECT_NEAR(sum, r.length, 1e-9);
}
}  // namespace

TEST(TopologyAStar, HandMadeGraph)
{
	const auto m = squareMap();

	auto r = m.shortestPath(A, C);  // the diagonal (5) beats both sides (7)
	ASSERT_TRUE(r.found) << r.message;
	EXPECT_EQ(r.places, (std::vector<std::size_t>{A, C}));
	EXPECT_NEAR(r.length, 5.0, 1e-12);
	EXPECT_TRUE(r.message.empty());

	// E-B-A-D = 2 + 4 + 2 = 8; E-B-C-D = 2 + 3 + sqrt(17) = 9.12.
	r = m.shortestPath(E, D);
	ASSERT_TRUE(r.found) << r.message;
	EXPECT_EQ(r.places, (std::vector<std::size_t>{E, B, A, D}));
	EXPECT_NEAR(r.length, 8.0, 1e-12);
	expectConnectedPath(m, r);

	r = m.shortestPath(D, E);  // undirected: the same route backwards
	ASSERT_TRUE(r.found) << r.message;
	EXPECT_EQ(r.places, (std::vector<std::size_t>{D, A, B, E}));
	EXPECT_NEAR(r.length, 8.0, 1e-12);

	// D-C-B = sqrt(17) + 3 = 7.12 beats D-A-B = 2 + 4 = 6? No: 6 wins.
	r = m.shortestPath(D, B);
	ASSERT_TRUE(r.found);
	EXPECT_EQ(r.places, (std::vector<std::size_t>{D, A, B}));
	EXPECT_NEAR(r.length, 6.0, 1e-12);

	r = m.shortestPath(C, C);
	ASSERT_TRUE(r.found);
	EXPECT_EQ(r.places, (std::vector<std::size_t>{C}));
	EXPECT_EQ(r.length, 0.0);
}

TEST(TopologyAStar, UnreachableAndBadIdsGiveMessages)
{
	const auto m = squareMap();
	auto r = m.shortestPath(A, F);
	EXPECT_FALSE(r.found);
	EXPECT_TRUE(r.places.empty());
	EXPECT_NE(r.message.find("place 0"), std::string::npos) << r.message;
	EXPECT_NE(r.message.find("place 5"), std::string::npos) << r.message;
	EXPECT_NE(r.message.find("not connected"), std::string::npos) << r.message;

	r = m.shortestPath(G, E);
	EXPECT_FALSE(r.found);
	EXPECT_NE(r.message.find("place 6"), std::string::npos) << r.message;
	EXPECT_NE(r.message.find("place 4"), std::string::npos) << r.message;

	r = m.shortestPath(A, 99);
	EXPECT_FALSE(r.found);
	EXPECT_NE(r.message.find("place 99 does not exist"), std::string::npos) << r.message;
	r = m.shortestPath(1234, A);
	EXPECT_FALSE(r.found);
	EXPECT_NE(r.message.find("place 1234 does not exist"), std::string::npos) << r.message;

	r = TopologicalMap{}.shortestPath(0, 0);
	EXPECT_FALSE(r.found);
	EXPECT_FALSE(r.message.empty());
}

TEST(TopologyAStar, AgreesWithDijkstraOnRandomGraph)
{
	std::mt19937 rng(20240607);
	std::uniform_real_distribution<double> coord(0, 100);
	TopologicalMap m;
	const std::size_t n = 200;
	for (std::size_t i = 0; i < n; ++i) m.addPlace(at(coord(rng), coord(rng)));
	// A random spanning tree keeps it connected; extra edges make cycles.
	for (std::size_t i = 1; i < n; ++i)
		m.linkOrTraverse(i, std::uniform_int_distribution<std::size_t>(0, i - 1)(rng), 0);
	std::uniform_int_distribution<std::size_t> any(0, n - 1);
	for (int k = 0; k < 300; ++k) m.linkOrTraverse(any(rng), any(rng), 0);
	ASSERT_GT(m.numEdges(), n + 200);

	const auto& g = m.graph();
	int nontrivial = 0;
	for (int trial = 0; trial < 40; ++trial)
	{
		const std::size_t s = any(rng), t = any(rng);
		std::vector<double> dist(n);
		boost::dijkstra_shortest_paths(
			g, s,
			boost::weight_map(boost::get(&PlaceEdge::length, g))
				.distance_map(boost::make_iterator_property_map(
					dist.begin(), boost::get(boost::vertex_index, g))));
		const auto r = m.shortestPath(s, t);
		ASSERT_TRUE(r.found) << r.message;
		EXPECT_NEAR(r.length, dist[t], 1e-9 * (1 + dist[t])) << s << " -> " << t;
		ASSERT_FALSE(r.places.empty());
		EXPECT_EQ(r.places.front(), s);
		EXPECT_EQ(r.places.back(), t);
		expectConnectedPath(m, r);
		if (r.places.size() > 3) ++nontrivial;
	}
	EXPECT_GT(nontrivial, 10);  // the comparison is not only on trivial routes
}
