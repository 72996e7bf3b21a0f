/* gbaram_apps — bounds on the numbers read from logs. See ScanLimits.h. */
#include "ScanLimits.h"

#include <mrpt/core/format.h>

#include <cmath>

namespace gbaram_apps::limits
{
namespace
{
std::string notFinite(double v)
{
	return std::isfinite(v) ? std::string() : mrpt::format("%g is not a finite number", v);
}
}  // namespace

std::string badCoordinate(double v)
{
	if (auto w = notFinite(v); !w.empty()) return w;
	return std::abs(v) <= kMaxCoordinate
		? std::string()
		: mrpt::format("%g m is beyond +-%g m (100 km)", v, kMaxCoordinate);
}

std::string badAngle(double v)
{
	if (auto w = notFinite(v); !w.empty()) return w;
	return std::abs(v) <= kMaxAngle ? std::string()
									: mrpt::format("%g rad is beyond +-%g rad", v, kMaxAngle);
}

std::string badTimestamp(double t)
{
	if (auto w = notFinite(t); !w.empty()) return w;
	return t >= 0 && t < kMaxTimestamp
		? std::string()
		: mrpt::format("%.6f s is not in [0, %g) s", t, kMaxTimestamp);
}

std::string badMaxRange(double r)
{
	if (auto w = notFinite(r); !w.empty()) return w;
	return r > 0 && r <= kMaxRange ? std::string()
								   : mrpt::format("%g m is not in (0, %g] m", r, kMaxRange);
}

std::string badAperture(double a)
{
	if (auto w = notFinite(a); !w.empty()) return w;
	return a > 0 && a <= kMaxAperture ? std::string()
									  : mrpt::format("%g rad is not in (0, 2 pi] rad", a);
}

}  // namespace gbaram_apps::limits
