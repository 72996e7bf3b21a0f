#include <mrpt/config/CConfigFileBase.h>
#include "OptionRead.h"
#include <mrpt/core/bits_math.h>
#include <mrpt_gbaram/metric/SSGA.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace mrpt_gbaram
{
void TSSGAOptions::loadFromConfigFile(const mrpt::config::CConfigFileBase& c, const std::string& s)
{
	population = options::readWhole(c, s, "population", population);
	offspring_per_generation = options::readWhole(
		c, s, "offspring_per_generation", offspring_per_generation);
	max_offspring = options::readWhole(c, s, "max_offspring", max_offspring);
	stall_generations = options::readWhole(c, s, "stall_generations", stall_generations);
	init_sigma_xy = options::readNumber(c, s, "init_sigma_xy", init_sigma_xy);
	init_sigma_phi = mrpt::DEG2RAD(
		options::readNumber(c, s, "init_sigma_phi_deg", mrpt::RAD2DEG(init_sigma_phi)));
	alpha_xy = options::readNumber(c, s, "alpha_xy", alpha_xy);
	beta_xy = options::readNumber(c, s, "beta_xy", beta_xy);
	alpha_phi = mrpt::DEG2RAD(options::readNumber(c, s, "alpha_phi_deg", mrpt::RAD2DEG(alpha_phi)));
	beta_phi = mrpt::DEG2RAD(options::readNumber(c, s, "beta_phi_deg", mrpt::RAD2DEG(beta_phi)));
	crossover_best_prob = options::readNumber(c, s, "crossover_best_prob", crossover_best_prob);
	validate();
}

void TSSGAOptions::saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	const int np = mrpt::config::MRPT_SAVE_NAME_PADDING();
	const int vp = mrpt::config::MRPT_SAVE_VALUE_PADDING();
	c.write(
		s, "population", population, np, vp,
		"Population size (paper: mu = 1000 parent candidates)");
	c.write(
		s, "offspring_per_generation", offspring_per_generation, np, vp,
		"Offspring made per generation (steady state)");
	c.write(
		s, "max_offspring", max_offspring, np, vp,
		"Offspring budget per scan (paper: lambda = 500)");
	c.write(
		s, "stall_generations", stall_generations, np, vp,
		"Stop after this many generations without improvement (0: never)");
	c.write(
		s, "init_sigma_xy", init_sigma_xy, np, vp, "Initial population spread, translation [m]");
	c.write(
		s, "init_sigma_phi_deg", mrpt::RAD2DEG(init_sigma_phi), np, vp,
		"Initial population spread, rotation [deg]");
	c.write(s, "alpha_xy", alpha_xy, np, vp, "Eq. 5 coefficient, translation [m]");
	c.write(s, "beta_xy", beta_xy, np, vp, "Eq. 5 offset, translation [m]");
	c.write(
		s, "alpha_phi_deg", mrpt::RAD2DEG(alpha_phi), np, vp, "Eq. 5 coefficient, rotation [deg]");
	c.write(s, "beta_phi_deg", mrpt::RAD2DEG(beta_phi), np, vp, "Eq. 5 offset, rotation [deg]");
	c.write(
		s, "crossover_best_prob", crossover_best_prob, np, vp,
		"Elitist crossover: probability a gene comes from the best [0,1]");
}

void TSSGAOptions::validate() const
{
	// Upper bounds: far above any useful value, low enough that nothing
	// overflows and a scan's work stays bounded. A population of 100 000
	// individuals (32 bytes each) is 100 times the paper's mu = 1000; one
	// million offspring per scan is 2000 times its lambda = 500, i.e. a
	// few seconds per scan at most.
	using options::requireIn;
	const std::string S = "SSGA";
	const double deg = M_PI / 180;
	requireIn(S, "population", population, 2, kMaxPopulation);
	requireIn(S, "offspring_per_generation", offspring_per_generation, 1, kMaxOffspring);
	requireIn(S, "max_offspring", max_offspring, offspring_per_generation, kMaxOffspring);
	requireIn(S, "stall_generations", stall_generations, 0, kMaxOffspring);
	// Spreads: 1 km and a half turn are beyond any plausible correction.
	requireIn(S, "init_sigma_xy", init_sigma_xy, 0, 1000, "m");
	requireIn(S, "init_sigma_phi_deg", init_sigma_phi, 0, M_PI, "deg", deg);
	requireIn(S, "alpha_xy", alpha_xy, 0, 1000, "m");
	requireIn(S, "beta_xy", beta_xy, 0, 1000, "m");
	requireIn(S, "alpha_phi_deg", alpha_phi, 0, M_PI, "deg", deg);
	requireIn(S, "beta_phi_deg", beta_phi, 0, M_PI, "deg", deg);
	requireIn(S, "crossover_best_prob", crossover_best_prob, 0, 1);
}

TSSGAOptions TSSGAOptions::paperPreset()
{
	TSSGAOptions o;
	o.population = 1000;
	o.offspring_per_generation = 10;
	o.max_offspring = 500;
	o.stall_generations = 0;  // spend the paper's whole lambda
	return o;
}

