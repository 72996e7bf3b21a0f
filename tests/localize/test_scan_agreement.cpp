/* ScanAgreement: negative evidence of a scan at a pose on a known grid. */
#include <gtest/gtest.h>
#include <mrpt_gbaram/localize/ScanAgreement.h>

#include <SimWorld.h>

namespace
{
/** A 10 m x 4 m room (free inside, 0.2 m walls, unknown outside) with a
 * 1 m x 1 m pillar at (3, 2). */
mrpt::maps::COccupancyGridMap2D room()
{
	mrpt::maps::COccupancyGridMap2D g(-2.0f, 12.0f, -2.0f, 6.0f, 0.05f);
	for (unsigned y = 0; y < g.getSizeY(); y++)
		for (unsigned x = 0; x < g.getSizeX(); x++)
		{
			const double wx = g.idx2x(x), wy = g.idx2y(y);
			const bool inside = wx > 0 && wx < 10 && wy > 0 && wy < 4;
			const bool wall = !inside && wx > -0.2 && wx < 10.2 && wy > -0.2 && wy < 4.2;
			const bool pillar = wx > 2.5 && wx < 3.5 && wy > 1.5 && wy < 2.5;
			g.setCell(x, y, pillar ? 0.0f : inside ? 1.0f : (wall ? 0.0f : 0.5f));
		}
	return g;
}

mrpt_gbaram::ScanBeams scanAt(
	const mrpt::maps::COccupancyGridMap2D& world, const mrpt::math::TPose2D& p)
{
	mrpt_gbaram::Trajectory gt{{0.0, p}};
	gbaram_test::ScanSimOptions so;
	so.beams = 361;
	return mrpt_gbaram::makeScanBeams(*gbaram_test::simulateScans(world, gt, so).front());
}

}  // namespace

TEST(ScanAgreement, TruePoseAgreesAndAShiftedPoseIsContradicted)
{
	const auto g = room();
	const mrpt::math::TPose2D truth(6.0, 2.0, 0.3);
	const auto beams = scanAt(g, truth);
	const auto a = mrpt_gbaram::scanAgreement(g, beams, truth, 0.3, 90);
	// At most 90 beams, evenly spread (every 5th of 361).
	EXPECT_EQ(a.beams, (beams.size() + 4) / 5);
	EXPECT_GT(a.coverage(), 0.95);
	EXPECT_LT(a.contradiction(), 0.03);
	EXPECT_GT(a.hits, a.beams * 9 / 10);
	// One metre along the room: beams end in free space or cross walls.
	const auto b = mrpt_gbaram::scanAgreement(
		g, beams, mrpt::math::TPose2D(7.0, 2.0, 0.3), 0.3, 90);
	EXPECT_GT(b.contradiction(), 0.2);
	EXPECT_GT(b.through + b.in_free, 0u);
	// Turned by 180 degrees about the room's centre: the pillar is on the
	// wrong side, so the scan is contradicted too.
	const auto c = mrpt_gbaram::scanAgreement(
		g, beams, mrpt::math::TPose2D(4.0, 2.0, 0.3 + M_PI), 0.3, 90);
	EXPECT_GT(c.contradiction(), 0.1);
}

TEST(ScanAgreement, UnknownCellsSayNothing)
{
	const auto g = room();
	const auto beams = scanAt(g, mrpt::math::TPose2D(6.0, 2.0, 0.0));
	// Far outside the room: every cell the beams meet is unknown.
	const auto a = mrpt_gbaram::scanAgreement(
		g, beams, mrpt::math::TPose2D(-60.0, -60.0, 0.0), 0.3, 90);
	EXPECT_EQ(a.covered, 0u);
	EXPECT_DOUBLE_EQ(a.coverage(), 0.0);
	EXPECT_DOUBLE_EQ(a.contradiction(), 0.0);
	EXPECT_EQ(mrpt_gbaram::scanAgreement(g, beams, {}, 0.3, 0).beams, 0u);
}
