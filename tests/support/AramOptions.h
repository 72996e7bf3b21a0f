/* gbaram_test — Bayesian ARAM options for the tests, one channel in a line. */
#pragma once

#include <mrpt_gbaram/topology/ARAMChannels.h>
#include <mrpt_gbaram/topology/BayesianARAM.h>

#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace gbaram_test
{
/** A channel with the given name, size, weight, S_MAX and initial variance. */
inline mrpt_gbaram::ARAMChannelSpec chan(
	const std::string& name, std::size_t dim, double alpha, double s_max, double sigma2_init = 0.01)
{
	mrpt_gbaram::ARAMChannelSpec s;
	s.name = name;
	s.dim = dim;
	s.alpha = alpha;
	s.s_max = s_max;
	s.sigma2_init = sigma2_init;
	return s;
}

/** Options with these channels and this variance floor ratio. */
inline mrpt_gbaram::TARAMOptions withChannels(
	std::vector<mrpt_gbaram::ARAMChannelSpec> ch, double floor_ratio = 1e-6)
{
	mrpt_gbaram::TARAMOptions o;
	o.channels = std::move(ch);
	o.var_floor_ratio = floor_ratio;
	return o;
}

/** Pose (3, theta circular) + laser (8), S_MAX,k = det of a fresh node
 * (sigma2_init^dim): a node takes an input only if its tentative covariance
 * is no bigger than a fresh node's. */
inline mrpt_gbaram::TARAMOptions poseLaser8()
{
	auto ch = mrpt_gbaram::paperChannels(8);
	ch[0].s_max = std::pow(0.01, 3);
	ch[1].s_max = std::pow(0.01, 8);
	return withChannels(ch, 0.01);
}

/** A laser channel input of 8 equal sectors. */
inline std::vector<double> laser8(double v)
{
	return std::vector<double>(8, v);
}

}  // namespace gbaram_test
