#include <mrpt/config/CConfigFileBase.h>
#include "OptionRead.h"
#include <mrpt/core/bits_math.h>
#include <mrpt/core/format.h>
#include <mrpt/math/CMatrixFixed.h>
#include <mrpt/math/wrap2pi.h>
#include "metric/DynamicBeams.h"
#include "metric/Fitness.h"
#include <mrpt_gbaram/metric/ScanMatcher.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mrpt_gbaram
{
void TMatcherOptions::loadFromConfigFile(
	const mrpt::config::CConfigFileBase& c, const std::string& s)
{
	refine = c.read_bool(s, "refine", refine);
	refine_iterations = options::readWhole(c, s, "refine_iterations", refine_iterations);
	recovery_score = options::readNumber(c, s, "recovery_score", recovery_score);
	recovery_spread_xy = options::readNumber(c, s, "recovery_spread_xy", recovery_spread_xy);
	recovery_spread_phi = options::readNumber(c, s, "recovery_spread_phi", recovery_spread_phi);
	ga_decimation = options::readWhole(c, s, "ga_decimation", ga_decimation);
	ga_max_beams = options::readWhole(c, s, "ga_max_beams", ga_max_beams);
	prior_weight_xy = options::readNumber(c, s, "prior_weight_xy", prior_weight_xy);
	prior_weight_phi = options::readNumber(c, s, "prior_weight_phi", prior_weight_phi);
	odometry_prior_weight_xy = options::readNumber(
		c, s, "odometry_prior_weight_xy", odometry_prior_weight_xy);
	odometry_prior_weight_phi = options::readNumber(
		c, s, "odometry_prior_weight_phi", odometry_prior_weight_phi);
	seed_rotation_span = mrpt::DEG2RAD(
		options::readNumber(c, s, "seed_rotation_span_deg", mrpt::RAD2DEG(seed_rotation_span)));
	seed_rotation_step = mrpt::DEG2RAD(
		options::readNumber(c, s, "seed_rotation_step_deg", mrpt::RAD2DEG(seed_rotation_step)));
	dynamic_min_free = options::readNumber(c, s, "dynamic_min_free", dynamic_min_free);
	dynamic_margin = options::readNumber(c, s, "dynamic_margin", dynamic_margin);
	validate();
}

void TMatcherOptions::saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	const int np = mrpt::config::MRPT_SAVE_NAME_PADDING();
	const int vp = mrpt::config::MRPT_SAVE_VALUE_PADDING();
	c.write(
		s, "refine", refine, np, vp, "Gauss-Newton polish of the SSGA best on the bilinear field");
	c.write(s, "refine_iterations", refine_iterations, np, vp, "Maximum Gauss-Newton iterations");
	c.write(
		s, "recovery_score", recovery_score, np, vp,
		"Re-run the SSGA wider when fitness/beams is below this (0: never)");
	c.write(
		s, "recovery_spread_xy", recovery_spread_xy, np, vp,
		"Wide search: factor on init_sigma_xy");
	c.write(
		s, "recovery_spread_phi", recovery_spread_phi, np, vp,
		"Wide search: factor on init_sigma_phi_deg");
	c.write(s, "ga_decimation", ga_decimation, np, vp, "The SSGA scores every n-th beam (1: all)");
	c.write(
		s, "ga_max_beams", ga_max_beams, np, vp,
		"... and thins denser scans to about this many beams (0: no limit)");
	c.write(
		s, "prior_weight_xy", prior_weight_xy, np, vp,
		"Per-beam cost of straying from the prediction [1/m^2] (0: none)");
	c.write(
		s, "prior_weight_phi", prior_weight_phi, np, vp,
		"Per-beam cost of turning from the prediction [1/rad^2] (0: none)");
	c.write(
		s, "odometry_prior_weight_xy", odometry_prior_weight_xy, np, vp,
		"The same, when the prediction comes from odometry [1/m^2]");
	c.write(
		s, "odometry_prior_weight_phi", odometry_prior_weight_phi, np, vp,
		"The same, when the prediction comes from odometry [1/rad^2]");
	c.write(
		s, "seed_rotation_span_deg", mrpt::RAD2DEG(seed_rotation_span), np, vp,
		"Seed the population with rotations up to +-this [deg] (0: none)");
	c.write(
		s, "seed_rotation_step_deg", mrpt::RAD2DEG(seed_rotation_step), np, vp,
		"... in steps of this [deg]");
	c.write(
		s, "dynamic_min_free", dynamic_min_free, np, vp,
		"Beams ending where the map is this surely free are moving objects (0: off)");
	c.write(
		s, "dynamic_margin", dynamic_margin, np, vp,
		"... and every cell within this of the endpoint is [m]");
}

