/* mrpt_gbaram — internal: the arithmetic shared by the BayesianARAM
 * sources (competition and learning): constants, log-sum-exp and the
 * mixture of the channel posteriors (eqs. 9-10, 12). */
#pragma once

#include <mrpt_gbaram/topology/BayesianARAM.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace mrpt_gbaram::aram_detail
{
constexpr double kLog2Pi = 1.8378770664093454836;  // log(2 pi)
constexpr double kLn2 = 0.69314718055994530942;
/** exp() of anything below this is 0 in double: skip the call. */
constexpr double kExpUnderflow = -746.0;

/** log(sum_j exp(v_j)) over the active entries (all if active empty). */
inline double logSumExp(const std::vector<double>& v, const std::vector<char>* active)
{
	const std::size_t n = v.size();
	double mx = -std::numeric_limits<double>::infinity();
	for (std::size_t j = 0; j < n; j++)
		if ((!active || (*active)[j]) && v[j] > mx) mx = v[j];
	if (!std::isfinite(mx)) return mx;
	double s = 0;
	for (std::size_t j = 0; j < n; j++)
		if ((!active || (*active)[j]) && v[j] - mx > kExpUnderflow) s += std::exp(v[j] - mx);
	return mx + std::log(s);
}

/** Eqs. 9-10: M_j = sum_k alpha_k exp(lp_kj - log Z_k) over active nodes
 * (inactive get -1). Returns the argmax (eq. 12). */
inline std::size_t mixPosteriors(
	const std::vector<std::vector<double>>& lp, const std::vector<double>& log_z,
	const std::vector<ARAMChannelSpec>& ch, const std::vector<char>* active, std::vector<double>& M)
{
	const std::size_t n = lp.empty() ? 0 : lp[0].size();
	M.assign(n, 0.0);
	for (std::size_t k = 0; k < lp.size(); k++)
	{
		const double a = ch[k].alpha;
		const double lz = log_z[k];
		const double* l = lp[k].data();
		if (!std::isfinite(lz)) continue;  // all -inf: channel says nothing
		for (std::size_t j = 0; j < n; j++)
			if (l[j] - lz > kExpUnderflow) M[j] += a * std::exp(l[j] - lz);
	}
	std::size_t best = 0;
	double bestM = -2;
	for (std::size_t j = 0; j < n; j++)
	{
		if (active && !(*active)[j])
		{
			M[j] = -1;
			continue;
		}
		if (M[j] > bestM)
		{
			bestM = M[j];
			best = j;
		}
	}
	return best;
}

}  // namespace mrpt_gbaram::aram_detail
