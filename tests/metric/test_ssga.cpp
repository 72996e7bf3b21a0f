/* Tests of the steady-state genetic algorithm (eq. 5) and of the scan
 * matcher built on it (eq. 6), on analytic fitnesses and a simulated room. */
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/core/bits_math.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/math/wrap2pi.h>
#include "metric/MatchField.h"
#include <mrpt_gbaram/metric/GridMapper.h>
#include <mrpt_gbaram/metric/SSGA.h>
#include <mrpt_gbaram/metric/ScanBeams.h>
#include <mrpt_gbaram/metric/ScanMatcher.h>

#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "SimWorld.h"

using mrpt::maps::COccupancyGridMap2D;
using mrpt::math::TPose2D;
using namespace mrpt_gbaram;
using Gene = std::array<double, 3>;

namespace
{
// ------------------------------------------------------ analytic bowl ----

const Gene kBowlCentre{0.12, -0.07, 0.05};

double bowl(const Gene& g)
{
	const double dx = g[0] - kBowlCentre[0], dy = g[1] - kBowlCentre[1];
	const double dr = g[2] - kBowlCentre[2];
	return -(dx * dx + dy * dy) / (0.1 * 0.1) - dr * dr / (0.1 * 0.1);
}

TSSGAOptions bowlOptions()
{
	TSSGAOptions o;
	o.population = 40;
	o.offspring_per_generation = 4;
	o.max_offspring = 4000;
	o.stall_generations = 0;
	return o;
}

// --------------------------------------------------------- a test room ----

/** An 6 x 5 m room with an alcove, an L-shaped box, a pillar and a box on
 * the south wall: nothing symmetric, so a scan has one best pose. */
COccupancyGridMap2D makeRoom(float resolution = 0.05f)
{
	COccupancyGridMap2D g(-1.0f, 7.5f, -1.0f, 6.0f, resolution);
	auto fill = [&](double x0, double y0, double x1, double y1, float v) {
		for (int cy = 0; cy < static_cast<int>(g.getSizeY()); cy++)
			for (int cx = 0; cx < static_cast<int>(g.getSizeX()); cx++)
			{
				const double x = g.idx2x(cx), y = g.idx2y(cy);
				if (x >= x0 && x <= x1 && y >= y0 && y <= y1) g.setCell(cx, cy, v);
			}
	};
	fill(-0.3, -0.3, 6.8, 5.3, 0.0f);  // solid block
	fill(0.0, 0.0, 6.0, 5.0, 1.0f);	// the room
	fill(6.0, 2.0, 6.5, 2.8, 1.0f);	// an alcove in the east wall
	fill(1.0, 3.5, 1.6, 4.2, 0.0f);	// L-shaped box
	fill(1.0, 3.5, 2.2, 3.8, 0.0f);
	fill(4.4, 1.1, 4.6, 1.3, 0.0f);	// pillar
	fill(2.5, 0.0, 3.0, 0.4, 0.0f);	// box on the south wall
	return g;
}

mrpt::obs::CObservation2DRangeScan::Ptr simulateOne(
	const COccupancyGridMap2D& world, const TPose2D& truth, uint32_t seed = 1)
{
	mrpt_gbaram::Trajectory t(1);
	t[0].t = 0;
	t[0].pose = truth;
	gbaram_test::ScanSimOptions so;
	so.beams = 541;
	so.aperture = mrpt::DEG2RAD(270.0);
	so.maxRange = 12.0;
	so.rangeNoiseStd = 0.01;
	so.seed = seed;
	so.threads = 1;
	return gbaram_test::simulateScans(world, t, so).at(0);
}

const TPose2D kTruth(2.6, 2.3, 0.35);
const TPose2D kOffset(0.15, -0.10, mrpt::DEG2RAD(4.0));

TPose2D offsetPose(const TPose2D& p, const TPose2D& d)
{
	return {p.x + d.x, p.y + d.y, mrpt::math::wrapToPi(p.phi + d.phi)};
}
double angDiff(double a, double b) { return std::abs(mrpt::math::wrapToPi(a - b)); }
}  // namespace

// ---------------------------------------------------- (a) convergence ----

