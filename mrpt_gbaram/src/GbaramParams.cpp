/* mrpt_gbaram — the parameter aggregate, one INI section per options
 * struct. See GbaramParams.h. */
#include <mrpt_gbaram/GbaramParams.h>
#include <mrpt/core/format.h>
#include <mrpt_gbaram/topology/ARAMChannels.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mrpt_gbaram
{
TGBARAMParams::TGBARAMParams() : aram(paperARAMOptions())
{
	aram.var_floor_ratio = 1.0;
	if (const auto k = aram.channelIndex("pose"); k) aram.channels[*k].s_max = 1e-5;
}

void TGBARAMParams::loadFromConfigFile(const mrpt::config::CConfigFileBase& c)
{
	builder.loadFromConfigFile(c, "GBARAM");
	grid.loadFromConfigFile(c, "GRID");
	ssga.loadFromConfigFile(c, "SSGA");
	matcher.loadFromConfigFile(c, "MATCHER");
	loop.loadFromConfigFile(c, "LOOP_CLOSURE");
	topology.loadFromConfigFile(c, "TOPOLOGY");
	aram.loadFromConfigFile(c, "ARAM");
}

void TGBARAMParams::saveToConfigFile(mrpt::config::CConfigFileBase& c) const
{
	builder.saveToConfigFile(c, "GBARAM");
	grid.saveToConfigFile(c, "GRID");
	ssga.saveToConfigFile(c, "SSGA");
	matcher.saveToConfigFile(c, "MATCHER");
	loop.saveToConfigFile(c, "LOOP_CLOSURE");
	topology.saveToConfigFile(c, "TOPOLOGY");
	aram.saveToConfigFile(c, "ARAM");
}

void TGBARAMParams::validate() const
{
	builder.validate();
	grid.validate();
	ssga.validate();
	matcher.validate();
	loop.validate();
	topology.validate();
	aram.validate();
	double total = 0;
	std::pair<std::string, double> top{"", 0};
	for (const auto& kv : memoryEstimate())
	{
		total += kv.second;
		if (kv.second > top.second) top = kv;
	}
	if (total > memoryLimitBytes())
		throw std::invalid_argument(mrpt::format(
			"%s: the options need about %.0f MiB at start-up (this key: %.0f MiB), over [GBARAM] "
			"memory_limit_mb = %u",
			top.first.c_str(), total / 1048576.0, top.second / 1048576.0, builder.memory_limit_mb));
}

std::vector<std::pair<std::string, double>> TGBARAMParams::memoryEstimate() const
{
	std::vector<std::pair<std::string, double>> out;
	// The first grid is 10 m x 10 m (GridMapper::clear()).
	const double side = std::ceil(10.0 / grid.resolution);
	out.emplace_back("[GRID] resolution", GridMapper::gridBytes(side * side));
	// The kernel reaches 3 sigma: (2r + 1)^2 cells of 12 bytes at most.
	const double r = std::ceil(3.0 * grid.field_sigma / grid.resolution);
	out.emplace_back("[GRID] field_sigma", (2 * r + 1) * (2 * r + 1) * 12.0);
	// The population, the offspring and a sorted copy; the loop search's
	// own, at least 150.
	const double pop = std::max<double>(ssga.population, 150);
	out.emplace_back("[SSGA] population", 4 * pop * sizeof(SSGAIndividual));
	const double turns = matcher.seed_rotation_span > 0
		? 2 * std::floor(matcher.seed_rotation_span / matcher.seed_rotation_step) + 1
		: 1;
	out.emplace_back("[MATCHER] seed_rotation_step_deg", 4 * turns * sizeof(SSGAIndividual));
	// Loop closing builds a grid and match field per candidate from the
	// endpoints of its submap (LoopCloser::search): beams reach about
	// max_insert_range on each side of the keyframes, which lie within a
	// few metres of each other.
	if (loop.enabled)
	{
		const double subSide = std::ceil(2.0 * grid.max_insert_range / grid.resolution) + 1;
		out.emplace_back("[LOOP_CLOSURE] enabled", GridMapper::gridBytes(subSide * subSide));
	}
	double dims = 0;
	for (const auto& ch : aram.channels) dims += static_cast<double>(ch.dim);
	// A node: mean and variance per dimension, and the learning's copies.
	out.emplace_back("[ARAM] channels", 8 * dims * sizeof(double));
	return out;
}

TGBARAMParams TGBARAMParams::paperPreset()
{
	TGBARAMParams p;
	p.grid.grid_update = GridUpdateMode::TableI;
	p.grid.fitness = FitnessMode::Paper;
	p.ssga = TSSGAOptions::paperPreset();
	p.matcher.refine = false;
	p.matcher.recovery_score = 0;
	p.matcher.seed_rotation_span = 0;
	p.matcher.ga_max_beams = 0;	 // every beam, as the paper's eq. 6
	p.matcher.prior_weight_xy = p.matcher.prior_weight_phi = 0;
	p.matcher.odometry_prior_weight_xy = p.matcher.odometry_prior_weight_phi = 0;
	p.builder.insertion_lin_distance = 0;
	p.builder.insertion_ang_distance = 0;
	p.builder.seed_zero_motion = false;
	p.builder.cv_velocity_median_steps = 1;	 // the last step's velocity, no filtering
	p.loop.enabled = false;
	p.aram = paperARAMOptions();  // the paper's S_MAX = 1, sigma2_init = 0.01
	return p;
}

std::vector<std::string> TGBARAMParams::sectionNames()
{
	return {"GBARAM", "GRID", "SSGA", "MATCHER", "LOOP_CLOSURE", "TOPOLOGY", "ARAM"};
}

}  // namespace mrpt_gbaram
