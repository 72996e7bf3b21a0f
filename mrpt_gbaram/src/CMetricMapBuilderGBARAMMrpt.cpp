/* mrpt_gbaram — the builder as an mrpt::slam::CMetricMapBuilder: MRPT's
 * action/observation entry points, the pose estimate, the simple map of the
 * keyframes and the picture. See CMetricMapBuilderGBARAM.h. */
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose3DPDFGaussian.h>
#include <mrpt/poses/CPosePDFGaussian.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>
#include <mrpt_gbaram/eval/MapPicture.h>

namespace mrpt_gbaram
{
void CMetricMapBuilderGBARAM::processActionObservation(
	mrpt::obs::CActionCollection& action, mrpt::obs::CSensoryFrame& observations)
{
	if (auto mv = action.getBestMovementEstimation(); mv)
	{
		const auto inc = mv->poseChange->getMeanVal();
		odometry_ = odometry_ ? (*odometry_ + inc) : inc;
	}
	for (const auto& o : observations)
		if (auto scan = std::dynamic_pointer_cast<mrpt::obs::CObservation2DRangeScan>(o))
			processScan(*scan, odometry_);
}

void CMetricMapBuilderGBARAM::processObservation(const mrpt::obs::CObservation::Ptr& obs)
{
	if (!obs) return;
	if (auto odo = std::dynamic_pointer_cast<mrpt::obs::CObservationOdometry>(obs))
		odometry_ = odo->odometry;
	else if (auto scan = std::dynamic_pointer_cast<mrpt::obs::CObservation2DRangeScan>(obs))
		processScan(*scan, odometry_);
}

mrpt::poses::CPose3DPDF::Ptr CMetricMapBuilderGBARAM::getCurrentPoseEstimation() const
{
	auto pdf = mrpt::poses::CPose3DPDFGaussian::Create();
	pdf->copyFrom(mrpt::poses::CPosePDFGaussian(mrpt::poses::CPose2D(pose_), cov_));
	return pdf;
}

void CMetricMapBuilderGBARAM::getCurrentlyBuiltMap(mrpt::maps::CSimpleMap& out_map) const
{
	out_map.clear();
	for (const auto& kf : graph_.keyframes())
	{
		auto sf = mrpt::obs::CSensoryFrame::Create();
		sf->insert(kf.scan);
		auto pdf = mrpt::poses::CPose3DPDFGaussian::Create();
		pdf->copyFrom(mrpt::poses::CPosePDFGaussian(mrpt::poses::CPose2D(kf.pose), cov_));
		out_map.insert(pdf, sf);
	}
}

unsigned int CMetricMapBuilderGBARAM::getCurrentlyBuiltMapSize()
{
	return static_cast<unsigned int>(graph_.size());
}

const mrpt::maps::CMultiMetricMap* CMetricMapBuilderGBARAM::getCurrentlyBuiltMetricMap() const
{
	return &metric_map_;
}

void CMetricMapBuilderGBARAM::saveCurrentEstimationToImage(
	const std::string& file, [[maybe_unused]] bool formatEMF_BMP)
{
	// The base class makes this builder's one file output; the format
	// follows the file extension (EMF is a Windows-only format: not made).
	const auto img = trajectoryPicture(mapper_.grid(), trajectory_).image();
	if (!img.saveToFile(file))
		THROW_EXCEPTION_FMT("saveCurrentEstimationToImage: cannot write '%s'", file.c_str());
}

}  // namespace mrpt_gbaram
