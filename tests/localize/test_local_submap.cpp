/* LocalSubmap: the temporary grid of the last scans beyond a saved map's
 * edge holds between span / 2 and span insertions, only when the robot
 * moved, and matches a scan taken where its scans were; GridMapper::
 * resetEmpty(), with which it restarts a grid. */
#include <gtest/gtest.h>
#include <mrpt_gbaram/localize/LocalSubmap.h>
#include <mrpt_gbaram/metric/GridMapper.h>
#include "metric/MatchField.h"
#include <mrpt_gbaram/metric/ScanBeams.h>

#include <SimWorld.h>

namespace
{
using mrpt::math::TPose2D;
}  // namespace

TEST(LocalSubmap, HoldsTheLastHalfSpanToSpanScansAndSkipsStandingStill)
{
	const auto world = gbaram_test::makeCorridorLoopWorld();
	mrpt_gbaram::Trajectory gt;
	for (int k = 0; k < 60; k++) gt.push_back({0.1 * k, {2.0 + 0.2 * k, 1.0, 0.0}});
	gbaram_test::ScanSimOptions so;
	so.beams = 181;
	const auto scans = gbaram_test::simulateScans(world, gt, so);
	mrpt_gbaram::LocalSubmap m;
	m.setOptions(mrpt_gbaram::TGridOptions(), 10, 0.1, 0.05);
	EXPECT_TRUE(m.empty());
	for (std::size_t i = 0; i < scans.size(); i++)
	{
		const auto beams = mrpt_gbaram::makeScanBeams(*scans[i], 0.05f);
		ASSERT_TRUE(m.insert(*scans[i], beams, gt[i].pose)) << i;
		// The same pose again: not inserted.
		EXPECT_FALSE(m.insert(*scans[i], beams, gt[i].pose)) << i;
		EXPECT_GE(m.scans(), std::min<std::size_t>(i + 1, 5)) << i;
		EXPECT_LE(m.scans(), 10u) << i;
	}
	// A scan from the last pose fits the submap well; shifted 0.5 m across
	// the corridor it does not.
	const auto beams = mrpt_gbaram::makeScanBeams(*scans.back(), 0.05f);
	const double n = static_cast<double>(beams.size());
	const TPose2D p = gt.back().pose;
	EXPECT_GT(m.grid().fitness(beams, p) / n, 0.8);
	EXPECT_LT(m.grid().fitness(beams, {p.x, p.y + 0.5, p.phi}) / n, 0.5);
	m.clear();
	EXPECT_TRUE(m.empty());
}

TEST(GridMapperResetEmpty, EmptiesInPlaceAndLeavesSharersAlone)
{
	// LocalSubmap restarts a grid every span / 2 insertions: resetEmpty()
	// must give what a fresh all-unknown grid gives, in the same memory, and
	// never touch a grid a copy still holds.
	const auto world = gbaram_test::makeCorridorLoopWorld();
	mrpt_gbaram::Trajectory gt{{0.0, {4.0, 1.0, 0.0}}};
	gbaram_test::ScanSimOptions so;
	so.beams = 181;
	const auto scans = gbaram_test::simulateScans(world, gt, so);
	const auto beams = mrpt_gbaram::makeScanBeams(*scans[0], 0.05f);
	const TPose2D p = gt[0].pose;
	mrpt_gbaram::GridMapper g;
	g.resetEmpty(-6.0f, 14.0f, -9.0f, 11.0f);
	g.insert(*scans[0], beams, p);
	const double n = static_cast<double>(beams.size());
	ASSERT_GT(g.fitness(beams, p) / n, 0.8) << "the scan is in the grid (else this tests nothing)";
	const auto* cells = &g.grid().getRow(0)[0];
	const auto* field = g.field().data();
	g.resetEmpty(-6.0f, 14.0f, -9.0f, 11.0f);
	EXPECT_EQ(&g.grid().getRow(0)[0], cells) << "same size: the grid's memory is reused";
	EXPECT_EQ(g.field().data(), field) << "and the field's";
	EXPECT_EQ(g.fitness(beams, p), 0.0) << "nothing left of the scan";
	EXPECT_EQ(g.field().stampedCount(), 0u);
	EXPECT_DOUBLE_EQ(g.grid().getCell(g.grid().x2idx(4.0), g.grid().y2idx(1.0)), 0.5f);
	EXPECT_NEAR(g.grid().getXMin(), -6.0, 0.05);
	EXPECT_NEAR(g.grid().getYMax(), 11.0, 0.05);
	// A copy shares the grid: a reset gets a grid of its own.
	g.insert(*scans[0], beams, p);
	const mrpt_gbaram::GridMapper copy = g;
	g.resetEmpty(0.0f, 20.0f, 0.0f, 20.0f);
	EXPECT_GT(copy.fitness(beams, p) / n, 0.8) << "the copy kept its scan";
	EXPECT_EQ(g.fitness(beams, p), 0.0);
	EXPECT_NEAR(g.grid().getXMin(), 0.0, 0.05);
	EXPECT_NEAR(copy.grid().getXMin(), -6.0, 0.05);
}

TEST(LocalSubmap, GridWrittenLateIsTheGridWrittenAtOnce)
{
	// The insertions wait until grid() is asked for: a submap asked only
	// now and then must match against exactly the grid of one asked after
	// every insertion (same restarts, same scans, same order).
	const auto world = gbaram_test::makeCorridorLoopWorld();
	mrpt_gbaram::Trajectory gt;
	for (int k = 0; k < 70; k++) gt.push_back({0.1 * k, {2.0 + 0.2 * k, 1.0, 0.01 * k}});
	gbaram_test::ScanSimOptions so;
	so.beams = 181;
	const auto scans = gbaram_test::simulateScans(world, gt, so);
	mrpt_gbaram::LocalSubmap eager, late;
	eager.setOptions(mrpt_gbaram::TGridOptions(), 10, 0.1, 0.05);
	late.setOptions(mrpt_gbaram::TGridOptions(), 10, 0.1, 0.05);
	std::size_t compared = 0;
	for (std::size_t i = 0; i < scans.size(); i++)
	{
		const auto beams = mrpt_gbaram::makeScanBeams(*scans[i], 0.05f);
		eager.insert(*scans[i], beams, gt[i].pose);
		late.insert(*scans[i], beams, gt[i].pose);
		const auto& e = eager.grid();
		if (i % 13 != 12) continue;
		const auto& l = late.grid();
		ASSERT_EQ(l.grid().getSizeX(), e.grid().getSizeX()) << i;
		ASSERT_EQ(l.grid().getSizeY(), e.grid().getSizeY()) << i;
		EXPECT_EQ(l.grid().getXMin(), e.grid().getXMin()) << i;
		for (unsigned y = 0; y < e.grid().getSizeY(); y++)
			for (unsigned x = 0; x < e.grid().getSizeX(); x++)
				ASSERT_EQ(l.grid().getRow(y)[x], e.grid().getRow(y)[x])
					<< i << ": " << x << "," << y;
		const TPose2D q{gt[i].pose.x + 0.05, gt[i].pose.y, gt[i].pose.phi};
		EXPECT_EQ(l.fitness(beams, q), e.fitness(beams, q)) << i;
		EXPECT_GT(l.fitness(beams, gt[i].pose), 0.0) << i << ": the scans are in it";
		compared++;
	}
	EXPECT_EQ(compared, 5u);
}
