/* TopologicalMap loop links: a loop closure joins two places the robot
 * never moved between (PlaceEdge::loop, GraphML kind "loop"); files from
 * before loop links (no kind key) read as traversals. */
#include <GraphmlText.h>
#include <PlaceNodes.h>
#include <gtest/gtest.h>
#include <mrpt_gbaram/topology/TopologicalMap.h>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

using namespace mrpt_gbaram;
using gbaram_test::fromGraphml;
using gbaram_test::graphml;
using gbaram_test::placeAt;

namespace
{
/** Three places in a row, 0-1 traversed, 0-2 joined by a loop closure. */
TopologicalMap withLoop()
{
	TopologicalMap m;
	m.addPlace(placeAt(0, 0, 0));
	m.addPlace(placeAt(1, 0, 0));
	m.addPlace(placeAt(0, 3, 0));
	m.linkOrTraverse(0, 1, 10);
	EXPECT_TRUE(m.linkLoop(2, 0, 20));
	return m;
}
}  // namespace

TEST(TopologyLoops, LinkLoopAddsOnlyNewLinks)
{
	auto m = withLoop();
	ASSERT_EQ(m.numEdges(), 2u);
	const auto loop = m.edgeBetween(0, 2);
	ASSERT_TRUE(loop.has_value());
	EXPECT_TRUE(loop->loop);
	EXPECT_EQ(loop->count, 0u);
	EXPECT_DOUBLE_EQ(loop->length, 3.0);
	EXPECT_DOUBLE_EQ(loop->first_traversed, 20.0);
	EXPECT_FALSE(m.edgeBetween(0, 1)->loop);
	// Already joined, or the same place: nothing changes.
	EXPECT_FALSE(m.linkLoop(1, 0, 30));
	EXPECT_FALSE(m.linkLoop(1, 1, 30));
	EXPECT_FALSE(m.edgeBetween(0, 1)->loop);
	EXPECT_EQ(m.numEdges(), 2u);
	EXPECT_THROW(m.linkLoop(0, 7, 1), std::out_of_range);
	// A loop link is walkable: planning uses it.
	const auto plan = m.shortestPath(1, 2);
	ASSERT_TRUE(plan.found);
	EXPECT_EQ(plan.places.size(), 3u);
}

TEST(TopologyLoops, GraphmlKeepsTheKind)
{
	const auto m = withLoop();
	const auto text = graphml(m);
	EXPECT_NE(text.find(">loop<"), std::string::npos);
	EXPECT_NE(text.find(">traversal<"), std::string::npos);
	const auto back = fromGraphml(text);
	EXPECT_TRUE(back == m);
	EXPECT_TRUE(back.edgeBetween(0, 2)->loop);
	EXPECT_EQ(graphml(back), text);
}

TEST(TopologyLoops, OldFilesWithoutKindAreTraversals)
{
	TopologicalMap m;
	m.addPlace(placeAt(0, 0, 0));
	m.addPlace(placeAt(2, 0, 0));
	m.linkOrTraverse(0, 1, 5);
	std::string text = graphml(m);
	// Strip the kind key and its data, as a file written before it.
	const auto key = text.find("attr.name=\"kind\"");
	ASSERT_NE(key, std::string::npos);
	const auto keyStart = text.rfind("<key", key);
	const auto keyEnd = text.find("/>", key) + 2;
	const auto id = text.substr(
		text.find("id=\"", keyStart) + 4,
		text.find('"', text.find("id=\"", keyStart) + 4) - text.find("id=\"", keyStart) - 4);
	text.erase(keyStart, keyEnd - keyStart);
	const std::string data = "<data key=\"" + id + "\">traversal</data>";
	const auto d = text.find(data);
	ASSERT_NE(d, std::string::npos);
	text.erase(d, data.size());
	ASSERT_EQ(text.find("traversal"), std::string::npos);
	const auto back = fromGraphml(text);
	ASSERT_EQ(back.numEdges(), 1u);
	EXPECT_FALSE(back.edgeBetween(0, 1)->loop);
	EXPECT_TRUE(back == m);
}

TEST(TopologyLoops, UnknownKindIsRefused)
{
	std::string text = graphml(withLoop());
	const auto at = text.find(">loop<");
	ASSERT_NE(at, std::string::npos);
	text.replace(at, 6, ">bridge<");
	try
	{
		fromGraphml(text);
		FAIL() << "an unknown edge kind was accepted";
	}
	catch (const std::runtime_error& e)
	{
		EXPECT_NE(std::string(e.what()).find("bridge"), std::string::npos) << e.what();
		EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
	}
}