namespace
{
using Population = std::vector<SSGAIndividual>;

bool lessFit(const SSGAIndividual& a, const SSGAIndividual& b)
{
	return a.fitness < b.fitness;
}

/** The working state of one run: the population, its best and the
 * fitness range of eq. 5. */
struct GaState
{
	Population pop;
	unsigned best = 0;
	double fmax = 0, fmin = 0;
};

/** The initial population: the zero gene (the prediction itself), the
 * seeds, then random genes around the prediction (sxy, sphi). */
void initialPopulation(
	GaState& st, const TSSGAOptions& o, const GeneFitness& fitness,
	const std::vector<std::array<double, 3>>& seeds, double sxy, double sphi, std::mt19937_64& rng,
	std::normal_distribution<double>& N01, SSGAResult& res)
{
	st.pop.resize(o.population);
	for (unsigned k = 0; k < o.population; k++)
	{
		auto& ind = st.pop[k];
		if (k == 0)
			ind.g = {0, 0, 0};
		else if (k <= seeds.size())
			ind.g = seeds[k - 1];
		else
			ind.g = {sxy * N01(rng), sxy * N01(rng), sphi * N01(rng)};
		ind.fitness = fitness(ind.g);
		res.evaluations++;
	}
	st.best = static_cast<unsigned>(
		std::max_element(st.pop.begin(), st.pop.end(), lessFit) - st.pop.begin());
	st.fmax = st.pop[st.best].fitness;
	st.fmin = std::min_element(st.pop.begin(), st.pop.end(), lessFit)->fitness;
}

/** One child: elitist crossover of a random individual k with the best,
 * then the adaptive mutation of eq. 5, scaled by how bad parent k is. */
SSGAIndividual makeChild(
	const GaState& st, const TSSGAOptions& o, std::mt19937_64& rng,
	std::normal_distribution<double>& N01, std::uniform_real_distribution<double>& U01,
	std::uniform_int_distribution<unsigned>& pick)
{
	const double alpha[3] = {o.alpha_xy, o.alpha_xy, o.alpha_phi};
	const double beta[3] = {o.beta_xy, o.beta_xy, o.beta_phi};
	const unsigned k = pick(rng);
	SSGAIndividual child;
	for (int h = 0; h < 3; h++)
		child.g[h] = (U01(rng) < o.crossover_best_prob) ? st.pop[st.best].g[h] : st.pop[k].g[h];
	const double rel = (st.fmax > st.fmin) ? (st.fmax - st.pop[k].fitness) / (st.fmax - st.fmin)
										   : 1.0;
	for (int h = 0; h < 3; h++) child.g[h] += (alpha[h] * rel + beta[h]) * N01(rng);
	return child;
}

/** Steady state: the child replaces the worst individual if it is better. */
void replaceWorst(GaState& st, const SSGAIndividual& child)
{
	auto& pop = st.pop;
	unsigned worst = 0;
	for (unsigned i = 1; i < pop.size(); i++)
		if (pop[i].fitness < pop[worst].fitness) worst = i;
	if (!(child.fitness > pop[worst].fitness)) return;
	pop[worst] = child;
	if (child.fitness > st.fmax)
	{
		st.fmax = child.fitness;
		st.best = worst;
	}
	st.fmin = pop[0].fitness;
	for (const auto& ind : pop) st.fmin = std::min(st.fmin, ind.fitness);
}

/** Covariance of the genes of the better half of the population (its
 * spread around where it converged), plus the floor of SSGAResult::cov. */
mrpt::math::CMatrixDouble33 betterHalfCovariance(const Population& pop, const TSSGAOptions& o)
{
	std::vector<unsigned> idx(pop.size());
	std::iota(idx.begin(), idx.end(), 0u);
	std::sort(idx.begin(), idx.end(), [&](unsigned a, unsigned b) {
		return pop[a].fitness > pop[b].fitness;
	});
	const std::size_t half = std::max<std::size_t>(2, idx.size() / 2);
	double mean[3] = {0, 0, 0};
	for (std::size_t i = 0; i < half; i++)
		for (int h = 0; h < 3; h++) mean[h] += pop[idx[i]].g[h] / half;
	mrpt::math::CMatrixDouble33 cov;
	cov.setZero();
	for (std::size_t i = 0; i < half; i++)
		for (int a = 0; a < 3; a++)
			for (int b = 0; b < 3; b++)
				cov(a, b) += (pop[idx[i]].g[a] - mean[a]) * (pop[idx[i]].g[b] - mean[b]) /
					(half - 1);
	const double floorVar[3] = {
		std::max(1e-6, o.beta_xy * o.beta_xy), std::max(1e-6, o.beta_xy * o.beta_xy),
		std::max(1e-8, o.beta_phi * o.beta_phi)};
	for (int h = 0; h < 3; h++) cov(h, h) += floorVar[h];
	return cov;
}
}  // namespace

SSGAResult SSGA::run(
	const GeneFitness& fitness, std::mt19937_64& rng,
	const std::vector<std::array<double, 3>>& seeds, double spread_xy, double spread_phi) const
{
	const auto& o = opts_;
	std::normal_distribution<double> N01(0.0, 1.0);
	std::uniform_real_distribution<double> U01(0.0, 1.0);
	std::uniform_int_distribution<unsigned> pick(0, o.population - 1);

	SSGAResult res;
	GaState st;
	initialPopulation(
		st, o, fitness, seeds, o.init_sigma_xy * spread_xy, o.init_sigma_phi * spread_phi, rng, N01,
		res);

	unsigned offspring = 0, stall = 0;
	while (offspring + o.offspring_per_generation <= o.max_offspring)
	{
		const double bestBefore = st.fmax;
		for (unsigned c = 0; c < o.offspring_per_generation; c++)
		{
			SSGAIndividual child = makeChild(st, o, rng, N01, U01, pick);
			child.fitness = fitness(child.g);
			res.evaluations++;
			offspring++;
			replaceWorst(st, child);
		}
		res.generations++;
		if (st.fmax > bestBefore)
			stall = 0;
		else if (o.stall_generations > 0 && ++stall >= o.stall_generations)
		{
			res.converged = true;
			break;
		}
	}
	res.best = st.pop[st.best];
	// The uncertainty CSSGAMatcher reports.
	res.cov = betterHalfCovariance(st.pop, o);
	res.population = std::move(st.pop);
	return res;
}

}  // namespace mrpt_gbaram
