/* Tests of the steady-state genetic algorithm (eq. 5) on analytic
 * fitnesses: convergence, determinism, the adaptive mutation scale, and its
 * options. The scan matcher built on it: test_scan_matcher.cpp. */
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt_gbaram/metric/SSGA.h>

#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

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
		for (int h = 0; h < 2; h++) sumXY[k] += (c[h] - parents[k][h]) * (c[h] - parents[k][h]);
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
		EXPECT_NE(std::string(e.what()).find("population"), std::string::npos) << e.what();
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
