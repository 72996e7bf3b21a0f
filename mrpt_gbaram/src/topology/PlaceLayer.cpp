#include <mrpt/config/CConfigFileBase.h>
#include "OptionRead.h"
#include <mrpt/math/wrap2pi.h>
#include <mrpt_gbaram/topology/ARAMChannels.h>
#include <mrpt_gbaram/topology/PlaceLayer.h>

#include <cmath>
#include <stdexcept>

namespace mrpt_gbaram
{
void TPlaceOptions::loadFromConfigFile(const mrpt::config::CConfigFileBase& c, const std::string& s)
{
	enabled = c.read_bool(s, "enabled", enabled);
	feed_lin_distance = options::readNumber(c, s, "feed_lin_distance", feed_lin_distance);
	feed_ang_distance = mrpt::DEG2RAD(
		options::readNumber(c, s, "feed_ang_distance_deg", mrpt::RAD2DEG(feed_ang_distance)));
	validate();
}

void TPlaceOptions::saveToConfigFile(mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	const int np = mrpt::config::MRPT_SAVE_NAME_PADDING();
	const int vp = mrpt::config::MRPT_SAVE_VALUE_PADDING();
	c.write(s, "enabled", enabled, np, vp, "Build the topological map of places");
	c.write(
		s, "feed_lin_distance", feed_lin_distance, np, vp,
		"Feed the ARAM after moving this far [m] (0 and 0: every scan)");
	c.write(
		s, "feed_ang_distance_deg", mrpt::RAD2DEG(feed_ang_distance), np, vp,
		"... or turning this much [deg]");
}

void TPlaceOptions::validate() const
{
	options::requireIn("TOPOLOGY", "feed_lin_distance", feed_lin_distance, 0, 1000, "m");
	options::requireIn(
		"TOPOLOGY", "feed_ang_distance_deg", feed_ang_distance, 0, 2 * M_PI, "deg", M_PI / 180);
}

PlaceLayer::PlaceLayer() : aram_(paperARAMOptions()) {}

void PlaceLayer::setOptions(const TPlaceOptions& o, const TARAMOptions& aram)
{
	o.validate();
	opts_ = o;
	aram_.setOptions(aram);
	clear();
}

void PlaceLayer::clear()
{
	aram_.clear();
	topo_ = TopologicalMap();
	last_fed_.reset();
	current_.reset();
}

void PlaceLayer::restore(const TopologicalMap& topo)
{
	clear();
	const auto& chans = aram_.options().channels;
	std::vector<ARAMNode> nodes;
	for (std::size_t j = 0; j < topo.numPlaces(); j++)
	{
		const PlaceNode& p = topo.place(j);
		const std::string what = "place " + std::to_string(j) + ": ";
		if (p.channels.size() != chans.size())
			throw std::invalid_argument(
				what + std::to_string(p.channels.size()) + " ARAM channels, the options have " +
				std::to_string(chans.size()));
		for (std::size_t k = 0; k < chans.size(); k++)
			if (k < p.channel_names.size() && p.channel_names[k] != chans[k].name)
				throw std::invalid_argument(
					what + "channel " + std::to_string(k) + " is '" + p.channel_names[k] +
					"', the options say '" + chans[k].name + "'");
		ARAMNode n;
		n.channels = p.channels;
		n.N = p.count;
		nodes.push_back(std::move(n));
	}
	aram_.setNodes(std::move(nodes));
	topo_ = topo;
}

ARAMInput PlaceLayer::encode(
	const mrpt::math::TPose2D& pose, const mrpt::obs::CObservation2DRangeScan& scan) const
{
	// One vector per configured channel, in the configured order.
	ARAMInput x;
	for (const auto& ch : aram_.options().channels)
	{
		if (ch.name == "pose")
			x.push_back(encodePose(pose));
		else if (ch.name == "laser")
			x.push_back(encodeScan(scan, ch.dim, aram_.options().scan_max_range));
		else
			throw std::invalid_argument(
				"[ARAM] channel '" + ch.name +
				"': the SLAM pipeline feeds only 'pose' and 'laser'");
	}
	return x;
}

std::optional<std::size_t> PlaceLayer::recognize(
	const mrpt::math::TPose2D& pose, const mrpt::obs::CObservation2DRangeScan& scan) const
{
	if (aram_.size() == 0) return std::nullopt;
	return aram_.recognize(encode(pose, scan));
}

std::optional<std::size_t> PlaceLayer::observe(
	double t, const mrpt::math::TPose2D& pose, const mrpt::obs::CObservation2DRangeScan& scan)
{
	if (!opts_.enabled) return std::nullopt;
	if (last_fed_ &&
		std::hypot(pose.x - last_fed_->x, pose.y - last_fed_->y) < opts_.feed_lin_distance &&
		std::abs(mrpt::math::wrapToPi(pose.phi - last_fed_->phi)) < opts_.feed_ang_distance)
		return std::nullopt;
	last_fed_ = pose;

	// Algorithm 2: competition, vigilance, learning or a new node.
	const ARAMResult r = aram_.learn(encode(pose, scan));
	syncPlace(r.winner, t, r.created);
	// Edge between the previous winner and this one (added or traversed).
	if (current_ && *current_ != r.winner) topo_.linkOrTraverse(*current_, r.winner, t);
	current_ = r.winner;
	return r.winner;
}

TopologicalMap PlaceLayer::topology() const
{
	TopologicalMap t = topo_;
	for (std::size_t j = 0; j < t.numPlaces() && j < aram_.size(); j++)
	{
		PlaceNode p = t.place(j);
		p.prior = aram_.nodes()[j].prior;
		t.updatePlace(j, p);
	}
	return t;
}

void PlaceLayer::syncPlace(std::size_t j, double t, bool created)
{
	const ARAMNode& n = aram_.nodes().at(j);
	PlaceNode p;
	if (!created) p = topo_.place(j);
	p.channels = n.channels;
	p.channel_names.clear();
	for (const auto& ch : aram_.options().channels) p.channel_names.push_back(ch.name);
	p.count = n.N;
	p.prior = n.prior;
	// The place stands where its pose channel's mean is.
	if (const auto k = aram_.options().channelIndex("pose"); k)
	{
		const auto& mu = n.channels[*k].mean;
		p.x = mu[0];
		p.y = mu[1];
		p.theta = mu[2];
	}
	if (created) p.first_seen = t;
	p.last_seen = t;
	if (created)
	{
		const std::size_t id = topo_.addPlace(p);
		if (id != j) throw std::logic_error("PlaceLayer: ARAM node and place ids out of step");
	}
	else
		topo_.updatePlace(j, p);
}

}  // namespace mrpt_gbaram