void TMatcherOptions::validate() const
{
	using options::requireIn;
	const std::string S = "MATCHER";
	const double deg = M_PI / 180;
	requireIn(S, "refine_iterations", refine_iterations, 0, 1000);
	requireIn(S, "recovery_score", recovery_score, 0, 1);
	requireIn(S, "recovery_spread_xy", recovery_spread_xy, 1, 1000);
	requireIn(S, "recovery_spread_phi", recovery_spread_phi, 1, 1000);
	// A scan has at most 10 000 beams (the readers' bound).
	requireIn(S, "ga_decimation", ga_decimation, 1, 10000);
	requireIn(S, "ga_max_beams", ga_max_beams, 0, 10000);
	// Per-beam costs; 1e9 / m^2 already pins the pose to the prediction.
	for (const auto& [key, v] :
		 {std::pair<const char*, double>{"prior_weight_xy", prior_weight_xy},
		  {"prior_weight_phi", prior_weight_phi},
		  {"odometry_prior_weight_xy", odometry_prior_weight_xy},
		  {"odometry_prior_weight_phi", odometry_prior_weight_phi}})
		requireIn(S, key, v, 0, 1e9);
	requireIn(S, "seed_rotation_span_deg", seed_rotation_span, 0, M_PI, "deg", deg);
	// The step: at least 0.01 deg, so a span of 180 deg gives at most
	// 36 000 rotated seeds (and the seed count fits an int).
	if (seed_rotation_span > 0)
		requireIn(S, "seed_rotation_step_deg", seed_rotation_step, 0.01 * deg, M_PI, "deg", deg);
	// A free probability of 0.5 is unknown space; 1 is never reached.
	if (dynamic_min_free != 0 && !(dynamic_min_free > 0.5 && dynamic_min_free < 1))
		throw std::invalid_argument(mrpt::format(
			"[MATCHER] dynamic_min_free: must be 0 (off) or in (0.5, 1), got %g",
			dynamic_min_free));
	requireIn(S, "dynamic_margin", dynamic_margin, 0, 2, "m");
}

