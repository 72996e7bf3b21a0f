/* mrpt_gbaram — the SSGA scan matcher behind MRPT's alignment interface: a
 * drop-in wherever MRPT code calls mrpt::slam::CICP::Align().
 *
 *   CSSGAMatcher m;
 *   auto pdf = m.Align(&grid, &scanPoints, initialGuess);   // CPosePDF
 *
 * m1 (the reference) is a COccupancyGridMap2D, a CMultiMetricMap holding
 * one, or a CPointsMap; m2 (the scan) is a CPointsMap. The result is the
 * pose of m2 in m1's frame, a CPosePDFGaussian whose covariance comes from
 * the final SSGA population.
 *
 * The options load from one INI section, as CICP::TConfigParams does from
 * [ICP]: `m.options.loadFromConfigFile(ini, "SSGA")` reads the [SSGA] keys
 * (population, max_offspring, ...), the [MATCHER] keys (refine,
 * recovery_score, ...), the [GRID] keys (field_sigma, resolution, ...) and
 * `seed`, all from that one section; a key left out keeps its value. */
#pragma once

#include <mrpt/config/CLoadableOptions.h>
#include <mrpt/slam/CMetricMapsAlignmentAlgorithm.h>
#include <mrpt_gbaram/metric/GridMapper.h>
#include <mrpt_gbaram/metric/ScanMatcher.h>

#include <cstdint>
#include <string>

namespace mrpt_gbaram
{
class CSSGAMatcher : public mrpt::slam::CMetricMapsAlignmentAlgorithm
{
   public:
	struct TOptions : public mrpt::config::CLoadableOptions
	{
		TGridOptions grid;	//!< field sigma; resolution for points maps
		TSSGAOptions ssga;
		TMatcherOptions matcher;
		uint64_t seed = 1;	//!< every Align() call starts from this seed

		/** Reads every key of grid, ssga, matcher and `seed` from `section`.
		 * Throws std::invalid_argument "[<section>] <key>: <why>" on an
		 * invalid value (the options are then partly loaded). */
		void loadFromConfigFile(
			const mrpt::config::CConfigFileBase& c, const std::string& section) override;
		/** Writes every key into `section` (what loadFromConfigFile reads). */
		void saveToConfigFile(
			mrpt::config::CConfigFileBase& c, const std::string& section) const override;
		/** Throws std::invalid_argument "[<section>] <key>: <why>". */
		void validate(const std::string& section = "SSGA") const;
	};
	TOptions options;

	/** Extra information, returned through `outInfo` when it is one. */
	struct TReturnInfo : public mrpt::slam::TMetricMapAlignmentResult
	{
		double fitness = 0;	 //!< eq. 6 at the result
		double goodness = 0;  //!< fitness / points, in [0, 1]
		unsigned evaluations = 0, generations = 0;
	};

	CSSGAMatcher();
	explicit CSSGAMatcher(const TOptions& o);

	mrpt::poses::CPosePDF::Ptr AlignPDF(
		const mrpt::maps::CMetricMap* m1, const mrpt::maps::CMetricMap* m2,
		const mrpt::poses::CPosePDFGaussian& initialEstimationPDF,
		mrpt::optional_ref<mrpt::slam::TMetricMapAlignmentResult> outInfo = std::nullopt) override;

	/** Planar alignment of 3D poses: x, y, yaw are estimated; z, pitch and
	 * roll are kept from the initial estimate. */
	mrpt::poses::CPose3DPDF::Ptr Align3DPDF(
		const mrpt::maps::CMetricMap* m1, const mrpt::maps::CMetricMap* m2,
		const mrpt::poses::CPose3DPDFGaussian& initialEstimationPDF,
		mrpt::optional_ref<mrpt::slam::TMetricMapAlignmentResult> outInfo = std::nullopt) override;

   private:
	/** The reference map turned into a grid with its match field. */
	GridMapper referenceFor(const mrpt::maps::CMetricMap* m1) const;
};

}  // namespace mrpt_gbaram
