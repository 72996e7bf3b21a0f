/* TopologicalMap (mrpt_gbaram): places and edges, their geometry, and A*
 * routes checked against hand-worked lengths and against Boost's Dijkstra. */
#include <PlaceNodes.h>
#include <gtest/gtest.h>
#include <mrpt_gbaram/topology/TopologicalMap.h>

#include <boost/graph/dijkstra_shortest_paths.hpp>

#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

using namespace mrpt_gbaram;
using gbaram_test::placeAt;

// ------------------------------------------------------------ building

TEST(TopologicalMap, AddPlaceGivesSequentialIds)
{
	TopologicalMap m;
	EXPECT_EQ(m.numPlaces(), 0u);
	PlaceNode n = placeAt(1, 2);
	n.id = 42;	// ignored
	EXPECT_EQ(m.addPlace(n), 0u);
	EXPECT_EQ(m.addPlace(placeAt(3, 4)), 1u);
	EXPECT_EQ(m.numPlaces(), 2u);
	EXPECT_EQ(m.place(0).id, 0u);
	EXPECT_EQ(m.place(1).id, 1u);
	EXPECT_EQ(m.place(1).x, 3);
	EXPECT_THROW(m.place(2), std::out_of_range);
}

TEST(TopologicalMap, RepeatedLinksCountTraversalsBothWays)
{
	TopologicalMap m;
	m.addPlace(placeAt(0, 0));
	m.addPlace(placeAt(1, 0));
	m.addPlace(placeAt(2, 0));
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
	m.addPlace(placeAt(0, 0, 0));  // A
	m.addPlace(placeAt(3, 4, M_PI / 2));  // B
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
	m.addPlace(placeAt(0, 0, 3.0));
	m.addPlace(placeAt(0, -2, -3.0));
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
	m.addPlace(placeAt(0, 0, 0));
	m.addPlace(placeAt(0, 1, M_PI));
	m.linkOrTraverse(1, 0, 0);
	EXPECT_DOUBLE_EQ(m.edgeBetween(0, 1)->heading_change, M_PI);
	EXPECT_DOUBLE_EQ(m.edgeBetween(1, 0)->heading_change, M_PI);
	EXPECT_DOUBLE_EQ(m.edgeBetween(0, 1)->bearing, M_PI / 2);
	EXPECT_DOUBLE_EQ(m.edgeBetween(1, 0)->bearing, -M_PI / 2);
}

TEST(TopologicalMap, UpdatePlaceRefreshesItsEdges)
{
	TopologicalMap m;
	m.addPlace(placeAt(0, 0));
	m.addPlace(placeAt(1, 0));
	m.addPlace(placeAt(0, 1));
	m.linkOrTraverse(0, 1, 0);
	m.linkOrTraverse(2, 0, 0);
	PlaceNode moved = placeAt(6, 8, 1.0);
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
	PlaceNode n = placeAt(0, 0);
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
	m.addPlace(placeAt(0, 0));
	m.addPlace(placeAt(10, 0));
	m.addPlace(placeAt(10, 10));
	m.addPlace(placeAt(0, 0));	// same spot as 0: ties go to the lowest id
	EXPECT_EQ(m.nearestPlace(1, 1), 0u);
	EXPECT_EQ(m.nearestPlace(9, 2), 1u);
	EXPECT_EQ(m.nearestPlace(100, 100), 2u);
	EXPECT_EQ(m.nearestPlace(-3, 0.1), 0u);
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
		m.addPlace(placeAt(x, y));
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

	auto r = m.shortestPath(A, C);	// the diagonal (5) beats both sides (7)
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
	for (std::size_t i = 0; i < n; ++i) m.addPlace(placeAt(coord(rng), coord(rng)));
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
	EXPECT_GT(nontrivial, 10);	// the comparison is not only on trivial routes
}
