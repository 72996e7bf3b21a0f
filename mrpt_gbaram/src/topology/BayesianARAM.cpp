/* mrpt_gbaram — multi-channel Bayesian ARAM, paper §II.B eqs. 7-18: the
 * nodes and their per-channel caches, node creation and setNodes. The
 * options are in BayesianARAMOptions.cpp, the competition (eqs. 7-12) in
 * BayesianARAMRecognize.cpp, vigilance and learning (eqs. 13-18) in
 * BayesianARAMLearn.cpp. See BayesianARAM.h for the readings chosen. */
#include "topology/ARAMMath.h"
#include "topology/AngleWrap.h"
#include <mrpt_gbaram/topology/BayesianARAM.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace mrpt_gbaram
{
using aram_detail::kLog2Pi;

BayesianARAM::BayesianARAM(const TARAMOptions& o)
{
	setOptions(o);
}

void BayesianARAM::setOptions(const TARAMOptions& o)
{
	o.validate();
	opts_ = o;
	clear();
}

void BayesianARAM::clear()
{
	nodes_.clear();
	log_w_.clear();
	sum_w_ = 0;
	prev_.reset();
	rebuildCaches();
}

void BayesianARAM::rebuildCaches()
{
	const std::size_t K = opts_.channels.size();
	cache_.assign(K, ChannelCache());
	lp_.assign(K, {});
	log_z_.assign(K, 0.0);
	for (std::size_t k = 0; k < K; k++)
	{
		const auto& sp = opts_.channels[k];
		auto& c = cache_[k];
		c.dim = sp.dim;
		c.circ.assign(sp.dim, 0);
		for (std::size_t d = 0; d < sp.circular.size(); d++)
			if (sp.circular[d])
			{
				c.circ[d] = 1;
				c.any_circ = true;
			}
		c.log_norm = double(sp.dim) * kLog2Pi;
		c.log_s_max = std::log(sp.s_max);
		c.floor = opts_.var_floor_ratio * sp.sigma2_init;
	}
	log_w_.clear();
	for (const auto& n : nodes_) appendNodeCache(n);
}

void BayesianARAM::appendNodeCache(const ARAMNode& n)
{
	for (std::size_t k = 0; k < cache_.size(); k++)
	{
		auto& c = cache_[k];
		const auto& g = n.channels[k];
		double slv = 0;
		for (std::size_t d = 0; d < c.dim; d++)
		{
			c.mean.push_back(g.mean[d]);
			c.var.push_back(g.var[d]);
			c.inv_var.push_back(1.0 / g.var[d]);
			slv += std::log(g.var[d]);
		}
		c.sum_log_var.push_back(slv);
	}
	log_w_.push_back(std::log(n.N - 1 + opts_.prior_init));
}

void BayesianARAM::updateNodeCache(std::size_t j)
{
	const auto& n = nodes_[j];
	for (std::size_t k = 0; k < cache_.size(); k++)
	{
		auto& c = cache_[k];
		const auto& g = n.channels[k];
		double slv = 0;
		for (std::size_t d = 0; d < c.dim; d++)
		{
			c.mean[j * c.dim + d] = g.mean[d];
			c.var[j * c.dim + d] = g.var[d];
			c.inv_var[j * c.dim + d] = 1.0 / g.var[d];
			slv += std::log(g.var[d]);
		}
		c.sum_log_var[j] = slv;
	}
	log_w_[j] = std::log(n.N - 1 + opts_.prior_init);
}

void BayesianARAM::refreshPriors()
{
	// Eq. 17 for every node, so that the priors always sum to 1:
	// P(w_j) = w_j / sum_l w_l, w_j = N_j - 1 + P_init (= N_j for P_init = 1).
	sum_w_ = 0;
	for (const auto& n : nodes_) sum_w_ += n.N - 1 + opts_.prior_init;
	for (auto& n : nodes_) n.prior = (n.N - 1 + opts_.prior_init) / sum_w_;
}

void BayesianARAM::checkInput(const ARAMInput& x) const
{
	const auto& ch = opts_.channels;
	if (ch.empty())
		throw std::logic_error("BayesianARAM: no channels (setOptions() was not called)");
	if (x.size() != ch.size())
		throw std::invalid_argument(
			"BayesianARAM: input has " + std::to_string(x.size()) + " channels, expected " +
			std::to_string(ch.size()));
	for (std::size_t k = 0; k < ch.size(); k++)
	{
		if (x[k].size() != ch[k].dim)
			throw std::invalid_argument(
				"BayesianARAM: channel '" + ch[k].name + "' has " + std::to_string(x[k].size()) +
				" values, expected " + std::to_string(ch[k].dim));
		for (double v : x[k])
			if (!std::isfinite(v))
				throw std::invalid_argument(
					"BayesianARAM: channel '" + ch[k].name + "' has a non-finite value");
	}
}

std::size_t BayesianARAM::createNode(const ARAMInput& x)
{
	ARAMNode node;
	node.channels.resize(cache_.size());
	for (std::size_t k = 0; k < cache_.size(); k++)
	{
		auto& g = node.channels[k];
		g.mean = x[k];
		for (std::size_t i = 0; i < cache_[k].dim; i++)
			if (cache_[k].circ[i]) g.mean[i] = wrapAngle(g.mean[i]);
		g.var.assign(cache_[k].dim, opts_.channels[k].sigma2_init);
	}
	node.N = 1;
	nodes_.push_back(node);
	appendNodeCache(nodes_.back());
	refreshPriors();
	return nodes_.size() - 1;
}

void BayesianARAM::setNodes(std::vector<ARAMNode> nodes, std::optional<std::size_t> previous)
{
	const auto& ch = opts_.channels;
	for (std::size_t j = 0; j < nodes.size(); j++)
	{
		auto& n = nodes[j];
		const std::string where = "BayesianARAM::setNodes: node " + std::to_string(j);
		if (n.channels.size() != ch.size())
			throw std::invalid_argument(where + " has a wrong channel count");
		if (!(n.N >= 1 && std::isfinite(n.N)))
			throw std::invalid_argument(where + ": N must be >= 1");
		for (std::size_t k = 0; k < ch.size(); k++)
		{
			auto& g = n.channels[k];
			if (g.mean.size() != ch[k].dim || g.var.size() != ch[k].dim)
				throw std::invalid_argument(where + ", channel '" + ch[k].name + "': wrong length");
			for (std::size_t i = 0; i < ch[k].dim; i++)
			{
				if (!std::isfinite(g.mean[i]) || !(g.var[i] > 0 && std::isfinite(g.var[i])))
					throw std::invalid_argument(
						where + ", channel '" + ch[k].name + "': non-finite mean or variance <= 0");
				if (i < ch[k].circular.size() && ch[k].circular[i])
					g.mean[i] = wrapAngle(g.mean[i]);
			}
		}
	}
	if (previous && *previous >= nodes.size())
		throw std::invalid_argument("BayesianARAM::setNodes: previous winner out of range");
	nodes_ = std::move(nodes);
	prev_ = previous;
	rebuildCaches();
	refreshPriors();
}

}  // namespace mrpt_gbaram
