/* mrpt_gbaram — options of the multi-channel Bayesian ARAM: INI section
 * [ARAM], channel keys prefixed with the channel name. See BayesianARAM.h. */
#include <mrpt/config/CConfigFileBase.h>
#include "OptionRead.h"
#include <mrpt/core/format.h>
#include <mrpt_gbaram/topology/BayesianARAM.h>

#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

namespace mrpt_gbaram
{
namespace
{
std::string fmtDouble(double v)
{
	return mrpt::format("%.17g", v);
}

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

/** Reads `<name>.circular`: 0/1/true/false per dimension. */
std::vector<bool> parseCircular(const std::string& key, const std::string& value)
{
	std::vector<bool> out;
	for (const auto& w : splitWords(value))
	{
		if (w == "1" || w == "true")
			out.push_back(true);
		else if (w == "0" || w == "false")
			out.push_back(false);
		else
			throw std::invalid_argument("[ARAM] " + key + ": '" + w + "' is not 0/1/true/false");
	}
	return out;
}
}  // namespace

bool ARAMChannelSpec::operator==(const ARAMChannelSpec& o) const
{
	return name == o.name && dim == o.dim && alpha == o.alpha && s_max == o.s_max &&
		sigma2_init == o.sigma2_init && circular == o.circular;
}

std::optional<std::size_t> TARAMOptions::channelIndex(const std::string& name) const
{
	for (std::size_t k = 0; k < channels.size(); k++)
		if (channels[k].name == name) return k;
	return std::nullopt;
}

void TARAMOptions::loadFromConfigFile(const mrpt::config::CConfigFileBase& c, const std::string& s)
{
	prior_init = options::readNumber(c, s, "prior_init", prior_init);
	var_floor_ratio = options::readNumber(c, s, "var_floor_ratio", var_floor_ratio);
	scan_max_range = options::readNumber(c, s, "scan_max_range", scan_max_range);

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
		sp.dim = options::readWhole(c, s, p + "dim", sp.dim, kMaxChannelDim);
		sp.alpha = options::readNumber(c, s, p + "alpha", sp.alpha);
		sp.s_max = options::readNumber(c, s, p + "s_max", sp.s_max);
		sp.sigma2_init = options::readNumber(c, s, p + "sigma2_init", sp.sigma2_init);
		const std::string circ = c.read_string(s, p + "circular", "");
		if (!circ.empty()) sp.circular = parseCircular(p + "circular", circ);
		out.push_back(sp);
	}
	channels = out;
	validate();
}

void TARAMOptions::saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	const int np = mrpt::config::MRPT_SAVE_NAME_PADDING();
	const int vp = mrpt::config::MRPT_SAVE_VALUE_PADDING();
	std::string list;
	for (const auto& ch : channels) list += (list.empty() ? "" : " ") + ch.name;
	c.write(s, "channels", list, np, vp, "Channel names, in input order (paper: pose laser)");
	c.write(
		s, "prior_init", fmtDouble(prior_init), np, vp,
		"Prior weight of a new node (paper: P_init = 1 -> P(w_j) = N_j/sum N)");
	c.write(
		s, "var_floor_ratio", fmtDouble(var_floor_ratio), np, vp,
		"Variance floor after eq. 16, times sigma2_init of the channel (0,1]");
	c.write(
		s, "scan_max_range", fmtDouble(scan_max_range), np, vp,
		"Laser encoding: range [m] that maps to 1 (0: the scan's maxRange)");
	for (const auto& ch : channels)
	{
		const std::string p = ch.name + ".";
		c.write(
			s, p + "dim", uint64_t(ch.dim), np, vp,
			"Length of the channel's vector (laser: angular sectors)");
		c.write(
			s, p + "alpha", fmtDouble(ch.alpha), np, vp,
			"Influence factor alpha_k, eq. 9 (paper: pose 0.2, laser 0.8; sum 1)");
		c.write(
			s, p + "s_max", fmtDouble(ch.s_max), np, vp,
			"Vigilance S_MAX,k, eq. 13: max det(Sigma) of a node (paper: 1)");
		c.write(
			s, p + "sigma2_init", fmtDouble(ch.sigma2_init), np, vp,
			"Variance per dimension of a new node (paper: 0.01)");
		std::string circ;
		for (std::size_t d = 0; d < ch.circular.size(); d++)
			circ += (d ? " " : "") + std::string(ch.circular[d] ? "1" : "0");
		if (!circ.empty())
			c.write(
				s, p + "circular", circ, np, vp,
				"Per dimension: 1 = angle [rad], compared circularly");
	}
}

void TARAMOptions::validate() const
{
	auto bad = [](const std::string& key, const std::string& why) {
		throw std::invalid_argument("[ARAM] " + key + ": " + why);
	};
	if (channels.empty()) bad("channels", "at least one channel is needed");
	if (channels.size() > kMaxChannels)
		bad("channels", "at most " + std::to_string(kMaxChannels) + " channels");
	std::set<std::string> seen;
	double sum_alpha = 0;
	for (const auto& ch : channels)
	{
		if (ch.name.empty()) bad("channels", "a channel has an empty name");
		if (ch.name.find_first_of(" \t,;[]=.") != std::string::npos)
			bad("channels", "name '" + ch.name + "' has a separator character");
		if (!seen.insert(ch.name).second) bad("channels", "name '" + ch.name + "' is used twice");
		const std::string p = ch.name + ".";
		// A node holds 2 x dim doubles per channel; 1024 is 32 times the
		// paper's 32 laser sectors, and more sectors than a laser has
		// beams mean nothing.
		if (ch.dim < 1 || ch.dim > kMaxChannelDim)
			bad(p + "dim", "must be in [1, " + std::to_string(kMaxChannelDim) + "]");
		if (!(ch.alpha >= 0 && ch.alpha <= 1)) bad(p + "alpha", "must be in [0, 1]");
		if (!(ch.s_max > 0)) bad(p + "s_max", "must be > 0 (inf: no test)");
		if (!(ch.sigma2_init > 0 && ch.sigma2_init <= 1e6))
			bad(p + "sigma2_init", "must be in (0, 1e6]");
		if (!ch.circular.empty() && ch.circular.size() != ch.dim)
			bad(p + "circular",
				"needs " + std::to_string(ch.dim) + " entries (or none), has " +
					std::to_string(ch.circular.size()));
		sum_alpha += ch.alpha;
	}
	if (std::abs(sum_alpha - 1.0) > 1e-6)
		bad("alpha",
			"the channel weights alpha_k must sum to 1 (eq. 9), sum = " + fmtDouble(sum_alpha));
	if (!(prior_init > 0 && prior_init <= 1e6)) bad("prior_init", "must be in (0, 1e6]");
	if (!(var_floor_ratio > 0 && var_floor_ratio <= 1)) bad("var_floor_ratio", "must be in (0, 1]");
	if (!(scan_max_range >= 0 && scan_max_range <= 1000))
		bad("scan_max_range", "must be in [0, 1000] m");
}

}  // namespace mrpt_gbaram
