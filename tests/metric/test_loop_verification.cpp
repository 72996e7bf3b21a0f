/* Loop-match verification on the beams a submap covers
 * (src/metric/LoopVerification.h): in a bare corridor the scan slid along
 * the axis scores as well as at the truth (a slide, to refuse); in an
 * asymmetric room it does not (a unique peak). Worlds and scans are
 * simulated here; the poses are the truth. */
#include <gtest/gtest.h>
#include <metric/LoopVerification.h>
#include <mrpt_gbaram/metric/GridMapper.h>
#include <mrpt_gbaram/metric/ScanBeams.h>

#include <SimWorld.h>

#include <cmath>
#include <cstdio>
#include <vector>

using mrpt::math::TPose2D;
using mrpt_gbaram::Keyframe;
namespace d = mrpt_gbaram::detail;

namespace
{
/** A straight 2 m wide corridor, 40 m long (x = 0..40, y = 0..2): nothing
 * but two walls within the 12 m range of simulateScanAt(). */
mrpt::maps::COccupancyGridMap2D bareCorridor()
{
	mrpt::maps::COccupancyGridMap2D g(-1.0f, 41.0f, -1.0f, 3.0f, 0.05f);
	for (int cy = 0; cy < static_cast<int>(g.getSizeY()); cy++)
		for (int cx = 0; cx < static_cast<int>(g.getSizeX()); cx++)
		{
			const double x = g.idx2x(cx), y = g.idx2y(cy);
			const bool inside = x >= 0 && x <= 40 && y >= 0 && y <= 2;
			const bool wall = x >= -0.3 && x <= 40.3 && y >= -0.3 && y <= 2.3;
			g.setCell(cx, cy, inside ? 1.0f : (wall ? 0.0f : 0.5f));
		}
	return g;
}

Keyframe keyframeAt(const mrpt::maps::COccupancyGridMap2D& world, const TPose2D& p, uint32_t seed)
{
	Keyframe k;
	k.pose = p;
	k.scan = gbaram_test::simulateScanAt(world, p, seed);
	k.beams = mrpt_gbaram::makeScanBeams(*k.scan);
	return k;
}

/** The best slid score over the match's score, along either axis, for the
 * scan taken at `at` against the submap of `kfs`. */
double slideRatio(const std::vector<Keyframe>& kfs, const Keyframe& scan)
{
	std::vector<float> xs, ys;
	for (const auto& k : kfs)
		for (std::size_t b = 0; b < k.beams.size(); b++)
		{
			const double c = std::cos(k.pose.phi), s = std::sin(k.pose.phi);
			xs.push_back(static_cast<float>(k.pose.x + c * k.beams.x[b] - s * k.beams.y[b]));
			ys.push_back(static_cast<float>(k.pose.y + s * k.beams.x[b] + c * k.beams.y[b]));
		}
	const auto submap = mrpt_gbaram::makePointsReference(
		xs.data(), ys.data(), xs.size(), mrpt_gbaram::TGridOptions());
	const d::SubmapCoverage cov(kfs, 0, kfs.size() - 1, submap.field().resolution());
	const auto at = d::coveredScore(submap.field(), cov, scan.beams, scan.pose);
	EXPECT_GT(at.covered, scan.beams.size() / 2);
	EXPECT_GT(at.mean, 0.5) << "the truth scores well on the covered beams";
	const auto ax = d::translationAxes(submap.field(), cov, scan.beams, scan.pose);
	double worst = 0;
	for (const auto& [ux, uy] : {std::pair{ax.flat_x, ax.flat_y}, std::pair{ax.firm_x, ax.firm_y}})
	{
		const double best = d::bestSlidScore(
			submap.field(), cov, scan.beams, scan.pose, ux, uy, 0.5,
			std::min(6.0, cov.extent(ux, uy)), at.covered / 2);
		worst = std::max(worst, best / at.mean);
	}
	return worst;
}
}  // namespace

TEST(LoopVerification, BareCorridorSlides)
{
	const auto world = bareCorridor();
	std::vector<Keyframe> kfs;
	for (int i = 0; i < 9; i++) kfs.push_back(keyframeAt(world, {16.0 + 0.5 * i, 1.0, 0.0}, i + 1));
	const auto scan = keyframeAt(world, {18.2, 1.0, 0.0}, 99);
	const double r = slideRatio(kfs, scan);
	std::printf("[ verify   ] bare corridor: slid / matched %.3f\n", r);
	EXPECT_GT(r, 0.95) << "a bare corridor cannot tell positions along it apart";
}

TEST(LoopVerification, RoomHasOnePeak)
{
	const auto world = gbaram_test::makeRoomWorld();
	std::vector<Keyframe> kfs;
	const TPose2D poses[] = {{1.5, 1.5, 0.3}, {3.0, 2.0, 1.0}, {4.5, 3.5, 2.5}, {2.0, 2.5, -1.0}};
	uint32_t seed = 1;
	for (const auto& p : poses) kfs.push_back(keyframeAt(world, p, seed++));
	const auto scan = keyframeAt(world, {3.2, 2.4, 0.5}, 99);
	const double r = slideRatio(kfs, scan);
	std::printf("[ verify   ] room: slid / matched %.3f\n", r);
	EXPECT_LT(r, 0.8) << "slid by 0.5 m or more the room's walls no longer fit";
}

TEST(LoopVerification, CoverageIsWhatTheScansSaw)
{
	const auto world = bareCorridor();
	const std::vector<Keyframe> kfs = {keyframeAt(world, {10.0, 1.0, 0.0}, 1)};
	const d::SubmapCoverage cov(kfs, 0, 0, 0.05);
	// Beams beyond the 12 m range are dropped: (12, 1) straight ahead is
	// not covered, (12, 1.6) lies on rays that hit the wall at x = 13.3.
	EXPECT_TRUE(cov.covers(12.0, 1.6)) << "on a ray";
	EXPECT_TRUE(cov.covers(12.0, 2.02)) << "at a wall endpoint";
	EXPECT_FALSE(cov.covers(12.0, 2.6)) << "behind the wall";
	EXPECT_FALSE(cov.covers(8.0, 1.0)) << "behind the sensor (270 deg aperture)";
	EXPECT_FALSE(cov.covers(30.0, 1.0)) << "beyond the 12 m range";
	EXPECT_NEAR(cov.extent(0, 1), 2.0, 0.2) << "the two walls";
}
