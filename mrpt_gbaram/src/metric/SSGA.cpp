#include <mrpt/config/CConfigFileBase.h>
#include <mrpt/core/bits_math.h>
#include <mrpt_gbaram/metric/SSGA.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace mrpt_gbaram
{
void TSSGAOptions::loadFromConfigFile(
	const mrpt::config::CConfigFileBase& c, const std::string& s)
{
	population = c.read_uint64_t(s, "population", population);
	offspring_per_generation =
		c.read_uint64_t(s, "offspring_per_generation", offspring_per_generation);
	max_offspring = c.read_uint64_t(s, "max_offspring", max_offspring);
	stall_generations = c.read_uint64_t(s, "stall_generations", stall_generations);
	init_sigma_xy = c.read_double(s, "init_sigma_xy", init_sigma_xy);
	init_sigma_phi = mrpt::DEG2RAD(
		c.read_double(s, "init_sigma_phi_deg", mrpt::RAD2DEG(init_sigma_phi)));
	alpha_xy = c.read_double(s, "alpha_xy", alpha_xy);
	beta_xy = c.read_double(s, "beta_xy", beta_xy);
	alpha_phi =
		mrpt::DEG2RAD(c.read_double(s, "alpha_phi_deg", mrpt::RAD2DEG(alpha_phi)));
	beta_phi =
		mrpt::DEG2RAD(c.read_double(s, "beta_phi_deg", mrpt::RAD2DEG(beta_phi)));
	crossover_best_prob =
		c.read_double(s, "crossover_best_prob", crossover_best_prob);
	validate();
}

void TSSGAOptions::saveToConfigFile(
	mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	const int np = mrpt::config::MRPT_SAVE_NAME_PADDING();
	const int vp = mrpt::config::MRPT_SAVE_VALUE_PADDING();
	c.write(s, "population", population, np, vp,
			"Population size (paper: mu = 1000 parent candidates)");
	c.write(s, "offspring_per_generation", offspring_per_generation, np, vp,
			"Offspring made per generation (steady state)");
	c.write(s, "max_offspring", max_offspring, np, vp,
			"Offspring budget per scan (paper: lambda = 500)");
	c.write(s, "stall_generations", stall_generations, np, vp,
			"Stop after this many generations without improvement (0: never)");
	c.write(s, "init_sigma_xy", init_sigma_xy, np, vp,
			"Initial population spread, translation [m]");
	c.write(s, "init_sigma_phi_deg", mrpt::RAD2DEG(init_sigma_phi), np, vp,
			"Initial population spread, rotation [deg]");
	c.write(s, "alpha_xy", alpha_xy, np, vp, "Eq. 5 coefficient, translation [m]");
	c.write(s, "beta_xy", beta_xy, np, vp, "Eq. 5 offset, translation [m]");
	c.write(s, "alpha_phi_deg", mrpt::RAD2DEG(alpha_phi), np, vp,
			"Eq. 5 coefficient, rotation [deg]");
	c.write(s, "beta_phi_deg", mrpt::RAD2DEG(beta_phi), np, vp,
			"Eq. 5 offset, rotation [deg]");
	c.write(s, "crossover_best_prob", crossover_best_prob, np, vp,
			"Elitist crossover: probability a gene comes from the best [0,1]");
}

void TSSGAOptions::validate() const
{
	auto bad = [](const char* key, const std::string& why) {
		throw std::invalid_argument(
			std::string("[SSGA] ") + key + ": " + why);
	};
	if (population < 2) bad("population", "must be at least 2");
	if (offspring_per_generation < 1)
		bad("offspring_per_generation", "must be at least 1");
	if (max_offspring < offspring_per_generation)
		bad("max_offspring", "must be >= offspring_per_generation");
	if (!(init_sigma_xy >= 0)) bad("init_sigma_xy", "must be >= 0");
	if (!(init_sigma_phi >= 0)) bad("init_sigma_phi_deg", "must be >= 0");
	if (!(alpha_xy >= 0)) bad("alpha_xy", "must be >= 0");
	if (!(beta_xy >= 0)) bad("beta_xy", "must be >= 0");
	if (!(alpha_phi >= 0)) bad("alpha_phi_deg", "must be >= 0");
	if (!(beta_phi >= 0)) bad("beta_phi_deg", "must be >= 0");
	if (!(crossover_best_prob >= 0 && crossover_best_prob <= 1))
		bad("crossover_best_prob", "must be in [0, 1]");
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

SSGAResult SSGA::run(
	const GeneFitness& fitness, std::mt19937_64& rng,
	const std::vector<std::array<double, 3>>& seeds, double spread_xy,
	double spread_phi) const
{
	const auto& o = opts_;
	std::normal_distribution<double> N01(0.0, 1.0);
	std::uniform_real_distribution<double> U01(0.0, 1.0);
	std::uniform_int_distribution<unsigned> pick(0, o.population - 1);

	SSGAResult res;
	std::vector<SSGAIndividual> pop(o.population);
	const double sxy = o.init_sigma_xy * spread_xy;
	const double sphi = o.init_sigma_phi * spread_phi;
	for (unsigned k = 0; k < o.population; k++)
	{
		auto& ind = pop[k];
		if (k == 0)
			ind.g = {0, 0, 0};
		else if (k <= seeds.size())
			ind.g = seeds[k - 1];
		else
			ind.g = {sxy * N01(rng), sxy * N01(rng), sphi * N01(rng)};
		ind.fitness = fitness(ind.g);
		res.evaluations++;
	}

	auto bestIt = [&]() {
		return std::max_element(
			pop.begin(), pop.end(),
			[](const auto& a, const auto& b) { return a.fitness < b.fitness; });
	};
	unsigned best = static_cast<unsigned>(bestIt() - pop.begin());
	double fmax = pop[best].fitness;
	double fmin = std::min_element(pop.begin(), pop.end(), [](const auto& a,
																const auto& b) {
					  return a.fitness < b.fitness;
				  })->fitness;

	const double alpha[3] = {o.alpha_xy, o.alpha_xy, o.alpha_phi};
	const double beta[3] = {o.beta_xy, o.beta_xy, o.beta_phi};
	unsigned offspring = 0, stall = 0;
	while (offspring + o.offspring_per_generation <= o.max_offspring)
	{
		const double bestBefore = fmax;
		for (unsigned c = 0; c < o.offspring_per_generation; c++)
		{
			// Elitist crossover: a random individual k mixed with the best.
			const unsigned k = pick(rng);
			SSGAIndividual child;
			for (int h = 0; h < 3; h++)
				child.g[h] = (U01(rng) < o.crossover_best_prob) ? pop[best].g[h]
																: pop[k].g[h];
			// Adaptive mutation, eq. 5, scaled by how bad parent k is.
			const double rel =
				(fmax > fmin) ? (fmax - pop[k].fitness) / (fmax - fmin) : 1.0;
			for (int h = 0; h < 3; h++)
				child.g[h] += (alpha[h] * rel + beta[h]) * N01(rng);
			child.fitness = fitness(child.g);
			res.evaluations++;
			offspring++;

			// Steady state: the child replaces the worst if it is better.
			unsigned worst = 0;
			for (unsigned i = 1; i < o.population; i++)
				if (pop[i].fitness < pop[worst].fitness) worst = i;
			if (child.fitness > pop[worst].fitness)
			{
				pop[worst] = child;
				if (child.fitness > fmax)
				{
					fmax = child.fitness;
					best = worst;
				}
				fmin = pop[0].fitness;
				for (const auto& ind : pop) fmin = std::min(fmin, ind.fitness);
			}
		}
		res.generations++;
		if (fmax > bestBefore)
			stall = 0;
		else if (o.stall_generations > 0 && ++stall >= o.stall_generations)
		{
			res.converged = true;
			break;
		}
	}
	res.best = pop[best];

	// Covariance of the better half (the population's spread around where
	// it converged) — the uncertainty CSSGAMatcher reports.
	std::vector<unsigned> idx(pop.size());
	std::iota(idx.begin(), idx.end(), 0u);
	std::sort(idx.begin(), idx.end(), [&](unsigned a, unsigned b) {
		return pop[a].fitness > pop[b].fitness;
	});
	const std::size_t half = std::max<std::size_t>(2, idx.size() / 2);
	double mean[3] = {0, 0, 0};
	for (std::size_t i = 0; i < half; i++)
		for (int h = 0; h < 3; h++) mean[h] += pop[idx[i]].g[h] / half;
	res.cov.setZero();
	for (std::size_t i = 0; i < half; i++)
		for (int a = 0; a < 3; a++)
			for (int b = 0; b < 3; b++)
				res.cov(a, b) += (pop[idx[i]].g[a] - mean[a]) *
					(pop[idx[i]].g[b] - mean[b]) / (half - 1);
	const double floorVar[3] = {
		std::max(1e-6, o.beta_xy * o.beta_xy), std::max(1e-6, o.beta_xy * o.beta_xy),
		std::max(1e-8, o.beta_phi * o.beta_phi)};
	for (int h = 0; h < 3; h++) res.cov(h, h) += floorVar[h];
	return res;
}

}  // namespace mrpt_gbaram
