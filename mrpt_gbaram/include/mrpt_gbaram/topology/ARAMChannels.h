/* mrpt_gbaram — the input channels of the paper's Bayesian ARAM (§II.B):
 * the robot pose from the SSGA and the laser scan, as fixed-length vectors
 * for BayesianARAM.
 *
 * Vigilance with the paper's values (S_MAX = 1, sigma2_init = 0.01 per
 * dimension): a fresh node has log det Sigma = dim * log(0.01) (-13.8 for
 * the pose, -147 for 32 laser sectors), far below log S_MAX = 0. The test
 * of eq. 13 then fails only when the product of the variances grows past 1,
 * i.e. when the geometric mean of the variances exceeds 1. The laser
 * channel never gets there (its values lie in [0, 1], so its variances
 * stay below about 0.25). The pose channel hardly: for a fresh node and an
 * input d meters away in x only, the tentative covariance (eq. 16) has
 * det = (0.005 + d^2/8) * 0.005^2, which reaches 1 at d ~ 570 m. So the map
 * has few, large places. That is why S_MAX is per channel and configurable:
 * a practical value is a per-dimension variance budget, e.g.
 * S_MAX,k = s^(2 dim_k) for a typical spread s per dimension. */
#pragma once

#include <mrpt/math/TPose2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt_gbaram/topology/BayesianARAM.h>

#include <cstddef>
#include <vector>

namespace mrpt_gbaram
{
/** Pose channel input: (x [m], y [m], theta [rad] wrapped to (-pi, pi]). */
std::vector<double> encodePose(const mrpt::math::TPose2D& p);

/** Spec of the pose channel, named "pose": dim 3, theta circular. Paper
 * defaults: alpha_odo = 0.2, S_MAX = 1, sigma2_init = 0.01. */
ARAMChannelSpec poseChannelSpec(double alpha = 0.2, double s_max = 1.0, double sigma2_init = 0.01);

/** Laser channel input: the ranges min-pooled into `sectors` equal angular
 * sectors over the scan's aperture (sector 0 at -aperture/2, i.e. the
 * robot's right, whatever the scan direction), divided by max_range and
 * clamped to [0, 1]. Invalid beams (validity flag off, range <= 0 or not
 * finite) are ignored; a sector without valid beams is 1 (max range).
 * max_range <= 0 uses the scan's own maxRange. Throws std::invalid_argument
 * if sectors == 0 or no positive max range is available. */
std::vector<double> encodeScan(
	const mrpt::obs::CObservation2DRangeScan& scan, std::size_t sectors, double max_range);

/** Spec of the laser channel, named "laser": dim = sectors, no circular
 * dimension. Paper defaults: alpha_laser = 0.8, S_MAX = 1,
 * sigma2_init = 0.01. */
ARAMChannelSpec laserChannelSpec(
	std::size_t sectors, double alpha = 0.8, double s_max = 1.0, double sigma2_init = 0.01);

/** The paper's two channels, in this order: pose (alpha 0.2), laser (alpha
 * 0.8, `sectors` dims); S_MAX = 1 and sigma2_init = 0.01 for both. */
std::vector<ARAMChannelSpec> paperChannels(std::size_t sectors);

/** The paper's ARAM set-up, the place layer's default (PlaceLayer;
 * TGBARAMParams starts from it, then changes S_MAX and the floor):
 * paperChannels(sectors), P_init = 1, var_floor_ratio 0.01, scan_max_range
 * 0 (the scan's own maxRange). */
TARAMOptions paperARAMOptions(std::size_t sectors = 32);

}  // namespace mrpt_gbaram
