/* mrpt_gbaram — the steady-state genetic algorithm of the paper (§II.A).
 *
 * A gene is a correction g = (g_x, g_y, g_r) added to the predicted pose.
 * Each generation makes a few offspring by elitist crossover (a random
 * individual mixed gene by gene with the best one) and adaptive mutation
 * (eq. 5), and each offspring replaces the worst individual if it is
 * better. It stops when the best fitness has not improved for
 * `stall_generations` generations or when `max_offspring` (the paper's
 * lambda, offspring per scan) is spent. */
#pragma once

#include <mrpt/config/CLoadableOptions.h>
#include <mrpt/core/bits_math.h>
#include <mrpt/math/CMatrixFixed.h>
#include <mrpt/math/TPose2D.h>

#include <array>
#include <functional>
#include <random>
#include <vector>

namespace mrpt_gbaram
{
/** SSGA parameters. INI section [SSGA]; angles in degrees in the file. */
struct TSSGAOptions : public mrpt::config::CLoadableOptions
{
	/** Largest population and offspring budgets validate() accepts. */
	static constexpr unsigned kMaxPopulation = 100000;
	static constexpr unsigned kMaxOffspring = 1000000;
	/** Population size (the paper's mu = 1000 "parent candidates"). */
	unsigned population = 120;
	/** Offspring made per generation (steady state: a few). */
	unsigned offspring_per_generation = 6;
	/** Offspring budget per scan (the paper's lambda = 500). */
	unsigned max_offspring = 2000;
	/** Stop when the best has not improved for this many generations
	 * (0: never stop early, spend the whole budget). */
	unsigned stall_generations = 30;
	/** Initial spread of the population around the prediction [m], [rad]. */
	double init_sigma_xy = 0.10;
	double init_sigma_phi = mrpt::DEG2RAD(4.5);
	/** Eq. 5: sigma = alpha * (f_max - f_k) / (f_max - f_min) + beta, per
	 * translation [m] and rotation [rad]. */
	double alpha_xy = 0.05, beta_xy = 0.005;
	double alpha_phi = mrpt::DEG2RAD(2.5), beta_phi = mrpt::DEG2RAD(0.1);
	/** Probability that a gene of the child comes from the best individual
	 * in the elitist crossover. */
	double crossover_best_prob = 0.5;

	void loadFromConfigFile(const mrpt::config::CConfigFileBase& c, const std::string& s) override;
	void saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const override;
	/** Throws std::invalid_argument naming the key of an out-of-range value
	 * (every value has a lower and an upper bound). */
	void validate() const;
	/** The paper's values (mu = 1000, lambda = 500). */
	static TSSGAOptions paperPreset();
};

/** A candidate: gene and fitness. */
struct SSGAIndividual
{
	std::array<double, 3> g{0, 0, 0};  //!< (g_x [m], g_y [m], g_r [rad])
	double fitness = 0;
};

struct SSGAResult
{
	SSGAIndividual best;
	/** Covariance of the genes of the better half of the final population
	 * (x, y, phi), floored to keep it positive definite. */
	mrpt::math::CMatrixDouble33 cov;
	unsigned evaluations = 0;
	unsigned generations = 0;
	bool converged = false;	 //!< stopped by the stall rule, not the budget
	/** The final population (genes and fitness), for viewers. */
	std::vector<SSGAIndividual> population;
};

/** Fitness of a gene (a correction to the predicted pose). */
using GeneFitness = std::function<double(const std::array<double, 3>&)>;

class SSGA
{
   public:
	explicit SSGA(const TSSGAOptions& o = {}) : opts_(o) {}
	void setOptions(const TSSGAOptions& o) { opts_ = o; }
	const TSSGAOptions& options() const { return opts_; }

	/** Runs the GA for one scan. The first individual is the zero gene (the
	 * prediction itself); `seeds` are extra genes put in the initial
	 * population (e.g. other motion hypotheses). `spread` scales the
	 * initial sigmas (1: as configured). */
	SSGAResult run(
		const GeneFitness& fitness, std::mt19937_64& rng,
		const std::vector<std::array<double, 3>>& seeds = {}, double spread_xy = 1.0,
		double spread_phi = 1.0) const;

   private:
	TSSGAOptions opts_;
};

}  // namespace mrpt_gbaram
