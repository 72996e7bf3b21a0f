/* mrpt_gbaram — multi-channel Bayesian ARAM, paper §II.B eqs. 7-18. See
 * BayesianARAM.h for the readings chosen. */
#include <mrpt/config/CConfigFileBase.h>
#include <mrpt/core/format.h>
#include <mrpt_gbaram/topology/ARAMChannels.h>
#include <mrpt_gbaram/topology/BayesianARAM.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

namespace mrpt_gbaram
{
namespace
{
constexpr double kLog2Pi = 1.8378770664093454836;  // log(2 pi)
constexpr double kLn2 = 0.69314718055994530942;
/** exp() of anything below this is 0 in double: skip the call. */
constexpr double kExpUnderflow = -746.0;

/** Wraps an angle to (-pi, pi]. */
inline double wrapPi(double a)
{
	// The common case (both angles already in (-pi, pi]) without a libm call
	if (a > M_PI) a -= 2 * M_PI;
	else if (a <= -M_PI)
		a += 2 * M_PI;
	if (a > M_PI || a <= -M_PI)
	{
		a = std::remainder(a, 2 * M_PI);  // [-pi, pi]
		if (a <= -M_PI) a += 2 * M_PI;
	}
	return a;
}

std::string fmtDouble(double v) { return mrpt::format("%.17g", v); }

std::vector<std::string> splitWords(const std::string& s)
{
	std::string t = s;
	for (char& ch : t)
		if (ch == ',' || ch == '[' || ch == ']' || ch == ';') ch = ' ';
	std::istringstream is(t);
	std::vector<std::string> out;
	for (std::string w; is >> w;) out.push_back(w);
	return out;
}

/** log(sum_j exp(v_j)) over the active entries (all if active empty). */
double logSumExp(
	const std::vector<double>& v, const std::vector<char>* active)
{
	const std::size_t n = v.size();
	double mx = -std::numeric_limits<double>::infinity();
	for (std::size_t j = 0; j < n; j++)
		if ((!active || (*active)[j]) && v[j] > mx) mx = v[j];
	if (!std::isfinite(mx)) return mx;
	double s = 0;
	for (std::size_t j = 0; j < n; j++)
		if ((!active || (*active)[j]) && v[j] - mx > kExpUnderflow)
			s += std::exp(v[j] - mx);
	return mx + std::log(s);
}

/** Eqs. 9-10: M_j = sum_k alpha_k exp(lp_kj - log Z_k) over active nodes
 * (inactive get -1). Returns the argmax (eq. 12). */
std::size_t mixPosteriors(
	const std::vector<std::vector<double>>& lp,
	const std::vector<double>& log_z, const std::vector<ARAMChannelSpec>& ch,
	const std::vector<char>* active, std::vector<double>& M)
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
}  // namespace

// ---------------------------------------------------------------------------
// Options
// ---------------------------------------------------------------------------
bool ARAMChannelSpec::operator==(const ARAMChannelSpec& o) const
{
	return name == o.name && dim == o.dim && alpha == o.alpha &&
		s_max == o.s_max && sigma2_init == o.sigma2_init &&
		circular == o.circular;
}

TARAMOptions::TARAMOptions() : channels(paperChannels(32)) {}

std::optional<std::size_t> TARAMOptions::channelIndex(
	const std::string& name) const
{
	for (std::size_t k = 0; k < channels.size(); k++)
		if (channels[k].name == name) return k;
	return std::nullopt;
}

void TARAMOptions::loadFromConfigFile(
	const mrpt::config::CConfigFileBase& c, const std::string& s)
{
	prior_init = c.read_double(s, "prior_init", prior_init);
	var_floor_ratio = c.read_double(s, "var_floor_ratio", var_floor_ratio);
	scan_max_range = c.read_double(s, "scan_max_range", scan_max_range);

	// The channel list: names; each channel starts from the current spec of
	// the same name (the defaults), or blank for a new one.
	std::vector<std::string> names;
	for (const auto& ch : channels) names.push_back(ch.name);
	const std::string list = c.read_string(s, "channels", "");
	if (!list.empty()) names = splitWords(list);
	std::vector<ARAMChannelSpec> out;
	for (const auto& name : names)
	{
		ARAMChannelSpec sp;
		if (auto k = channelIndex(name)) sp = channels[*k];
		sp.name = name;
		const std::string p = name + ".";
		sp.dim = c.read_uint64_t(s, p + "dim", sp.dim);
		sp.alpha = c.read_double(s, p + "alpha", sp.alpha);
		sp.s_max = c.read_double(s, p + "s_max", sp.s_max);
		sp.sigma2_init = c.read_double(s, p + "sigma2_init", sp.sigma2_init);
		const std::string circ = c.read_string(s, p + "circular", "");
		if (!circ.empty())
		{
			sp.circular.clear();
			for (const auto& w : splitWords(circ))
			{
				if (w == "1" || w == "true")
					sp.circular.push_back(true);
				else if (w == "0" || w == "false")
					sp.circular.push_back(false);
				else
					throw std::invalid_argument(
						"[ARAM] " + p + "circular: '" + w +
						"' is not 0/1/true/false");
			}
		}
		out.push_back(sp);
	}
	channels = out;
	validate();
}

void TARAMOptions::saveToConfigFile(
	mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	const int np = mrpt::config::MRPT_SAVE_NAME_PADDING();
	const int vp = mrpt::config::MRPT_SAVE_VALUE_PADDING();
	std::string list;
	for (const auto& ch : channels) list += (list.empty() ? "" : " ") + ch.name;
	c.write(s, "channels", list, np, vp,
			"Channel names, in input order (paper: pose laser)");
	c.write(s, "prior_init", fmtDouble(prior_init), np, vp,
			"Prior weight of a new node (paper: P_init = 1 -> P(w_j) = N_j/sum N)");
	c.write(s, "var_floor_ratio", fmtDouble(var_floor_ratio), np, vp,
			"Variance floor after eq. 16, times sigma2_init of the channel (0,1]");
	c.write(s, "scan_max_range", fmtDouble(scan_max_range), np, vp,
			"Laser encoding: range [m] that maps to 1 (0: the scan's maxRange)");
	for (const auto& ch : channels)
	{
		const std::string p = ch.name + ".";
		c.write(s, p + "dim", uint64_t(ch.dim), np, vp,
				"Length of the channel's vector (laser: angular sectors)");
		c.write(s, p + "alpha", fmtDouble(ch.alpha), np, vp,
				"Influence factor alpha_k, eq. 9 (paper: pose 0.2, laser 0.8; sum 1)");
		c.write(s, p + "s_max", fmtDouble(ch.s_max), np, vp,
				"Vigilance S_MAX,k, eq. 13: max det(Sigma) of a node (paper: 1)");
		c.write(s, p + "sigma2_init", fmtDouble(ch.sigma2_init), np, vp,
				"Variance per dimension of a new node (paper: 0.01)");
		std::string circ;
		for (std::size_t d = 0; d < ch.circular.size(); d++)
			circ += (d ? " " : "") + std::string(ch.circular[d] ? "1" : "0");
		if (!circ.empty())
			c.write(s, p + "circular", circ, np, vp,
					"Per dimension: 1 = angle [rad], compared circularly");
	}
}

void TARAMOptions::validate() const
{
	auto bad = [](const std::string& key, const std::string& why) {
		throw std::invalid_argument("[ARAM] " + key + ": " + why);
	};
	if (channels.empty()) bad("channels", "at least one channel is needed");
	std::set<std::string> seen;
	double sum_alpha = 0;
	for (const auto& ch : channels)
	{
		if (ch.name.empty()) bad("channels", "a channel has an empty name");
		if (ch.name.find_first_of(" \t,;[]=.") != std::string::npos)
			bad("channels", "name '" + ch.name + "' has a separator character");
		if (!seen.insert(ch.name).second)
			bad("channels", "name '" + ch.name + "' is used twice");
		const std::string p = ch.name + ".";
		if (ch.dim < 1) bad(p + "dim", "must be >= 1");
		if (!(ch.alpha >= 0 && ch.alpha <= 1))
			bad(p + "alpha", "must be in [0, 1]");
		if (!(ch.s_max > 0)) bad(p + "s_max", "must be > 0 (inf: no test)");
		if (!(ch.sigma2_init > 0 && std::isfinite(ch.sigma2_init)))
			bad(p + "sigma2_init", "must be > 0 and finite");
		if (!ch.circular.empty() && ch.circular.size() != ch.dim)
			bad(p + "circular",
				"needs " + std::to_string(ch.dim) + " entries (or none), has " +
					std::to_string(ch.circular.size()));
		sum_alpha += ch.alpha;
	}
	if (std::abs(sum_alpha - 1.0) > 1e-6)
		bad("alpha",
			"the channel weights alpha_k must sum to 1 (eq. 9), sum = " +
				fmtDouble(sum_alpha));
	if (!(prior_init > 0 && std::isfinite(prior_init)))
		bad("prior_init", "must be > 0 and finite");
	if (!(var_floor_ratio > 0 && var_floor_ratio <= 1))
		bad("var_floor_ratio", "must be in (0, 1]");
	if (!(scan_max_range >= 0 && std::isfinite(scan_max_range)))
		bad("scan_max_range", "must be >= 0 and finite");
}

// ---------------------------------------------------------------------------
// BayesianARAM
// ---------------------------------------------------------------------------
BayesianARAM::BayesianARAM(const TARAMOptions& o) { setOptions(o); }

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
	if (x.size() != ch.size())
		throw std::invalid_argument(
			"BayesianARAM: input has " + std::to_string(x.size()) +
			" channels, expected " + std::to_string(ch.size()));
	for (std::size_t k = 0; k < ch.size(); k++)
	{
		if (x[k].size() != ch[k].dim)
			throw std::invalid_argument(
				"BayesianARAM: channel '" + ch[k].name + "' has " +
				std::to_string(x[k].size()) + " values, expected " +
				std::to_string(ch[k].dim));
		for (double v : x[k])
			if (!std::isfinite(v))
				throw std::invalid_argument(
					"BayesianARAM: channel '" + ch[k].name +
					"' has a non-finite value");
	}
}

