/* mrpt_gbaram — Bayesian ARAM, the competition of eqs. 7-12 (the
 * log-domain posteriors of every node) and place recognition. See
 * BayesianARAM.h. */
#include "topology/ARAMMath.h"
#include "topology/AngleWrap.h"
#include <mrpt_gbaram/topology/BayesianARAM.h>

#include <cmath>
#include <stdexcept>

namespace mrpt_gbaram
{
using aram_detail::logSumExp;
using aram_detail::mixPosteriors;

void BayesianARAM::computeLogTerms(const ARAMInput& x, std::vector<std::vector<double>>& lp) const
{
	const std::size_t n = nodes_.size();
	const std::size_t K = cache_.size();
	const double log_sum_w = std::log(sum_w_);
	lp.resize(K);
	for (std::size_t k = 0; k < K; k++)
	{
		const auto& c = cache_[k];
		const std::size_t D = c.dim;
		const double* xk = x[k].data();
		const char* circ = c.circ.data();
		lp[k].resize(n);
		double* out = lp[k].data();
		for (std::size_t j = 0; j < n; j++)
		{
			const double* mu = c.mean.data() + j * D;
			const double* iv = c.inv_var.data() + j * D;
			// Mahalanobis term of eq. 11 (diagonal Sigma)
			double q = 0;
			if (!c.any_circ)
			{
				double q0 = 0, q1 = 0, q2 = 0, q3 = 0;	// independent chains
				std::size_t i = 0;
				for (; i + 4 <= D; i += 4)
				{
					const double d0 = xk[i] - mu[i], d1 = xk[i + 1] - mu[i + 1];
					const double d2 = xk[i + 2] - mu[i + 2], d3 = xk[i + 3] - mu[i + 3];
					q0 += d0 * d0 * iv[i];
					q1 += d1 * d1 * iv[i + 1];
					q2 += d2 * d2 * iv[i + 2];
					q3 += d3 * d3 * iv[i + 3];
				}
				for (; i < D; i++)
				{
					const double d = xk[i] - mu[i];
					q0 += d * d * iv[i];
				}
				q = (q0 + q1) + (q2 + q3);
			}
			else
			{
				for (std::size_t i = 0; i < D; i++)
				{
					double d = xk[i] - mu[i];
					if (circ[i]) d = wrapAngle(d);
					q += d * d * iv[i];
				}
			}
			// eq. 11 in the log domain, plus log P(w_j) (eq. 17)
			out[j] = -0.5 * (c.log_norm + c.sum_log_var[j] + q) + log_w_[j] - log_sum_w;
		}
	}
}

ARAMCompetition BayesianARAM::compete(const ARAMInput& x) const
{
	checkInput(x);
	ARAMCompetition r;
	const std::size_t K = cache_.size();
	r.log_posterior.assign(K, {});
	if (nodes_.empty()) return r;
	computeLogTerms(x, r.log_posterior);
	std::vector<double> lz(K);
	for (std::size_t k = 0; k < K; k++) lz[k] = logSumExp(r.log_posterior[k], nullptr);
	r.map = mixPosteriors(r.log_posterior, lz, opts_.channels, nullptr, r.M);
	for (std::size_t k = 0; k < K; k++)	 // eq. 10, log domain
		for (double& l : r.log_posterior[k]) l -= lz[k];
	return r;
}

std::size_t BayesianARAM::recognize(const ARAMInput& x) const
{
	if (nodes_.empty()) throw std::logic_error("BayesianARAM::recognize: there are no nodes");
	return compete(x).map;
}

}  // namespace mrpt_gbaram
