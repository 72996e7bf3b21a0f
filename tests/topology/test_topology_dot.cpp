/* TopologicalMap::writeDot's positions: in points at kDotPointsPerMetre,
 * stated in a comment, and drawn where they belong by Graphviz's
 * `neato -n` (run when Graphviz is installed). */
#include <PlaceNodes.h>
#include <Program.h>
#include <TempDir.h>
#include <gtest/gtest.h>
#include <mrpt_gbaram/topology/TopologicalMap.h>
#include <mrpt_gbaram/topology/TopologyIO.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

using namespace mrpt_gbaram;
using gbaram_test::placeAt;

namespace
{
/** Places spread over tens of metres, both signs, with a few links. */
TopologicalMap spreadMap()
{
	TopologicalMap m;
	const double xy[][2] = {{0, 0}, {12.5, -3.25}, {-7.75, 20}, {31.04, 8.5}, {-15, -11.2}};
	for (const auto& p : xy) m.addPlace(placeAt(p[0], p[1]));
	m.linkOrTraverse(0, 1, 1);
	m.linkOrTraverse(1, 3, 2);
	m.linkOrTraverse(0, 2, 3);
	m.linkOrTraverse(4, 0, 4);
	return m;
}

std::string dotOf(const TopologicalMap& m)
{
	std::ostringstream os;
	m.writeDot(os);
	return os.str();
}

/** pos="X,Y!" of each node id, as written. */
std::map<std::size_t, std::pair<double, double>> positions(const std::string& dot)
{
	std::map<std::size_t, std::pair<double, double>> pos;
	const std::regex node(R"(\n(\d+)\[label="[^"]*", pos="([-0-9.e]+),([-0-9.e]+)!"\])");
	for (std::sregex_iterator it(dot.begin(), dot.end(), node), end; it != end; ++it)
		pos[std::stoul((*it)[1])] = {std::stod((*it)[2]), std::stod((*it)[3])};
	return pos;
}

/** An executable `name` on $PATH, or "". */
std::string onPath(const std::string& name)
{
	const char* path = std::getenv("PATH");
	std::istringstream dirs(path ? path : "");
	std::string d;
	while (std::getline(dirs, d, ':'))
	{
		const auto p = std::filesystem::path(d.empty() ? "." : d) / name;
		std::error_code ec;
		if (std::filesystem::is_regular_file(p, ec)) return p.string();
	}
	return "";
}
}  // namespace

TEST(TopologyDot, PositionsInPointsWithTheScaleStated)
{
	EXPECT_DOUBLE_EQ(kDotPointsPerMetre, 72.0);
	const auto m = spreadMap();
	const std::string dot = dotOf(m);
	EXPECT_NE(dot.find("\n// pos in points, 72 points per metre"), std::string::npos) << dot;
	const auto pos = positions(dot);
	ASSERT_EQ(pos.size(), m.numPlaces()) << dot;
	for (std::size_t i = 0; i < m.numPlaces(); i++)
	{
		EXPECT_NEAR(pos.at(i).first, m.place(i).x * kDotPointsPerMetre, 0.006) << i;
		EXPECT_NEAR(pos.at(i).second, m.place(i).y * kDotPointsPerMetre, 0.006) << i;
	}
}

TEST(TopologyDot, NeatoDrawsPlacesAtTheirMetricPositions)
{
	const std::string neato = onPath("neato");
	if (neato.empty()) GTEST_SKIP() << "Graphviz neato not installed (apt-get install graphviz)";
	const auto m = spreadMap();
	gbaram_test::TempDir tmp("dot");
	const std::string file = tmp.write("topology.dot", dotOf(m));
	const auto r = gbaram_test::runProgram(neato, {"-n", "-Tplain", file}, tmp.dir.string());
	ASSERT_EQ(r.code, 0) << r.err;
	// -Tplain: "node <name> <x> <y> ..." in inches.
	std::map<std::size_t, std::pair<double, double>> at;
	std::istringstream lines(r.out);
	std::string line;
	while (std::getline(lines, line))
	{
		std::istringstream f(line);
		std::string kind, name;
		double x = 0, y = 0;
		if (f >> kind >> name >> x >> y && kind == "node") at[std::stoul(name)] = {x, y};
	}
	ASSERT_EQ(at.size(), m.numPlaces()) << r.out;
	// neato may shift the drawing as a whole: compare with place 0's offset.
	const double ox = at.at(0).first - m.place(0).x * kDotPointsPerMetre / 72;
	const double oy = at.at(0).second - m.place(0).y * kDotPointsPerMetre / 72;
	for (std::size_t i = 0; i < m.numPlaces(); i++)
	{
		EXPECT_NEAR(at.at(i).first - ox, m.place(i).x * kDotPointsPerMetre / 72, 0.01) << i;
		EXPECT_NEAR(at.at(i).second - oy, m.place(i).y * kDotPointsPerMetre / 72, 0.01) << i;
	}
	std::cout << "[ dot      ] neato offset (" << ox << ", " << oy << ") in\n";
}