TEST(SSGA, ConvergesOnAQuadraticBowl)
{
	const SSGA ga(bowlOptions());
	std::mt19937_64 rng(7);
	const SSGAResult r = ga.run(bowl, rng);
	EXPECT_NEAR(r.best.g[0], kBowlCentre[0], 0.005);
	EXPECT_NEAR(r.best.g[1], kBowlCentre[1], 0.005);
	EXPECT_NEAR(r.best.g[2], kBowlCentre[2], 0.005);
	EXPECT_NEAR(r.best.fitness, bowl(r.best.g), 1e-12);
	EXPECT_GT(r.best.fitness, -0.01);
	// Budget: the initial population plus every offspring.
	EXPECT_EQ(r.evaluations, 40u + 4000u);
	EXPECT_EQ(r.generations, 1000u);
	EXPECT_FALSE(r.converged);	// stall rule off
}

TEST(SSGA, StallRuleStopsEarly)
{
	auto o = bowlOptions();
	o.stall_generations = 5;
	o.max_offspring = 100000;
	// A flat fitness: nothing ever improves, so it stops after 5 generations.
	const SSGA ga(o);
	std::mt19937_64 rng(3);
	const SSGAResult r = ga.run([](const Gene&) { return 1.0; }, rng);
	EXPECT_TRUE(r.converged);
	EXPECT_EQ(r.generations, 5u);
	EXPECT_EQ(r.evaluations, 40u + 5u * 4u);
	// The zero gene (the prediction) is individual 0 and stays the best.
	EXPECT_DOUBLE_EQ(r.best.g[0], 0.0);
	EXPECT_DOUBLE_EQ(r.best.g[1], 0.0);
	EXPECT_DOUBLE_EQ(r.best.g[2], 0.0);
}

TEST(SSGA, SeedsEnterTheInitialPopulation)
{
	// A needle: only the exact seed gene scores; the GA must keep it.
	auto o = bowlOptions();
	o.max_offspring = 40;
	const Gene needle{0.3, -0.2, 0.1};
	const SSGA ga(o);
	std::mt19937_64 rng(5);
	const SSGAResult r = ga.run(
		[&](const Gene& g) { return g == needle ? 10.0 : 0.0; }, rng, {needle});
	EXPECT_EQ(r.best.g, needle);
	EXPECT_DOUBLE_EQ(r.best.fitness, 10.0);
}

TEST(SSGA, CovarianceIsPositiveDefiniteAndShrinksWithConvergence)
{
	const SSGA ga(bowlOptions());
	std::mt19937_64 rng(11);
	const SSGAResult r = ga.run(bowl, rng);
	for (int i = 0; i < 3; i++) EXPECT_GT(r.cov(i, i), 0.0);
	EXPECT_GT(r.cov.det(), 0.0);
	// Converged: the better half sits within a few mm of the optimum, much
	// tighter than the initial spread (0.1 m, 0.08 rad).
	EXPECT_LT(std::sqrt(r.cov(0, 0)), 0.03);
	EXPECT_LT(std::sqrt(r.cov(2, 2)), 0.03);
}

// -------------------------------------------------- (b) determinism ----

TEST(SSGA, SameSeedSameRunDifferentSeedSameOptimum)
{
	auto o = bowlOptions();
	const SSGA ga(o);
	auto runRecording = [&](uint64_t seed, std::vector<Gene>& seen) {
		std::mt19937_64 rng(seed);
		return ga.run(
			[&](const Gene& g) {
				seen.push_back(g);
				return bowl(g);
			},
			rng);
	};
	std::vector<Gene> a, b, c;
	const SSGAResult ra = runRecording(42, a);
	const SSGAResult rb = runRecording(42, b);
	const SSGAResult rc = runRecording(43, c);
	ASSERT_EQ(a.size(), b.size());
	EXPECT_EQ(a, b);
	EXPECT_EQ(ra.best.g, rb.best.g);
	EXPECT_DOUBLE_EQ(ra.best.fitness, rb.best.fitness);
	EXPECT_EQ(ra.evaluations, rb.evaluations);

	// Another seed: another sequence of candidates (the first one is the
	// zero gene in both), the same optimum.
	ASSERT_EQ(a.size(), c.size());
	EXPECT_EQ(a[0], c[0]);
	EXPECT_NE(a[1], c[1]);
	EXPECT_NE(a, c);
	for (int h = 0; h < 3; h++)
	{
		EXPECT_NEAR(rc.best.g[h], kBowlCentre[h], 0.005) << h;
		EXPECT_NEAR(rc.best.g[h], ra.best.g[h], 0.01) << h;
	}
}

