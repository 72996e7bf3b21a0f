/* mrpt_gbaram — the SSGA scan matcher behind MRPT's alignment interface: a
 * drop-in wherever MRPT code calls mrpt::slam::CICP::Align().
 *
 *   CSSGAMatcher m;
 *   auto pdf = m.Align(&grid, &scanPoints, initialGuess);   // CPosePDF
 *
 * m1 (the reference) is a COccupancyGridMap2D, a CMultiMetricMap holding
 * one, or a CPointsMap; m2 (the scan) is a CPointsMap. The result is the
 * pose of m2 in m1's frame, a CPosePDFGaussian whose covariance comes from
 * the final SSGA population. */
#pragma once

#include <mrpt/slam/CMetricMapsAlignmentAlgorithm.h>
#include <mrpt_gbaram/metric/GridMapper.h>
#include <mrpt_gbaram/metric/ScanMatcher.h>

#include <cstdint>

namespace mrpt_gbaram
{
class CSSGAMatcher : public mrpt::slam::CMetricMapsAlignmentAlgorithm
{
   public:
	struct TOptions
	{
		TGridOptions grid;	//!< field sigma; resolution for points maps
		TSSGAOptions ssga;
		TMatcherOptions matcher;
		uint64_t seed = 1;	//!< every Align() call starts from this seed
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