namespace
{
/** The beams that are not on a moving object at `pose` (all of them when
 * dynamic_min_free is 0, or when more than half would go: then the map
 * does not explain the scan at `pose`, and the prediction is in doubt). */
ScanBeams staticBeams(
	const TMatcherOptions& o, const GridMapper& map, const ScanBeams& beams,
	const mrpt::math::TPose2D& pose, std::size_t& dropped)
{
	dropped = 0;
	if (o.dynamic_min_free <= 0) return beams;
	std::vector<uint8_t> flags;
	const int margin = static_cast<int>(std::lround(o.dynamic_margin / map.grid().getResolution()));
	const std::size_t n = flagDynamicBeams(
		map.grid(), beams, pose, o.dynamic_min_free, margin, flags);
	if (n == 0 || 2 * n > beams.size()) return beams;
	dropped = n;
	return keepUnflagged(beams, flags);
}

mrpt::math::TPose2D applyGene(const mrpt::math::TPose2D& p, const std::array<double, 3>& g)
{
	return {p.x + g[0], p.y + g[1], mrpt::math::wrapToPi(p.phi + g[2])};
}

/** The extra seeds as genes (corrections to the prediction) and, with
 * seed_rotation_span, turned copies of the prediction and of every seed. */
std::vector<std::array<double, 3>> seedGenesFor(
	const TMatcherOptions& o, const mrpt::math::TPose2D& predicted,
	const std::vector<mrpt::math::TPose2D>& seeds)
{
	std::vector<std::array<double, 3>> seedGenes;
	for (const auto& s : seeds)
		seedGenes.push_back(
			{s.x - predicted.x, s.y - predicted.y, mrpt::math::wrapToPi(s.phi - predicted.phi)});
	if (o.seed_rotation_span > 0)
	{
		const std::size_t base = seedGenes.size();
		const int k = static_cast<int>(o.seed_rotation_span / o.seed_rotation_step);
		for (int i = -k; i <= k; i++)
		{
			if (i == 0) continue;
			const double d = i * o.seed_rotation_step;
			seedGenes.push_back({0, 0, d});
			for (std::size_t j = 0; j < base; j++)
				seedGenes.push_back({seedGenes[j][0], seedGenes[j][1], seedGenes[j][2] + d});
		}
	}
	return seedGenes;
}

/** The Gauss-Newton system at p: H = sum J J^T and g = sum J r over the
 * beams, r_i = 1 - F(T(p) b_i), plus the motion-prior residuals
 * sqrt(n w) (p - pred), then H's diagonal damped (x 1.1 + 1e-9). */
void gaussNewtonSystem(
	const MatchField& field, const ScanBeams& b, const mrpt::math::TPose2D& p,
	const mrpt::math::TPose2D& pred, double wxy, double wphi, mrpt::math::CMatrixDouble33& H,
	double g[3])
{
	const double n = static_cast<double>(b.size());
	H.setZero();
	g[0] = g[1] = g[2] = 0;
	const double c = std::cos(p.phi), s = std::sin(p.phi);
	for (std::size_t i = 0; i < b.size(); i++)
	{
		const double lx = b.x[i], ly = b.y[i];
		const double wx = p.x + c * lx - s * ly;
		const double wy = p.y + s * lx + c * ly;
		double fx, fy;
		const double f = field.bilinear(wx, wy, fx, fy);
		const double J[3] = {fx, fy, fx * (-s * lx - c * ly) + fy * (c * lx - s * ly)};
		const double res = 1.0 - f;
		for (int a = 0; a < 3; a++)
		{
			g[a] += J[a] * res;
			for (int k = 0; k < 3; k++) H(a, k) += J[a] * J[k];
		}
	}
	const double wd[3] = {n * wxy, n * wxy, n * wphi};
	const double dp[3] = {p.x - pred.x, p.y - pred.y, mrpt::math::wrapToPi(p.phi - pred.phi)};
	for (int a = 0; a < 3; a++)
	{
		H(a, a) += wd[a];
		g[a] -= wd[a] * dp[a];
	}
	for (int a = 0; a < 3; a++) H(a, a) = H(a, a) * 1.1 + 1e-9;
}
}  // namespace

MatchResult ScanMatcher::match(
	const GridMapper& map, const ScanBeams& allBeams, const mrpt::math::TPose2D& predicted,
	std::mt19937_64& rng, const std::vector<mrpt::math::TPose2D>& seeds, bool odometryPrediction,
	double priorScale) const
{
	MatchResult r;
	r.pose = r.predicted = predicted;
	r.cov.setDiagonal(1.0);
	if (allBeams.empty()) return r;
	const ScanBeams beams = staticBeams(opts_, map, allBeams, predicted, r.dynamic_beams);

	std::size_t step = opts_.ga_decimation;
	if (opts_.ga_max_beams > 0)
		step = std::max<std::size_t>(
			step, (beams.size() + opts_.ga_max_beams - 1) / opts_.ga_max_beams);
	const ScanBeams gaBeams = beams.decimated(step);
	const double nGa = static_cast<double>(gaBeams.size());
	const double wxy = priorScale *
		(odometryPrediction ? opts_.odometry_prior_weight_xy : opts_.prior_weight_xy);
	const double wphi = priorScale *
		(odometryPrediction ? opts_.odometry_prior_weight_phi : opts_.prior_weight_phi);
	const GeneFitness fit = [&](const std::array<double, 3>& g) {
		return map.fitness(gaBeams, applyGene(predicted, g)) -
			nGa * (wxy * (g[0] * g[0] + g[1] * g[1]) + wphi * g[2] * g[2]);
	};
	std::vector<std::array<double, 3>> seedGenes = seedGenesFor(opts_, predicted, seeds);

	SSGAResult ga = ga_.run(fit, rng, seedGenes);
	r.evaluations = ga.evaluations;
	r.generations = ga.generations;
	const double n = static_cast<double>(gaBeams.size());
	if (opts_.recovery_score > 0 && ga.best.fitness / n < opts_.recovery_score)
	{
		// Poor fit: search again, wider, keeping the better of the two.
		seedGenes.push_back(ga.best.g);
		SSGAResult wide = ga_.run(
			fit, rng, seedGenes, opts_.recovery_spread_xy, opts_.recovery_spread_phi);
		r.evaluations += wide.evaluations;
		r.generations += wide.generations;
		r.recovered = true;
		if (wide.best.fitness > ga.best.fitness) ga = wide;
	}
	r.pose = applyGene(predicted, ga.best.g);
	r.cov = ga.cov;
	r.population.reserve(ga.population.size());
	for (const auto& ind : ga.population)
		r.population.push_back({applyGene(predicted, ind.g), ind.fitness});

	if (opts_.refine && map.options().fitness == FitnessMode::Field)
	{
		const auto refined = refine(map.field(), beams, r.pose, predicted, wxy, wphi);
		r.refined = refined != r.pose;
		r.pose = refined;
	}
	r.fitness = map.fitness(beams, r.pose);
	r.score = r.fitness / static_cast<double>(beams.size());
	return r;
}

