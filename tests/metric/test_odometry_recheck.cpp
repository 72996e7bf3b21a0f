/* Odometry that reads forward while the robot backs up (OdometryRecheck.h).
 * FR079's odometry does this for up to 6 s; with the plain odometry prior
 * the pose walks off the map a few centimetres per scan. Here: the rule on
 * its own, and the builder in the simulated corridor loop (SimWorld.h),
 * driving forward, backing up 3 m and driving on, its odometry reading
 * forward all the way. Measured (2026-12-25, seeds 1-3): ATE 0.034 / 0.039
 * / 0.034 m with the recheck, 0.758 / 0.852 / 0.861 m without. */
#include <gtest/gtest.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/system/datetime.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>
#include <mrpt_gbaram/eval/TrajectoryError.h>
#include <mrpt_gbaram/metric/OdometryRecheck.h>

#include <BadOptions.h>
#include <SimRun.h>
#include <SimWorld.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

using mrpt_gbaram::OdometryRecheck;

TEST(OdometryRecheck, ReMatchesOnlyBelowTheRecentLevel)
{
	OdometryRecheck r;
	r.configure(0.03, 0.5, 0.1);
	EXPECT_FALSE(r.needed(0.1)) << "no level before the first scan";
	for (int i = 0; i < 300; i++) r.observe(0.95);
	EXPECT_FALSE(r.needed(0.93));
	EXPECT_TRUE(r.needed(0.91));
	// The level follows the scores kept, slowly (about the last 50 scans):
	// ten scans at 0.85 leave it near 0.93, a long stretch brings it down.
	for (int i = 0; i < 10; i++) r.observe(0.85);
	EXPECT_TRUE(r.needed(0.88));
	for (int i = 0; i < 300; i++) r.observe(0.85);
	EXPECT_FALSE(r.needed(0.83));
	EXPECT_TRUE(r.needed(0.81));
	// Or the odometry predicts 0.1 m or more from the constant velocity.
	EXPECT_FALSE(r.needed(0.85, 0.09));
	EXPECT_TRUE(r.needed(0.85, 0.11));

	OdometryRecheck off;
	off.configure(0, 0.5, 0.1);
	for (int i = 0; i < 5; i++) off.observe(0.95);
	EXPECT_FALSE(off.needed(0.2, 1.0)) << "drop 0 is off";
}

TEST(OdometryRecheck, KeepsTheLaserOnlyWhenItRemovesMostOfTheMisfit)
{
	OdometryRecheck r;
	r.configure(0.03, 0.5, 0.1);
	// FR079, backing up: the laser alone removes 81-97% of the misfit.
	EXPECT_TRUE(r.prefer(0.995, 0.936));
	EXPECT_TRUE(r.prefer(0.988, 0.936));
	// ACES, another peak along a corridor: only less bad (8-30%).
	EXPECT_FALSE(r.prefer(0.868, 0.841));
	EXPECT_FALSE(r.prefer(0.934, 0.906));
	EXPECT_FALSE(r.prefer(0.90, 0.92)) << "a worse laser match";
	EXPECT_EQ(r.rechecks(), 5u);
	EXPECT_EQ(r.taken(), 2u);
	r.reset();
	EXPECT_EQ(r.rechecks(), 0u);
	EXPECT_FALSE(r.needed(0.0)) << "reset forgets the level";
}

namespace
{
struct ReversingRun
{
	mrpt_gbaram::Trajectory gt;
	std::vector<mrpt::poses::CPose2D> odometry;	 //!< reads forward throughout
	std::vector<mrpt::obs::CObservation2DRangeScan::Ptr> scans;
};

/** Along the bottom corridor (y = 1) at 0.5 m/s and 5 scans/s: forward
 * from x = 4 for 12 s, backwards 3 m, forward again for 12 s. The odometry
 * integrates the speed's magnitude, so it reads 0.2 m per scan too far
 * while the robot backs up, and is exact otherwise. */
const ReversingRun& reversingRun()
{
	static const ReversingRun run = [] {
		ReversingRun r;
		const double hz = 5, v = 0.5;
		double x = 4, odo = 0, t = 0;
		auto add = [&](double vel, double seconds) {
			for (int i = 0; i < static_cast<int>(seconds * hz); i++)
			{
				const double tq = mrpt::Clock::toDouble(mrpt::Clock::fromDouble(t));
				r.gt.push_back({tq, {x, 1.0, 0.0}});
				r.odometry.emplace_back(odo, 0.0, 0.0);
				x += vel / hz;
				odo += std::abs(vel) / hz;
				t += 1 / hz;
			}
		};
		add(v, 12);
		add(-v, 6);
		add(v, 12);
		gbaram_test::ScanSimOptions so;
		so.beams = 361;
		so.rangeNoiseStd = 0.015;
		r.scans = gbaram_test::simulateScans(gbaram_test::makeCorridorLoopWorld(), r.gt, so);
		return r;
	}();
	return run;
}

double runAte(double recheckDrop, uint64_t seed, std::size_t* overruled = nullptr)
{
	const auto& r = reversingRun();
	mrpt_gbaram::TGBARAMParams p;
	p.builder.use_odometry = true;
	p.builder.seed = seed;
	p.builder.odometry_recheck_drop = recheckDrop;
	auto b = gbaram_test::builderAtStart(r.gt, p);
	for (std::size_t i = 0; i < r.scans.size(); i++)
		b->processScan(*r.scans[i], std::optional<mrpt::poses::CPose2D>(r.odometry[i]));
	if (overruled) *overruled = b->odometryRecheck().taken();
	const double ate = mrpt_gbaram::absoluteTrajectoryError(b->trajectory(), r.gt).rmse_m;
	std::printf(
		"[ recheck  ] drop %.2f seed %llu: ATE %.3f m\n", recheckDrop,
		static_cast<unsigned long long>(seed), ate);
	return ate;
}
}  // namespace

TEST(OdometryRecheck, BackingUpWithForwardOdometryStaysOnTheTruth)
{
	for (uint64_t seed : {1, 2, 3})
	{
		std::size_t overruled = 0;
		const double with = runAte(0.03, seed, &overruled);
		const double without = runAte(0.0, seed);
		EXPECT_LT(with, 0.10) << "seed " << seed;
		EXPECT_GE(overruled, 1u) << "seed " << seed;
		// Without the recheck the prior drags the pose along the odometry.
		EXPECT_GT(without, 2 * with) << "seed " << seed;
	}
}

TEST(OdometryRecheck, OptionsAreValidatedNamingTheKey)
{
	gbaram_test::expectRefusedNamingTheKey<mrpt_gbaram::TBuilderOptions>(
		"GBARAM",
		{{"odometry_recheck_drop", "-0.1"},
		 {"odometry_recheck_drop", "nan"},
		 {"odometry_recheck_share", "1.5"},
		 {"odometry_recheck_share", "x"},
		 {"odometry_recheck_gap", "-1"},
		 {"odometry_recheck_gap", "inf"}});
}