void BayesianARAM::computeLogTerms(
	const ARAMInput& x, std::vector<std::vector<double>>& lp) const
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
					const double d2 = xk[i + 2] - mu[i + 2],
								 d3 = xk[i + 3] - mu[i + 3];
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
					if (circ[i]) d = wrapPi(d);
					q += d * d * iv[i];
				}
			}
			// eq. 11 in the log domain, plus log P(w_j) (eq. 17)
			out[j] = -0.5 * (c.log_norm + c.sum_log_var[j] + q) + log_w_[j] -
				log_sum_w;
		}
	}
}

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
			if (c.any_circ && c.circ[i]) d = wrapPi(d);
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
				if (c.any_circ && c.circ[i]) d = wrapPi(d);
				const double e = a * d;
				logdet += std::log(std::max(a * v[i] + b * e * e, c.floor));
			}
		}
		if (!(logdet <= c.log_s_max)) return false;	 // eq. 13
	}
	return true;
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
	for (std::size_t k = 0; k < K; k++)
		lz[k] = logSumExp(r.log_posterior[k], nullptr);
	r.map = mixPosteriors(r.log_posterior, lz, opts_.channels, nullptr, r.M);
	for (std::size_t k = 0; k < K; k++)	 // eq. 10, log domain
		for (double& l : r.log_posterior[k]) l -= lz[k];
	return r;
}

