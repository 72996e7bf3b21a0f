/* mrpt_gbaram — Bayesian ARAM, Algorithm 2 on one input: the competition
 * (BayesianARAMRecognize.cpp), the vigilance search (eqs. 13-14) and the
 * learning of the winner (eqs. 15-18). See BayesianARAM.h. */
#include "topology/ARAMMath.h"
#include "topology/AngleWrap.h"
#include <mrpt_gbaram/topology/BayesianARAM.h>

#include <algorithm>
#include <cmath>

namespace mrpt_gbaram
{
using aram_detail::kLn2;
using aram_detail::logSumExp;
using aram_detail::mixPosteriors;

bool BayesianARAM::passesVigilance(std::size_t j, const ARAMInput& x) const
{
	// Eqs. 13-14 on the covariance node j would have after learning x
	// (eq. 15, then eq. 16 with the new mean, then the floor), per channel.
	const double N = nodes_[j].N;
	const double a = N / (N + 1), b = 1 / (N + 1);
	for (std::size_t k = 0; k < cache_.size(); k++)
	{
		const auto& c = cache_[k];
		if (!std::isfinite(c.log_s_max)) continue;	// S_MAX = inf: no test
		const std::size_t D = c.dim;
		const double* xk = x[k].data();
		const double* mu = c.mean.data() + j * D;
		const double* v = c.var.data() + j * D;
		// log det as a product, renormalized with frexp only when it leaves
		// [1e-100, 1e100] (no underflow, few transcendental calls); a
		// pathological factor (< 1e-200 or > 1e200) falls back to logs.
		double prod = 1;
		int ex = 0;
		bool exact = false;
		for (std::size_t i = 0; i < D; i++)
		{
			double d = xk[i] - mu[i];
			if (c.any_circ && c.circ[i]) d = wrapAngle(d);
			const double e = a * d;	 // x - mu_new (eq. 15)
			prod *= std::max(a * v[i] + b * e * e, c.floor);  // eq. 16
			if (prod < 1e-100 || prod > 1e100)
			{
				if (!(prod >= 1e-300 && prod <= 1e300))
				{
					exact = true;
					break;
				}
				int e2;
				prod = std::frexp(prod, &e2);
				ex += e2;
			}
		}
		double logdet = std::log(prod) + double(ex) * kLn2;	 // eq. 14
		if (exact)
		{
			logdet = 0;
			for (std::size_t i = 0; i < D; i++)
			{
				double d = xk[i] - mu[i];
				if (c.any_circ && c.circ[i]) d = wrapAngle(d);
				const double e = a * d;
				logdet += std::log(std::max(a * v[i] + b * e * e, c.floor));
			}
		}
		if (!(logdet <= c.log_s_max)) return false;	 // eq. 13
	}
	return true;
}

ARAMResult BayesianARAM::learn(const ARAMInput& x)
{
	checkInput(x);
	ARAMResult r;
	r.previous_winner = prev_;
	const std::size_t K = cache_.size();
	if (nodes_.empty())	 // Algorithm 2: the first perception makes the first node
	{
		r.winner = createNode(x);
		r.created = true;
		prev_ = r.winner;
		return r;
	}

	// 1) Competition (eqs. 7-12) over all nodes.
	computeLogTerms(x, lp_);
	for (std::size_t k = 0; k < K; k++) log_z_[k] = logSumExp(lp_[k], nullptr);
	const std::size_t J = mixPosteriors(lp_, log_z_, opts_.channels, nullptr, M_);
	r.posterior = M_;

	// 2) Vigilance and search.
	const std::optional<std::size_t> winner = vigilanceSearch(J, x, r.tried);

	// 3) Learning (eqs. 15-18), or a new node.
	if (winner)
	{
		learnNode(*winner, x);
		r.winner = *winner;
	}
	else
	{
		r.winner = createNode(x);
		r.created = true;
	}
	prev_ = r.winner;
	return r;
}

std::optional<std::size_t> BayesianARAM::vigilanceSearch(
	std::size_t J, const ARAMInput& x, std::size_t& tried)
{
	// Usually the MAP node passes. If not, the test is run on all nodes at
	// once (it does not depend on the ranking); when none passes the
	// outcome is known, otherwise the failed winner leaves the competition,
	// the posteriors of eq. 10 are renormalized over the remaining nodes and
	// the next winner is tried.
	const std::size_t n = nodes_.size();
	const std::size_t K = cache_.size();
	tried = 1;
	if (passesVigilance(J, x)) return J;
	pass_.assign(n, 0);
	bool any_pass = false;
	for (std::size_t j = 0; j < n; j++)
		if (j != J && passesVigilance(j, x))
		{
			pass_[j] = 1;
			any_pass = true;
		}
	if (!any_pass)
	{
		tried = n;
		return std::nullopt;
	}
	active_.assign(n, 1);
	while (!pass_[J])
	{
		active_[J] = 0;	 // reset: J leaves the competition
		for (std::size_t k = 0; k < K; k++) log_z_[k] = logSumExp(lp_[k], &active_);
		J = mixPosteriors(lp_, log_z_, opts_.channels, &active_, M_);
		tried++;
	}
	return J;
}

void BayesianARAM::learnNode(std::size_t J, const ARAMInput& x)
{
	auto& node = nodes_[J];
	const double N = node.N;
	const double a = N / (N + 1), b = 1 / (N + 1);
	for (std::size_t k = 0; k < cache_.size(); k++)
	{
		const auto& c = cache_[k];
		auto& g = node.channels[k];
		for (std::size_t i = 0; i < c.dim; i++)
		{
			const bool circ = c.circ[i] != 0;
			double d = x[k][i] - g.mean[i];
			if (circ) d = wrapAngle(d);
			// eq. 15: mu_new = N/(N+1) mu_old + 1/(N+1) x (circularly:
			// mu_old + wrapped difference / (N+1), wrapped)
			g.mean[i] = circ ? wrapAngle(g.mean[i] + b * d) : a * g.mean[i] + b * x[k][i];
			// eq. 16 with the NEW mean, diagonal part (the "* I")
			double e = x[k][i] - g.mean[i];
			if (circ) e = wrapAngle(e);
			g.var[i] = std::max(a * g.var[i] + b * e * e, c.floor);
		}
	}
	node.N = N + 1;	 // eq. 18
	updateNodeCache(J);
	refreshPriors();  // eq. 17
}

}  // namespace mrpt_gbaram