// --------------------------------------------------------- (eq. 5) ----

TEST(SSGA, AdaptiveMutationScaleGrowsWithRelativeBadness)
{
	// Three individuals whose fitness never changes: the zero gene (f = 1,
	// the best), A (f = 0.5, relative badness 0.5) and B (f = 0, the worst,
	// relative badness 1). Every child scores -1 and is discarded, so the
	// population stays put. With crossover_best_prob = 0 a child is its
	// parent k plus the eq. 5 mutation
	//   (alpha * (f_max - f_k) / (f_max - f_min) + beta) * N(0, 1),
	// and the parents sit far apart, so each child's parent is known.
	TSSGAOptions o;
	o.population = 3;
	o.offspring_per_generation = 3;
	o.max_offspring = 6000;
	o.stall_generations = 0;
	o.crossover_best_prob = 0.0;
	o.alpha_xy = 1.0;
	o.beta_xy = 0.01;
	o.alpha_phi = 0.2;
	o.beta_phi = 0.002;
	const Gene zero{0, 0, 0}, A{100, 100, 10}, B{-100, 200, -10};
	std::vector<Gene> children;
	const GeneFitness f = [&](const Gene& g) {
		if (g == zero) return 1.0;
		if (g == A) return 0.5;
		if (g == B) return 0.0;
		children.push_back(g);
		return -1.0;
	};
	const SSGA ga(o);
	std::mt19937_64 rng(2024);
	ga.run(f, rng, {A, B});
	ASSERT_EQ(children.size(), 6000u);

	const Gene parents[3] = {zero, A, B};
	double sumXY[3] = {0, 0, 0}, sumPhi[3] = {0, 0, 0};
	int n[3] = {0, 0, 0};
	for (const auto& c : children)
	{
		int k = 0;
		double bestD = 1e18;
		for (int p = 0; p < 3; p++)
		{
			const double d = std::hypot(c[0] - parents[p][0], c[1] - parents[p][1]);
			if (d < bestD)
			{
				bestD = d;
				k = p;
			}
		}
		for (int h = 0; h < 2; h++)
			sumXY[k] += (c[h] - parents[k][h]) * (c[h] - parents[k][h]);
		sumPhi[k] += (c[2] - parents[k][2]) * (c[2] - parents[k][2]);
		n[k]++;
	}
	const double rel[3] = {0.0, 0.5, 1.0};
	for (int k = 0; k < 3; k++)
	{
		ASSERT_GT(n[k], 1500) << k;	 // parents are drawn uniformly
		const double rmsXY = std::sqrt(sumXY[k] / (2.0 * n[k]));
		const double rmsPhi = std::sqrt(sumPhi[k] / n[k]);
		const double expXY = o.alpha_xy * rel[k] + o.beta_xy;
		const double expPhi = o.alpha_phi * rel[k] + o.beta_phi;
		EXPECT_NEAR(rmsXY, expXY, 0.06 * expXY) << "parent " << k;
		EXPECT_NEAR(rmsPhi, expPhi, 0.08 * expPhi) << "parent " << k;
	}
}

// ------------------------------------------------- (e) option checks ----

TEST(SSGAOptions, ValidateRejectsOutOfRangeValues)
{
	auto expectBad = [](TSSGAOptions o, const std::string& key) {
		try
		{
			o.validate();
			ADD_FAILURE() << "no exception for " << key;
		}
		catch (const std::invalid_argument& e)
		{
			EXPECT_NE(std::string(e.what()).find(key), std::string::npos)
				<< e.what() << " should name " << key;
		}
	};
	TSSGAOptions ok;
	EXPECT_NO_THROW(ok.validate());
	auto o = ok;
	o.population = 0;
	expectBad(o, "population");
	o = ok;
	o.population = 1;
	expectBad(o, "population");
	o = ok;
	o.population = 2;
	EXPECT_NO_THROW(o.validate());
	o = ok;
	o.offspring_per_generation = 0;
	expectBad(o, "offspring_per_generation");
	o = ok;
	o.init_sigma_xy = -0.1;
	expectBad(o, "init_sigma_xy");
	o = ok;
	o.init_sigma_phi = -0.1;
	expectBad(o, "init_sigma_phi");
	o = ok;
	o.alpha_xy = -1e-3;
	expectBad(o, "alpha_xy");
	o = ok;
	o.beta_xy = -1e-3;
	expectBad(o, "beta_xy");
	o = ok;
	o.alpha_phi = -1e-3;
	expectBad(o, "alpha_phi");
	o = ok;
	o.beta_phi = -1e-3;
	expectBad(o, "beta_phi");
	o = ok;
	o.init_sigma_xy = std::nan("");
	expectBad(o, "init_sigma_xy");
	o = ok;
	o.crossover_best_prob = 1.5;
	expectBad(o, "crossover_best_prob");
}