std::size_t BayesianARAM::recognize(const ARAMInput& x) const
{
	if (nodes_.empty())
		throw std::logic_error("BayesianARAM::recognize: there are no nodes");
	return compete(x).map;
}

ARAMResult BayesianARAM::learn(const ARAMInput& x)
{
	checkInput(x);
	ARAMResult r;
	r.previous_winner = prev_;
	const std::size_t n = nodes_.size();
	const std::size_t K = cache_.size();
	if (n == 0)	 // Algorithm 2: the first perception makes the first node
	{
		r.winner = createNode(x);
		r.created = true;
		prev_ = r.winner;
		return r;
	}

	// 1) Competition (eqs. 7-12) over all nodes.
	computeLogTerms(x, lp_);
	for (std::size_t k = 0; k < K; k++) log_z_[k] = logSumExp(lp_[k], nullptr);
	std::size_t J = mixPosteriors(lp_, log_z_, opts_.channels, nullptr, M_);
	r.posterior = M_;

	// 2) Vigilance and search. Usually the MAP node passes. If not, the
	// test is run on all nodes at once (it does not depend on the ranking);
	// when none passes the outcome is known, otherwise the failed winner
	// leaves the competition, the posteriors of eq. 10 are renormalized
	// over the remaining nodes and the next winner is tried.
	std::optional<std::size_t> winner;
	r.tried = 1;
	if (passesVigilance(J, x))
		winner = J;
	else
	{
		pass_.assign(n, 0);
		bool any_pass = false;
		for (std::size_t j = 0; j < n; j++)
			if (j != J && passesVigilance(j, x))
			{
				pass_[j] = 1;
				any_pass = true;
			}
		if (!any_pass)
			r.tried = n;
		else
		{
			active_.assign(n, 1);
			while (!pass_[J])
			{
				active_[J] = 0;	 // reset: J leaves the competition
				for (std::size_t k = 0; k < K; k++)
					log_z_[k] = logSumExp(lp_[k], &active_);
				J = mixPosteriors(lp_, log_z_, opts_.channels, &active_, M_);
				r.tried++;
			}
			winner = J;
		}
	}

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
			if (circ) d = wrapPi(d);
			// eq. 15: mu_new = N/(N+1) mu_old + 1/(N+1) x (circularly:
			// mu_old + wrapped difference / (N+1), wrapped)
			g.mean[i] = circ ? wrapPi(g.mean[i] + b * d) : a * g.mean[i] + b * x[k][i];
			// eq. 16 with the NEW mean, diagonal part (the "* I")
			double e = x[k][i] - g.mean[i];
			if (circ) e = wrapPi(e);
			g.var[i] = std::max(a * g.var[i] + b * e * e, c.floor);
		}
	}
	node.N = N + 1;	 // eq. 18
	updateNodeCache(J);
	refreshPriors();  // eq. 17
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
			if (cache_[k].circ[i]) g.mean[i] = wrapPi(g.mean[i]);
		g.var.assign(cache_[k].dim, opts_.channels[k].sigma2_init);
	}
	node.N = 1;
	nodes_.push_back(node);
	appendNodeCache(nodes_.back());
	refreshPriors();
	return nodes_.size() - 1;
}

void BayesianARAM::setNodes(
	std::vector<ARAMNode> nodes, std::optional<std::size_t> previous)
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
				throw std::invalid_argument(
					where + ", channel '" + ch[k].name + "': wrong length");
			for (std::size_t i = 0; i < ch[k].dim; i++)
			{
				if (!std::isfinite(g.mean[i]) ||
					!(g.var[i] > 0 && std::isfinite(g.var[i])))
					throw std::invalid_argument(
						where + ", channel '" + ch[k].name +
						"': non-finite mean or variance <= 0");
				if (i < ch[k].circular.size() && ch[k].circular[i])
					g.mean[i] = wrapPi(g.mean[i]);
			}
		}
	}
	if (previous && *previous >= nodes.size())
		throw std::invalid_argument(
			"BayesianARAM::setNodes: previous winner out of range");
	nodes_ = std::move(nodes);
	prev_ = previous;
	rebuildCaches();
	refreshPriors();
}

}  // namespace mrpt_gbaram
