/* Bias of the scan matcher against a map built from the TRUE poses (issue
 * #10: why the simulated corridor ring drifts in heading without people).
 * One lap of the corridor loop (SimWorld.h); the even scans are inserted at
 * their true poses, each odd scan is matched with the truth as prediction,
 * and the mean error over the lap is the bias: what one match adds to the
 * drift when a SLAM run inserts it. Fixed seeds; the truth is the simulated
 * path, never the matcher's own output. */
#include <gtest/gtest.h>
#include <mrpt/core/bits_math.h>
#include <mrpt/math/wrap2pi.h>
#include <mrpt_gbaram/metric/GridMapper.h>
#include <mrpt_gbaram/metric/SSGA.h>
#include <mrpt_gbaram/metric/ScanBeams.h>
#include <mrpt_gbaram/metric/ScanMatcher.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "SimWorld.h"

using namespace mrpt_gbaram;

namespace
{
struct Lap
{
	Trajectory gt;
	std::vector<mrpt::obs::CObservation2DRangeScan::Ptr> scans;
};

const Lap& lap()
{
	static const Lap l = [] {
		Lap r;
		r.gt = gbaram_test::makeLoopTrajectory();
		gbaram_test::ScanSimOptions so;	 // 270 deg, 30 m
		so.beams = 361;
		so.rangeNoiseStd = 0.015;
		so.seed = 11;
		r.scans = gbaram_test::simulateScans(gbaram_test::makeCorridorLoopWorld(), r.gt, so);
		return r;
	}();
	return l;
}

struct Bias
{
	double along = 0, across = 0;  //!< mean, in the robot's frame [m]
	double heading = 0, headingRms = 0;	 //!< mean, rms [deg]
};

Bias measure(const TGridOptions& g, const char* name)
{
	const auto& l = lap();
	GridMapper map(g);
	for (std::size_t i = 0; i < l.scans.size(); i += 2)
		map.insert(*l.scans[i], makeScanBeams(*l.scans[i], 0.05f), l.gt[i].pose);
	const ScanMatcher matcher(TSSGAOptions{}, TMatcherOptions{});
	std::mt19937_64 rng(1);
	Bias b;
	std::size_t n = 0;
	for (std::size_t i = 1; i < l.scans.size(); i += 2)
	{
		const auto& t = l.gt[i].pose;
		const auto m = matcher.match(map, makeScanBeams(*l.scans[i], 0.05f), t, rng);
		const double dx = m.pose.x - t.x, dy = m.pose.y - t.y;
		const double dphi = mrpt::RAD2DEG(mrpt::math::wrapToPi(m.pose.phi - t.phi));
		b.along += std::cos(t.phi) * dx + std::sin(t.phi) * dy;
		b.across += -std::sin(t.phi) * dx + std::cos(t.phi) * dy;
		b.heading += dphi;
		b.headingRms += dphi * dphi;
		n++;
	}
	b.along /= n;
	b.across /= n;
	b.heading /= n;
	b.headingRms = std::sqrt(b.headingRms / n);
	std::printf(
		"[ bias     ] %s: %zu matches, mean along %+.4f m, across %+.4f m, heading %+.4f deg "
		"(rms %.3f deg)\n",
		name, n, b.along, b.across, b.heading, b.headingRms);
	return b;
}
}  // namespace

TEST(MatcherBias, TableIGridMatchesTheTruthWithoutBias)
{
	// The paper's Table I grid stamps the field where its own samples put
	// the endpoints. Unbiased here, so a wrong beam angle or a frame
	// convention slipping (MRPT's aperture / N insertion gave about -0.07
	// deg a match) shows up as a bias.
	TGridOptions g;
	g.grid_update = GridUpdateMode::TableI;
	g.field_min_value = 0.5;  // occupied or partially occupied
	const Bias b = measure(g, "Table I grid");
	EXPECT_LT(std::abs(b.heading), 0.015);
	EXPECT_LT(std::abs(b.along), 0.002);
	EXPECT_LT(std::abs(b.across), 0.002);
	EXPECT_LT(b.headingRms, 0.2);
}

TEST(MatcherBias, BayesGridHeadingBiasStaysBounded)
{
	// The default grid (MRPT's log-odds insertion) stamps the field only
	// where the grid still holds a hit after the update. The wall cells its
	// rays clear are not random, and the matcher turns by about -0.035 deg a
	// match (measured 2026-12-22, 1081 or 361 beams alike; half of it at
	// 0.025 m cells). That is the -2.4 deg a lap of the simulated ring
	// without people. docs/ACCURACY.md ("Heading drift in the simulated
	// ring") has what was tried. This bound catches it getting worse.
	const Bias b = measure(TGridOptions{}, "default (Bayes) grid");
	EXPECT_LT(std::abs(b.heading), 0.06);
	EXPECT_LT(std::abs(b.along), 0.01);
	EXPECT_LT(std::abs(b.across), 0.002);
}
