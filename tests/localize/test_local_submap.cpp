/* LocalSubmap: the temporary grid of the last scans beyond a saved map's
 * edge holds between span / 2 and span insertions, only when the robot
 * moved, and matches a scan taken where its scans were. */
#include <gtest/gtest.h>
#include <mrpt_gbaram/localize/LocalSubmap.h>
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
