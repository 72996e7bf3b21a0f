/* Tests of the scan matcher (eq. 6) built on the steady-state genetic
 * algorithm, on scans simulated in a small room: pose recovery, and
 * agreement with a brute-force search of the same fitness. */
#include <gtest/gtest.h>
#include <mrpt/core/bits_math.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/math/wrap2pi.h>
#include "metric/MatchField.h"
#include <mrpt_gbaram/metric/GridMapper.h>
#include <mrpt_gbaram/metric/SSGA.h>
#include <mrpt_gbaram/metric/ScanBeams.h>
#include <mrpt_gbaram/metric/ScanMatcher.h>

#include <cmath>
#include <random>

#include "SimWorld.h"

using mrpt::math::TPose2D;
using namespace mrpt_gbaram;
using gbaram_test::makeRoomWorld;
using gbaram_test::simulateScanAt;

namespace
{
const TPose2D kTruth(2.6, 2.3, 0.35);
const TPose2D kOffset(0.15, -0.10, mrpt::DEG2RAD(4.0));

TPose2D offsetPose(const TPose2D& p, const TPose2D& d)
{
	return {p.x + d.x, p.y + d.y, mrpt::math::wrapToPi(p.phi + d.phi)};
}
double angDiff(double a, double b)
{
	return std::abs(mrpt::math::wrapToPi(a - b));
}

/** The GA of the searches without refinement: 1000 individuals, 10
 * offspring a generation, 3000 in all, no stall rule. */
TSSGAOptions searchGA()
{
	TSSGAOptions ga;
	ga.population = 1000;
	ga.offspring_per_generation = 10;
	ga.max_offspring = 3000;
	ga.stall_generations = 0;
	return ga;
}
}  // namespace

// -------------------------------------- (c) scan matching in a room ----

TEST(ScanMatcher, RecoversPoseInSimulatedRoom)
{
	// A 2 cm world: the simulated beams end on the near face of a wall cell
	// while the match field peaks at the cell centre, a bias of up to half
	// a cell; at 2 cm it stays well inside the 2 cm tolerance.
	const auto world = makeRoomWorld(0.02f);
	const auto scan = simulateScanAt(world, kTruth);
	const ScanBeams beams = makeScanBeams(*scan);
	ASSERT_GT(beams.size(), 400u);

	GridMapper map;
	map.setGrid(world);
	ASSERT_GT(map.field().stampedCount(), 100u);

	const ScanMatcher matcher{TSSGAOptions(), TMatcherOptions()};
	std::mt19937_64 rng(1);
	const TPose2D predicted = offsetPose(kTruth, kOffset);
	const MatchResult r = matcher.match(map, beams, predicted, rng);
	EXPECT_NEAR(r.pose.x, kTruth.x, 0.02);
	EXPECT_NEAR(r.pose.y, kTruth.y, 0.02);
	EXPECT_LT(angDiff(r.pose.phi, kTruth.phi), mrpt::DEG2RAD(0.5));
	EXPECT_GT(r.score, 0.8);
	EXPECT_NEAR(r.score, r.fitness / beams.size(), 1e-12);
	EXPECT_GT(r.evaluations, 0u);
	// The prediction itself scores worse than the result.
	EXPECT_LT(map.fitness(beams, predicted), 0.9 * r.fitness);
}

TEST(ScanMatcher, RecoversPoseWithPaperFitnessAndWithoutRefinement)
{
	const auto world = makeRoomWorld();
	const auto scan = simulateScanAt(world, kTruth);
	const ScanBeams beams = makeScanBeams(*scan);

	TGridOptions go;
	go.fitness = FitnessMode::Paper;
	GridMapper map(go);
	map.setGrid(world);

	TMatcherOptions mo;
	mo.refine = false;
	const ScanMatcher matcher(searchGA(), mo);
	std::mt19937_64 rng(1);
	const MatchResult r = matcher.match(map, beams, offsetPose(kTruth, kOffset), rng);
	EXPECT_FALSE(r.refined);
	// Eq. 6 literally: one-cell-wide landscape, so within a cell.
	EXPECT_NEAR(r.pose.x, kTruth.x, 0.05);
	EXPECT_NEAR(r.pose.y, kTruth.y, 0.05);
	EXPECT_LT(angDiff(r.pose.phi, kTruth.phi), mrpt::DEG2RAD(1.0));
	EXPECT_GT(r.score, 0.5);
}

// ------------------------------------ (d) agreement with brute force ----

namespace
{
struct Brute
{
	double best = -1e18;
	TPose2D arg;
};
/** Fitness over the window prediction + (+-0.3 m step 0.02, +-6 deg step
 * 0.5 deg). */
Brute bruteForce(const GridMapper& map, const ScanBeams& b, const TPose2D& pred)
{
	Brute r;
	for (int ia = -12; ia <= 12; ia++)
		for (int iy = -15; iy <= 15; iy++)
			for (int ix = -15; ix <= 15; ix++)
			{
				const TPose2D p(
					pred.x + 0.02 * ix, pred.y + 0.02 * iy, pred.phi + mrpt::DEG2RAD(0.5 * ia));
				const double f = map.fitness(b, p);
				if (f > r.best)
				{
					r.best = f;
					r.arg = p;
				}
			}
	return r;
}

void checkAgainstBruteForce(FitnessMode mode)
{
	const auto world = makeRoomWorld();
	const auto scan = simulateScanAt(world, kTruth, 3);
	const ScanBeams beams = makeScanBeams(*scan);
	TGridOptions go;
	go.fitness = mode;
	GridMapper map(go);
	map.setGrid(world);
	const TPose2D pred = offsetPose(kTruth, kOffset);

	const Brute bf = bruteForce(map, beams, pred);
	// The brute-force maximum is near the truth (sanity of the setup).
	ASSERT_NEAR(bf.arg.x, kTruth.x, 0.05);
	ASSERT_NEAR(bf.arg.y, kTruth.y, 0.05);

	TMatcherOptions mo;
	mo.refine = false;
	mo.recovery_score = 0;
	const ScanMatcher matcher(searchGA(), mo);
	std::mt19937_64 rng(9);
	const MatchResult r = matcher.match(map, beams, pred, rng);
	EXPECT_GE(r.fitness, 0.985 * bf.best) << "brute force " << bf.best;
	EXPECT_LE(std::abs(r.pose.x - bf.arg.x), 0.02 + 1e-9);
	EXPECT_LE(std::abs(r.pose.y - bf.arg.y), 0.02 + 1e-9);
	EXPECT_LE(angDiff(r.pose.phi, bf.arg.phi), mrpt::DEG2RAD(0.5) + 1e-9);
}
}  // namespace

TEST(ScanMatcher, AgreesWithBruteForceFieldFitness)
{
	checkAgainstBruteForce(FitnessMode::Field);
}

TEST(ScanMatcher, AgreesWithBruteForcePaperFitness)
{
	checkAgainstBruteForce(FitnessMode::Paper);
}