double ScanMatcher::translationConditioning(
	const MatchField& field, const ScanBeams& b, const mrpt::math::TPose2D& p)
{
	const double c = std::cos(p.phi), s = std::sin(p.phi);
	double a = 0, bb = 0, d = 0;  // [a b; b d] = sum g g^T
	for (std::size_t i = 0; i < b.size(); i++)
	{
		double gx, gy;
		field.bilinear(p.x + c * b.x[i] - s * b.y[i], p.y + s * b.x[i] + c * b.y[i], gx, gy);
		a += gx * gx;
		bb += gx * gy;
		d += gy * gy;
	}
	const double tr = a + d, det = a * d - bb * bb;
	const double disc = std::sqrt(std::max(0.0, tr * tr / 4 - det));
	const double l1 = tr / 2 + disc, l2 = tr / 2 - disc;
	return l1 > 0 ? std::max(0.0, l2) / l1 : 0.0;
}

double ScanMatcher::priorCost(
	const mrpt::math::TPose2D& p, const mrpt::math::TPose2D& pred, double wxy, double wphi)
{
	const double dx = p.x - pred.x, dy = p.y - pred.y;
	const double dphi = mrpt::math::wrapToPi(p.phi - pred.phi);
	return wxy * (dx * dx + dy * dy) + wphi * dphi * dphi;
}

mrpt::math::TPose2D ScanMatcher::refine(
	const MatchField& field, const ScanBeams& b, const mrpt::math::TPose2D& start,
	const mrpt::math::TPose2D& pred, double wxy, double wphi) const
{
	// Gauss-Newton on r_i = 1 - F(T(p) b_i), F the bilinear match field
	// (Hector-style), plus the motion-prior residuals. A step is kept only
	// if the objective (summed field minus prior cost) grows.
	mrpt::math::TPose2D p = start;
	double gradDummy[3];
	const double n = static_cast<double>(b.size());
	auto objective = [&](const mrpt::math::TPose2D& q) {
		return fitnessFieldWithGradient(field, b, q, gradDummy) - n * priorCost(q, pred, wxy, wphi);
	};
	double best = objective(p);
	for (unsigned it = 0; it < opts_.refine_iterations; it++)
	{
		mrpt::math::CMatrixDouble33 H;
		double g[3];
		gaussNewtonSystem(field, b, p, pred, wxy, wphi, H, g);
		if (std::abs(H.det()) < 1e-18) break;
		const auto Hi = H.inverse_LLt();
		double d[3];
		for (int a = 0; a < 3; a++) d[a] = Hi(a, 0) * g[0] + Hi(a, 1) * g[1] + Hi(a, 2) * g[2];
		// Step halving: the bilinear field is only piecewise smooth, and a
		// full Gauss-Newton step can overshoot a peak it should reach.
		bool improved = false;
		mrpt::math::TPose2D cand;
		for (int h = 0; h < 4 && !improved; h++)
		{
			const double k = std::ldexp(1.0, -h);
			cand = {p.x + k * d[0], p.y + k * d[1], mrpt::math::wrapToPi(p.phi + k * d[2])};
			const double f = objective(cand);
			if (f > best)
			{
				best = f;
				improved = true;
			}
		}
		if (!improved) break;
		p = cand;
		if (std::abs(d[0]) + std::abs(d[1]) < 1e-4 && std::abs(d[2]) < 1e-4) break;
	}
	return p;
}

}  // namespace mrpt_gbaram
