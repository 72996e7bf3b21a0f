#include <mrpt/config/CConfigFileBase.h>
#include <mrpt/maps/CMultiMetricMap.h>
#include <mrpt/maps/CPointsMap.h>
#include <mrpt/poses/CPose3DPDFGaussian.h>
#include <mrpt/poses/CPosePDFGaussian.h>
#include <mrpt/system/CTicTac.h>
#include <mrpt_gbaram/CSSGAMatcher.h>
#include <mrpt_gbaram/OptionRead.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>

namespace mrpt_gbaram
{
namespace
{
/** Runs `f`; an std::invalid_argument "[GRID] key: why" from it (the
 * sub-options name their own INI section) is rethrown as "[section] key:
 * why", the section the keys were actually read from. */
void namingSection(const std::string& section, const std::function<void()>& f)
{
	try
	{
		f();
	}
	catch (const std::invalid_argument& e)
	{
		std::string what = e.what();
		const auto close = what.find("] ");
		if (!what.empty() && what[0] == '[' && close != std::string::npos)
			what = what.substr(close + 2);
		throw std::invalid_argument("[" + section + "] " + what);
	}
}
}  // namespace

void CSSGAMatcher::TOptions::loadFromConfigFile(
	const mrpt::config::CConfigFileBase& c, const std::string& section)
{
	namingSection(section, [&] {
		grid.loadFromConfigFile(c, section);
		ssga.loadFromConfigFile(c, section);
		matcher.loadFromConfigFile(c, section);
	});
	seed = options::readWhole(c, section, "seed", seed, std::numeric_limits<std::uint64_t>::max());
}

void CSSGAMatcher::TOptions::saveToConfigFile(
	mrpt::config::CConfigFileBase& c, const std::string& section) const
{
	grid.saveToConfigFile(c, section);
	ssga.saveToConfigFile(c, section);
	matcher.saveToConfigFile(c, section);
	c.write(
		section, "seed", seed, mrpt::config::MRPT_SAVE_NAME_PADDING(),
		mrpt::config::MRPT_SAVE_VALUE_PADDING(), "Seed of every Align() call");
}

void CSSGAMatcher::TOptions::validate(const std::string& section) const
{
	namingSection(section, [&] {
		grid.validate();
		ssga.validate();
		matcher.validate();
	});
}

CSSGAMatcher::CSSGAMatcher() : CSSGAMatcher(TOptions()) {}
CSSGAMatcher::CSSGAMatcher(const TOptions& o) : options(o)
{
	setLoggerName("CSSGAMatcher");
}

GridMapper CSSGAMatcher::referenceFor(const mrpt::maps::CMetricMap* m1) const
{
	using namespace mrpt::maps;
	GridMapper ref(options.grid);
	const COccupancyGridMap2D* grid = dynamic_cast<const COccupancyGridMap2D*>(m1);
	if (!grid)
		if (auto mm = dynamic_cast<const CMultiMetricMap*>(m1); mm)
			if (auto g = mm->mapByClass<COccupancyGridMap2D>(); g) grid = g.get();
	if (grid)
	{
		ref.setGrid(*grid);
		return ref;
	}
	const auto* pts = dynamic_cast<const CPointsMap*>(m1);
	if (!pts)
		THROW_EXCEPTION_FMT(
			"CSSGAMatcher: the reference map (m1) is a %s; expected "
			"COccupancyGridMap2D, CMultiMetricMap with a grid, or CPointsMap",
			m1 ? m1->GetRuntimeClass()->className : "null pointer");
	const auto& xs = pts->getPointsBufferRef_x();
	if (xs.empty()) THROW_EXCEPTION("CSSGAMatcher: the reference points map is empty");
	return makePointsReference(
		xs.data(), pts->getPointsBufferRef_y().data(), xs.size(), options.grid);
}

mrpt::poses::CPosePDF::Ptr CSSGAMatcher::AlignPDF(
	const mrpt::maps::CMetricMap* m1, const mrpt::maps::CMetricMap* m2,
	const mrpt::poses::CPosePDFGaussian& initialEstimationPDF,
	mrpt::optional_ref<mrpt::slam::TMetricMapAlignmentResult> outInfo)
{
	mrpt::system::CTicTac timer;
	const auto* scan = dynamic_cast<const mrpt::maps::CPointsMap*>(m2);
	if (!scan)
		THROW_EXCEPTION_FMT(
			"CSSGAMatcher: the map to align (m2) is a %s; expected a CPointsMap",
			m2 ? m2->GetRuntimeClass()->className : "null pointer");
	const GridMapper ref = referenceFor(m1);
	const ScanBeams beams = makeScanBeams(*scan);
	if (beams.empty()) THROW_EXCEPTION("CSSGAMatcher: the points map to align is empty");

	std::mt19937_64 rng(options.seed);
	const ScanMatcher matcher(options.ssga, options.matcher);
	const MatchResult r = matcher.match(ref, beams, initialEstimationPDF.mean.asTPose(), rng);

	auto out = mrpt::poses::CPosePDFGaussian::Create();
	out->mean = mrpt::poses::CPose2D(r.pose);
	out->cov = r.cov;
	if (outInfo)
	{
		auto& info = outInfo.value().get();
		info.executionTime = timer.Tac();
		if (auto* ours = dynamic_cast<TReturnInfo*>(&info); ours)
		{
			ours->fitness = r.fitness;
			ours->goodness = r.score;
			ours->evaluations = r.evaluations;
			ours->generations = r.generations;
		}
	}
	return out;
}

mrpt::poses::CPose3DPDF::Ptr CSSGAMatcher::Align3DPDF(
	const mrpt::maps::CMetricMap* m1, const mrpt::maps::CMetricMap* m2,
	const mrpt::poses::CPose3DPDFGaussian& initialEstimationPDF,
	mrpt::optional_ref<mrpt::slam::TMetricMapAlignmentResult> outInfo)
{
	const auto& m = initialEstimationPDF.mean;
	mrpt::poses::CPosePDFGaussian init2d;
	init2d.mean = mrpt::poses::CPose2D(m.x(), m.y(), m.yaw());
	const auto pdf2 = AlignPDF(m1, m2, init2d, outInfo);
	const auto& g2 = dynamic_cast<const mrpt::poses::CPosePDFGaussian&>(*pdf2);
	auto out = mrpt::poses::CPose3DPDFGaussian::Create();
	out->mean = mrpt::poses::CPose3D(
		g2.mean.x(), g2.mean.y(), m.z(), g2.mean.phi(), m.pitch(), m.roll());
	out->cov = initialEstimationPDF.cov;
	// (x, y, yaw) block from the planar result; covariance order x y z yaw p r.
	const int idx[3] = {0, 1, 3};
	for (int a = 0; a < 3; a++)
		for (int b = 0; b < 3; b++) out->cov(idx[a], idx[b]) = g2.cov(a, b);
	// z, pitch, roll are not estimated: keep the input's variances, floored
	// so that the 6x6 covariance stays positive definite.
	for (int i : {2, 4, 5}) out->cov(i, i) = std::max(out->cov(i, i), 1e-8);
	return out;
}

}  // namespace mrpt_gbaram
