#include <gbaram_scip/ScipDevice.h>

#include <cmath>
#include <stdexcept>

namespace gbaram_scip
{
double ScipDeviceInfo::driverAperture() const
{
	return steps() * 2.0 * M_PI / ares;
}

ScipDeviceInfo ScipDeviceInfo::ofSteps(uint32_t steps)
{
	ScipDeviceInfo d;
	d.amin = 0;
	d.amax = steps - 1;
	d.afrt = steps / 2;
	d.ares = static_cast<uint32_t>(std::lround(steps * 4.0 / 3.0));
	return d;
}

void ScipDeviceInfo::validate() const
{
	if (ares == 0) throw std::invalid_argument("ScipDeviceInfo: ares must be > 0");
	if (amin > amax) throw std::invalid_argument("ScipDeviceInfo: amin must be <= amax");
	if (amax >= 10000)
		throw std::invalid_argument("ScipDeviceInfo: amax must be < 10000 (4 digits)");
	if (afrt < amin || afrt > amax)
		throw std::invalid_argument("ScipDeviceInfo: afrt must be within amin..amax");
	if (dmax_mm <= dmin_mm || dmax_mm >= (1u << 18))
		throw std::invalid_argument("ScipDeviceInfo: dmax_mm must be in (dmin_mm, 262143]");
	if (scan_rpm == 0) throw std::invalid_argument("ScipDeviceInfo: scan_rpm must be > 0");
}

}  // namespace gbaram_scip
