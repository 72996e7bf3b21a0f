/* mrpt_gbaram — input encoders of the paper's ARAM channels. See
 * ARAMChannels.h. */
#include "topology/AngleWrap.h"
#include <mrpt/core/bits_math.h>
#include <mrpt_gbaram/topology/ARAMChannels.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mrpt_gbaram
{
std::vector<double> encodePose(const mrpt::math::TPose2D& p)
{
	return {p.x, p.y, wrapAngle(p.phi)};
}

ARAMChannelSpec poseChannelSpec(double alpha, double s_max, double sigma2_init)
{
	ARAMChannelSpec s;
	s.name = "pose";
	s.dim = 3;
	s.alpha = alpha;
	s.s_max = s_max;
	s.sigma2_init = sigma2_init;
	s.circular = {false, false, true};
	return s;
}

std::vector<double> encodeScan(
	const mrpt::obs::CObservation2DRangeScan& scan, std::size_t sectors, double max_range)
{
	if (sectors == 0) throw std::invalid_argument("encodeScan: sectors must be >= 1");
	const double R = max_range > 0 ? max_range : double(scan.maxRange);
	if (!(R > 0) || !std::isfinite(R))
		throw std::invalid_argument("encodeScan: no positive max range");

	std::vector<double> out(sectors, 1.0);	// empty sector = max range
	const std::size_t n = scan.getScanSize();
	const double ap = scan.aperture;
	for (std::size_t i = 0; i < n; i++)
	{
		if (!scan.getScanRangeValidity(i)) continue;
		const double r = scan.getScanRange(i);
		if (!(r > 0) || !std::isfinite(r)) continue;
		// Sector from the beam's angle, so that sector 0 is always at
		// -aperture/2 whatever the scanning direction.
		double u = 0.5;
		if (n > 1 && ap > 0) u = (scan.getScanAngle(i) + 0.5 * ap) / ap;
		const auto s = std::min<std::size_t>(
			sectors - 1, std::size_t(std::max(0.0, std::floor(u * double(sectors)))));
		out[s] = std::min(out[s], std::min(1.0, r / R));  // min pooling
	}
	return out;
}

ARAMChannelSpec laserChannelSpec(
	std::size_t sectors, double alpha, double s_max, double sigma2_init)
{
	ARAMChannelSpec s;
	s.name = "laser";
	s.dim = sectors;
	s.alpha = alpha;
	s.s_max = s_max;
	s.sigma2_init = sigma2_init;
	return s;
}

std::vector<ARAMChannelSpec> paperChannels(std::size_t sectors)
{
	return {poseChannelSpec(), laserChannelSpec(sectors)};
}

TARAMOptions paperARAMOptions(std::size_t sectors)
{
	TARAMOptions o;
	o.channels = paperChannels(sectors);
	return o;
}

}  // namespace mrpt_gbaram
