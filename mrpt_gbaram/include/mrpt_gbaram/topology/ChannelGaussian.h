/* mrpt_gbaram — one channel of a Bayesian ARAM node: a Gaussian with a
 * diagonal covariance (paper §II.B, eqs. 8, 11, 14). Shared by the ARAM
 * (BayesianARAM.h) and the topological map (TopologicalMap.h). */
#pragma once

#include <vector>

namespace mrpt_gbaram
{
struct ChannelGaussian
{
	std::vector<double> mean;  //!< mu_{j,k}
	std::vector<double> var;  //!< diagonal of Sigma_{j,k} (sigma^2 per dimension)

	bool operator==(const ChannelGaussian& o) const { return mean == o.mean && var == o.var; }
};

}  // namespace mrpt_gbaram
