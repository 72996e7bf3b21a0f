/* mrpt_gbaram — the parameter aggregate, one INI section per options
 * struct. See GbaramParams.h. */
#include <mrpt_gbaram/GbaramParams.h>
#include <mrpt_gbaram/topology/ARAMChannels.h>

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
	p.loop.enabled = false;
	p.aram = paperARAMOptions();  // the paper's S_MAX = 1, sigma2_init = 0.01
	return p;
}

std::vector<std::string> TGBARAMParams::sectionNames()
{
	return {"GBARAM", "GRID", "SSGA", "MATCHER", "LOOP_CLOSURE", "TOPOLOGY", "ARAM"};
}

}  // namespace mrpt_gbaram