TEST(SSGAOptions, LoadFromConfigRejectsPopulationZero)
{
	mrpt::config::CConfigFileMemory cfg(
		"[SSGA]\n"
		"population = 0\n");
	TSSGAOptions o;
	try
	{
		o.loadFromConfigFile(cfg, "SSGA");
		FAIL() << "population = 0 accepted";
	}
	catch (const std::invalid_argument& e)
	{
		EXPECT_NE(std::string(e.what()).find("population"), std::string::npos)
			<< e.what();
	}
}

TEST(SSGAOptions, LoadFromConfigReadsValuesAndDegrees)
{
	mrpt::config::CConfigFileMemory cfg(
		"[SSGA]\n"
		"population = 123\n"
		"offspring_per_generation = 7\n"
		"max_offspring = 700\n"
		"init_sigma_xy = 0.3\n"
		"init_sigma_phi_deg = 90\n"
		"alpha_phi_deg = 180\n");
	TSSGAOptions o;
	o.loadFromConfigFile(cfg, "SSGA");
	EXPECT_EQ(o.population, 123u);
	EXPECT_EQ(o.offspring_per_generation, 7u);
	EXPECT_EQ(o.max_offspring, 700u);
	EXPECT_DOUBLE_EQ(o.init_sigma_xy, 0.3);
	EXPECT_NEAR(o.init_sigma_phi, M_PI / 2, 1e-12);
	EXPECT_NEAR(o.alpha_phi, M_PI, 1e-12);
	// Keys not in the file keep their defaults.
	EXPECT_DOUBLE_EQ(o.beta_xy, TSSGAOptions().beta_xy);
}

TEST(SSGAOptions, PaperPreset)
{
	const auto p = TSSGAOptions::paperPreset();
	EXPECT_EQ(p.population, 1000u);
	EXPECT_EQ(p.max_offspring, 500u);
	EXPECT_NO_THROW(p.validate());
}

// -------------------------------------- (c) scan matching in a room ----

TEST(ScanMatcher, RecoversPoseInSimulatedRoom)
{
	// A 2 cm world: the simulated beams end on the near face of a wall cell
	// while the match field peaks at the cell centre, a bias of up to half
	// a cell; at 2 cm it stays well inside the 2 cm tolerance.
	const auto world = makeRoom(0.02f);
	const auto scan = simulateOne(world, kTruth);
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
	const auto world = makeRoom();
	const auto scan = simulateOne(world, kTruth);
	const ScanBeams beams = makeScanBeams(*scan);

	TGridOptions go;
	go.fitness = FitnessMode::Paper;
	GridMapper map(go);
	map.setGrid(world);

	TSSGAOptions ga;
	ga.population = 1000;
	ga.offspring_per_generation = 10;
	ga.max_offspring = 3000;
	ga.stall_generations = 0;
	TMatcherOptions mo;
	mo.refine = false;
	const ScanMatcher matcher(ga, mo);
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
					pred.x + 0.02 * ix, pred.y + 0.02 * iy,
					pred.phi + mrpt::DEG2RAD(0.5 * ia));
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
	const auto world = makeRoom();
	const auto scan = simulateOne(world, kTruth, 3);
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

	TSSGAOptions ga;
	ga.population = 1000;
	ga.offspring_per_generation = 10;
	ga.max_offspring = 3000;
	ga.stall_generations = 0;
	TMatcherOptions mo;
	mo.refine = false;
	mo.recovery_score = 0;
	const ScanMatcher matcher(ga, mo);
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
