/* The builder in a long, bare building (SimCorridors.h: 64 m corridors with
 * a door recess every 8 m, one closed lap of 146 m at 1 m/s), without and
 * with odometry that lags by 0.3 s, slips for 2 s while the robot stands
 * still and jumps once by 1 m and 4 deg. Ground truth is the simulated
 * path. Also: degenerate scans are counted where the fitness is flat, and
 * hardly anywhere in the feature-rich SimWorld loop. */
#include <gtest/gtest.h>
#include <mrpt/core/bits_math.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>
#include <mrpt_gbaram/eval/TrajectoryError.h>

#include <BadOptions.h>
#include <SimCorridors.h>
#include <SimRun.h>

#include <cmath>
#include <cstdio>

using mrpt_gbaram::TGBARAMParams;

namespace
{
const gbaram_test::CorridorRun& corridorRun()
{
	static const gbaram_test::CorridorRun r = gbaram_test::simulateCorridorRun();
	return r;
}

struct RunResult
{
	double ate = 0, drift = 0;	//!< ATE rmse [m]; heading drift [rad / 100 m]
	std::size_t degenerate = 0, scans = 0, rejected = 0;
	std::optional<double> offset;
};

/** The odometry gate and the degeneracy prior on: they are off by default
 * (BuilderOptions.h says why), and this world is what they are for. */
TGBARAMParams gatedParams()
{
	TGBARAMParams p;
	p.builder.odometry_gate = true;
	p.builder.degeneracy_prior = mrpt_gbaram::TBuilderOptions::DegeneracyPrior::Odometry;
	return p;
}

RunResult runCorridor(bool odometry, uint64_t seed, TGBARAMParams p = gatedParams())
{
	const auto& r = corridorRun();
	p.builder.seed = seed;
	p.builder.use_odometry = odometry;
	auto b = gbaram_test::builderAtStart(r.gt, p);
	for (std::size_t i = 0; i < r.scans.size(); i++) b->processScan(*r.scans[i], r.odometry[i]);
	RunResult out;
	out.ate = mrpt_gbaram::absoluteTrajectoryError(b->trajectory(), r.gt).rmse_m;
	out.drift = gbaram_test::headingDriftPer100m(b->trajectory(), r.gt, r.pathS);
	out.degenerate = b->degenerateScans();
	out.scans = r.scans.size();
	out.rejected = b->odometryGate().rejected();
	out.offset = b->odometryTimeOffset();
	std::printf(
		"corridor odometry=%d seed=%llu: ATE %.3f m, heading drift %.2f deg/100 m, degenerate "
		"%zu of %zu, jumps refused %zu, time offset %s%.2f s\n",
		odometry, static_cast<unsigned long long>(seed), out.ate, mrpt::RAD2DEG(out.drift),
		out.degenerate, out.scans, out.rejected, out.offset ? "" : "(none) ",
		out.offset.value_or(0.0));
	return out;
}
}  // namespace

TEST(Corridor, WorldIsLongAndClosed)
{
	const auto& r = corridorRun();
	EXPECT_GT(r.length, 140.0);
	EXPECT_NEAR(r.gt.front().pose.x, r.gt.back().pose.x, 0.2);
	EXPECT_NEAR(r.gt.front().pose.y, r.gt.back().pose.y, 0.2);
	EXPECT_EQ(r.odometry.size(), r.scans.size());
}

// Without odometry the estimate still sticks at the start of the first
// corridor (the map holds one scan, its far walls are dotted and the dots
// hold the pose): ATE > 10 m, a known failure, not asserted here. What holds
// there: the heading, and the flat scans are found.
TEST(Corridor, WithAndWithoutOdometry)
{
	for (uint64_t seed : {1, 2})
	{
		const RunResult off = runCorridor(false, seed);
		const RunResult on = runCorridor(true, seed);
		// With odometry (lag 0.3 s, a 2 s slip, a 1 m jump, 2% scale and
		// 0.5 deg/m heading errors): the jump is refused, the map holds.
		EXPECT_LT(on.ate, 2.0) << "seed " << seed;
		EXPECT_LE(on.ate, 1.2 * off.ate) << "seed " << seed;
		EXPECT_GE(on.rejected, 1u) << "the jump is refused, seed " << seed;
		ASSERT_TRUE(on.offset.has_value());
		EXPECT_NEAR(*on.offset, 0.3, 0.05) << "seed " << seed;
		// Long straight walls hold the heading (the odometry alone drifts
		// by 50 deg / 100 m).
		EXPECT_LT(std::abs(mrpt::RAD2DEG(off.drift)), 4.0) << "deg / 100 m, seed " << seed;
		EXPECT_LT(std::abs(mrpt::RAD2DEG(on.drift)), 4.0) << "deg / 100 m, seed " << seed;
		// Most of the lap is flat along the corridor.
		EXPECT_GT(off.degenerate, off.scans / 4) << "seed " << seed;
		EXPECT_GT(on.degenerate, on.scans / 4) << "seed " << seed;
	}
}

TEST(Corridor, FeatureRichWorldIsHardlyDegenerate)
{
	const auto laps = gbaram_test::simulateLaps(1);
	auto b = gbaram_test::builderAtStart(laps.gt);
	for (const auto& s : laps.scans) b->processScan(*s);
	std::printf("SimWorld loop: degenerate %zu of %zu\n", b->degenerateScans(), laps.scans.size());
	EXPECT_LE(b->degenerateScans(), laps.scans.size() / 50);
}

TEST(Corridor, NewOptionsAreValidated)
{
	gbaram_test::expectRefusedNamingTheKey<mrpt_gbaram::TBuilderOptions>(
		"GBARAM",
		{{"degeneracy_ratio", "-0.1"},
		 {"degeneracy_ratio", "1.5"},
		 {"odometry_gate_xy", "0"},
		 {"odometry_gate_phi_deg", "-2"},
		 {"odometry_jump_factor", "0.5"},
		 {"odometry_max_time_offset", "nan"},
		 {"degeneracy_prior", "sometimes"}});
}
