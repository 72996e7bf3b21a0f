/* mrpt_gbaram — internal: the topology layer's angle wrap, exact, to
 * (-pi, pi].
 *
 * Not mrpt::math::wrapToPi (used by the metric and evaluation code): that
 * computes fmod(a + pi, 2 pi) - pi, which rounds a + pi, so an angle already
 * in range comes back changed in its last bits (0.1 -> 0.10000000000000009),
 * and it maps pi to -pi. The ARAM means and the GraphML file (%.17g) would
 * change with it, and the pose channel is documented as (-pi, pi]. */
#pragma once

#include <cmath>

namespace mrpt_gbaram
{
/** a - 2 pi k in (-pi, pi], without rounding: in range it returns a; one
 * turn away, a -+ 2 pi is exact (Sterbenz); further, std::remainder (exact).
 * Same bits as std::remainder(a, 2 pi) moved into (-pi, pi], except for
 * a = -2 pi exactly (+0 here, -0 from std::remainder). */
inline double wrapAngle(double a)
{
	if (a > -M_PI && a <= M_PI) return a;
	if (a > M_PI && a <= 3 * M_PI) return a - 2 * M_PI;
	if (a <= -M_PI && a > -3 * M_PI) return a + 2 * M_PI;
	a = std::remainder(a, 2 * M_PI);  // [-pi, pi]
	return a <= -M_PI ? a + 2 * M_PI : a;
}

}  // namespace mrpt_gbaram
