/* WholeMapSearch: branch and bound over the whole map at every heading. */
#include <gtest/gtest.h>
#include <mrpt/math/wrap2pi.h>
#include <mrpt_gbaram/localize/WholeMapSearch.h>

#include <SimWorld.h>

#include <cmath>

namespace
{
using mrpt::math::TPose2D;
using mrpt_gbaram::GridMapper;
using mrpt_gbaram::ScanBeams;
using mrpt_gbaram::WholeMapQuery;
using mrpt_gbaram::WholeMapSearch;

GridMapper mapOf(const mrpt::maps::COccupancyGridMap2D& world)
{
	GridMapper m;
	m.setGrid(world);
	return m;
}

/** A scan as the Radish logs have them: 181 beams over 180 degrees. */
ScanBeams scanAt(const mrpt::maps::COccupancyGridMap2D& world, const TPose2D& p, uint32_t seed)
{
	gbaram_test::ScanSimOptions so;
	so.beams = 181;
	so.aperture = M_PI;
	so.seed = seed;
	so.threads = 1;
	const mrpt_gbaram::Trajectory at{{0.0, p}};
	const auto scan = gbaram_test::simulateScans(world, at, so).front();
	return mrpt_gbaram::makeScanBeams(*scan).decimated(3);
}

double angleOff(double a, double b)
{
	return std::abs(mrpt::math::wrapToPi(a - b));
}

}  // namespace

TEST(WholeMapSearch, FindsWhatTryingEveryPoseFinds)
{
	// Every free cell centre at every 5 degrees, scored one by one: the
	// branch and bound must reach the same best score (it is exact on its
	// lattice; the byte quantisation rounds up by at most 1/255 a beam).
	const auto world = gbaram_test::makeRoomWorld();
	const GridMapper map = mapOf(world);
	const ScanBeams beams = scanAt(world, TPose2D(2.3, 3.1, 2.4), 3);
	WholeMapQuery q;
	q.heading_step = mrpt::DEG2RAD(5.0);
	q.best = 1;
	q.min_score = 0.0;
	WholeMapSearch s;
	s.prepare(map);
	const auto found = s.search(beams, q);
	ASSERT_EQ(found.size(), 1u);
	const auto& g = map.grid();
	const double n = static_cast<double>(beams.size());
	double brute = 0;
	std::size_t poses = 0;
	for (unsigned cy = 0; cy < g.getSizeY(); cy++)
		for (unsigned cx = 0; cx < g.getSizeX(); cx++)
		{
			if (g.getCell(cx, cy) <= 0.55f) continue;
			for (int h = 0; h < 72; h++)
			{
				const TPose2D p(
					g.idx2x(cx), g.idx2y(cy), mrpt::math::wrapToPi(h * mrpt::DEG2RAD(5.0)));
				brute = std::max(brute, map.fitness(beams, p) / n);
				poses++;
			}
		}
	EXPECT_NEAR(found[0].score, brute, 1.0 / 255 + 2.0 / n);
	EXPECT_NEAR(map.fitness(beams, found[0].pose) / n, brute, 2.0 / n);
	// The cuts did work: far fewer bounds than poses.
	EXPECT_LT(s.nodesVisited(), poses / 4);
}

TEST(WholeMapSearch, FindsARobotDrivingTheCorridorTheOtherWay)
{
	// The mapping run drove the loop counter-clockwise; these scans look
	// the other way. No place, no heading given: the whole map.
	const auto world = gbaram_test::makeCorridorLoopWorld();
	const GridMapper map = mapOf(world);
	WholeMapSearch s;
	s.prepare(map);
	const auto path = gbaram_test::makeLoopTrajectory();
	WholeMapQuery q;
	unsigned best = 0, tried = 0;
	for (std::size_t i = 0; i < path.size(); i += path.size() / 12)
	{
		TPose2D truth = path[i].pose;
		truth.phi = mrpt::math::wrapToPi(truth.phi + M_PI);
		const auto found = s.search(scanAt(world, truth, static_cast<uint32_t>(i)), q);
		ASSERT_FALSE(found.empty()) << "pose " << i;
		tried++;
		const auto& b = found.front();
		// Within the SSGA's reach (along a bare corridor the best lattice
		// pose may be a few cells off).
		if (std::hypot(b.pose.x - truth.x, b.pose.y - truth.y) < 0.25 &&
			angleOff(b.pose.phi, truth.phi) < mrpt::DEG2RAD(2.0))
			best++;
		else
			ADD_FAILURE() << "pose " << i << ": best (" << b.pose.x << ", " << b.pose.y << ", "
						  << mrpt::RAD2DEG(b.pose.phi) << " deg) score " << b.score << ", truth ("
						  << truth.x << ", " << truth.y << ", " << mrpt::RAD2DEG(truth.phi) << ")";
		// Distinct and best first.
		for (std::size_t k = 1; k < found.size(); k++)
		{
			EXPECT_LE(found[k].score, found[k - 1].score);
			for (std::size_t j = 0; j < k; j++)
				EXPECT_TRUE(
					std::hypot(
						found[k].pose.x - found[j].pose.x, found[k].pose.y - found[j].pose.y) >
						q.distinct_distance ||
					angleOff(found[k].pose.phi, found[j].pose.phi) > q.distinct_angle);
		}
	}
	EXPECT_EQ(best, tried);
}

TEST(WholeMapSearch, OnlyFreeCellsAndOnlyAboveTheMinimum)
{
	const auto world = gbaram_test::makeRoomWorld();
	const GridMapper map = mapOf(world);
	WholeMapSearch s;
	s.prepare(map);
	const ScanBeams beams = scanAt(world, TPose2D(4.0, 1.5, -0.7), 5);
	WholeMapQuery q;
	q.best = 20;
	q.min_score = 0.3;
	const auto found = s.search(beams, q);
	ASSERT_FALSE(found.empty());
	const auto& g = map.grid();
	for (const auto& c : found)
	{
		EXPECT_GT(g.getCell(g.x2idx(c.pose.x), g.y2idx(c.pose.y)), 0.55f);
		EXPECT_GE(c.score, q.min_score);
	}
	q.min_score = 1.01;	 // no pose can score more than every beam on a wall
	EXPECT_TRUE(s.search(beams, q).empty());
	EXPECT_TRUE(s.search(ScanBeams{}, WholeMapQuery{}).empty());
}
