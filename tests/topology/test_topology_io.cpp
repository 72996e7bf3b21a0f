/* TopologicalMap (mrpt_gbaram) on disk: GraphML written and read back bit
 * for bit, foreign and malformed GraphML, and the DOT drawing. */
#include <GraphmlText.h>
#include <PlaceNodes.h>
#include <gtest/gtest.h>
#include <mrpt_gbaram/topology/TopologicalMap.h>

#include <cmath>
#include <cstring>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace mrpt_gbaram;
using gbaram_test::fromGraphml;
using gbaram_test::graphml;
using gbaram_test::placeAt;

namespace
{
/** Bitwise equality: tells 0.1 from 0.1 + 1 ulp, and -0.0 from 0.0. */
bool sameBits(double a, double b)
{
	return std::memcmp(&a, &b, sizeof a) == 0;
}

/** A map with awkward doubles everywhere and two named channels. */
TopologicalMap richMap()
{
	TopologicalMap m;
	std::mt19937 rng(7);
	std::uniform_real_distribution<double> u(-50, 50);
	for (int i = 0; i < 6; ++i)
	{
		PlaceNode n = placeAt(u(rng) / 3.0, u(rng) / 7.0, u(rng) / 17.0);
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
	PlaceNode neg = placeAt(-0.0, 2.5e-17, -M_PI);	// no channels, no names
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
		const std::string tag = std::string("for=\"") + forWhat + "\" attr.name=\"" + name + "\"";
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
		{"bad channel",
		 replaced("<data key=\"" + chKey + "\">", "<data key=\"" + chKey + "\">1 2|")},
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
	PlaceNode p = placeAt(3, -4.5);
	p.count = 7;
	const auto id = m.addPlace(p);
	std::ostringstream os;
	m.writeDot(os);
	const std::string dot = os.str();
	EXPECT_EQ(dot.rfind("graph G {", 0), 0u) << dot;
	for (std::size_t i = 0; i < m.numPlaces(); ++i)
		EXPECT_NE(
			dot.find("\n" + std::to_string(i) + "[label=\"" + std::to_string(i) + " ("),
			std::string::npos)
			<< i << "\n"
			<< dot;
	EXPECT_NE(
		dot.find(
			std::to_string(id) + "[label=\"" + std::to_string(id) +
			" (7)\", pos=\"216.00,-324.00!\"]"),
		std::string::npos)
		<< dot;
	for (const auto& l : m.edges()) EXPECT_TRUE(dotHasEdge(dot, l.source, l.target)) << dot;
	EXPECT_NE(dot.find(" m x2\""), std::string::npos) << dot;  // edge 0-1, traversed twice
}
