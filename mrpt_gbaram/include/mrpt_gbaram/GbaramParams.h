/* mrpt_gbaram — the parameter aggregate: every option of the SLAM pipeline,
 * one INI section each (what CMetricMapBuilderGBARAM and the apps read). */
#pragma once

#include <mrpt/config/CLoadableOptions.h>
#include <mrpt_gbaram/BuilderOptions.h>
#include <mrpt_gbaram/metric/GridMapper.h>
#include <mrpt_gbaram/metric/LoopCloser.h>
#include <mrpt_gbaram/metric/SSGA.h>
#include <mrpt_gbaram/metric/ScanMatcher.h>
#include <mrpt_gbaram/topology/BayesianARAM.h>
#include <mrpt_gbaram/topology/PlaceLayer.h>

#include <string>
#include <utility>
#include <vector>

namespace mrpt_gbaram
{
/** All options of the builder, one INI section each. */
struct TGBARAMParams
{
	/** Defaults. The ARAM differs from the paper's values (paperPreset()):
	 * pose S_MAX = 1e-5 and the variance floor at sigma2_init, because with
	 * S_MAX = 1 a place swallows a whole corridor. The measurements are in
	 * docs/ACCURACY.md ("Measurements behind the defaults"). */
	TGBARAMParams();

	TBuilderOptions builder;  //!< [GBARAM]
	TGridOptions grid;	//!< [GRID]
	TSSGAOptions ssga;	//!< [SSGA]
	TMatcherOptions matcher;  //!< [MATCHER]
	TLoopClosureOptions loop;  //!< [LOOP_CLOSURE]
	TPlaceOptions topology;	 //!< [TOPOLOGY]
	TARAMOptions aram;	//!< [ARAM]

	void loadFromConfigFile(const mrpt::config::CConfigFileBase& c);
	void saveToConfigFile(mrpt::config::CConfigFileBase& c) const;
	/** Each section's validate(), then the memory the options need at
	 * start-up (memoryEstimate()) against [GBARAM] memory_limit_mb: over
	 * it, throws std::invalid_argument naming the key that costs most. */
	void validate() const;
	/** [GBARAM] memory_limit_mb in bytes. */
	double memoryLimitBytes() const { return builder.memory_limit_mb * 1048576.0; }
	/** What the options cost at start-up [bytes], per key: the first
	 * 10 m x 10 m grid and its match field ([GRID] resolution), the match
	 * field's kernel ([GRID] field_sigma), the SSGA population and its
	 * rotated seeds ([SSGA] population, [MATCHER] seed_rotation_step_deg),
	 * with loop closing on the grid of a candidate's submap, a square of
	 * 2 x [GRID] max_insert_range a side ([LOOP_CLOSURE] enabled), and one
	 * ARAM node ([ARAM] channels). The grid's growth is checked as
	 * it happens (GridMapper::MemoryLimitExceeded). */
	std::vector<std::pair<std::string, double>> memoryEstimate() const;
	/** The paper's method: Table I grid, literal eq. 6, mu = 1000,
	 * lambda = 500, no refinement, no recovery, insertion every scan. */
	static TGBARAMParams paperPreset();
	/** Section names used in INI files. */
	static std::vector<std::string> sectionNames();
};

}  // namespace mrpt_gbaram
