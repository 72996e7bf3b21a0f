// The constant-velocity motion prior (MotionPrior.h): what it predicts
// from the poses it was given, with the last step's velocity and with the
// median of the last N steps' ([GBARAM] cv_velocity_median_steps).
#include <gtest/gtest.h>
#include <mrpt/core/bits_math.h>
#include <mrpt_gbaram/metric/MotionPrior.h>

#include <cmath>

using mrpt::math::TPose2D;
using mrpt_gbaram::MotionPrior;

namespace
{
MotionPrior makePrior(unsigned medianSteps)
{
	MotionPrior m;
	m.configure(false, 1.0, 1.0, 1.5, mrpt::DEG2RAD(120.0), medianSteps);
	return m;
}

/** Drives `m` along +x at 0.5 m/s, one pose every 0.1 s, for `n` poses
 * from t = 0; returns the time of the last one. */
double driveStraight(MotionPrior& m, int n)
{
	for (int i = 0; i < n; i++) m.update(0.1 * i, {0.05 * i, 0, 0}, std::nullopt);
	return 0.1 * (n - 1);
}
}  // namespace

TEST(MotionPrior, SteadyMotionIsPredictedTheSameEitherWay)
{
	for (const unsigned median : {1u, 3u, 5u, 9u})
	{
		auto m = makePrior(median);
		const double t = driveStraight(m, 6);
		const TPose2D p = m.predict(t + 0.1, std::nullopt);
		EXPECT_NEAR(p.x, 0.30, 1e-9) << "median " << median;
		EXPECT_NEAR(p.y, 0.0, 1e-9);
		EXPECT_NEAR(p.phi, 0.0, 1e-9);
	}
}

TEST(MotionPrior, OneSlidMatchIsNotExtrapolatedWithTheMedian)
{
	// Five steps of 0.05 m, then one match that slid 0.40 m in 0.1 s.
	auto run = [](unsigned median) {
		auto m = makePrior(median);
		double t = driveStraight(m, 5);
		t += 0.1;
		m.update(t, {0.20 + 0.40, 0, 0}, std::nullopt);
		return m.predict(t + 0.1, std::nullopt).x - 0.60;
	};
	// The last step alone: 4 m/s, capped at cv_max_speed (1.5 m/s).
	EXPECT_NEAR(run(1), 0.15, 1e-9);
	// The median of (0.5, 0.5, 4) m/s, or of five: the robot's own speed.
	EXPECT_NEAR(run(3), 0.05, 1e-9);
	EXPECT_NEAR(run(5), 0.05, 1e-9);
}

TEST(MotionPrior, TwoSlidMatchesInARowPassAMedianOfThreeButNotOfFive)
{
	// Steps of 0.05 m, then two matches in a row that each slid 0.08 m
	// (0.8 m/s, under the speed cap).
	auto run = [](unsigned median) {
		auto m = makePrior(median);
		double t = driveStraight(m, 6);
		m.update(t + 0.1, {0.25 + 0.08, 0, 0}, std::nullopt);
		m.update(t + 0.2, {0.33 + 0.08, 0, 0}, std::nullopt);
		return m.predict(t + 0.3, std::nullopt).x - 0.41;
	};
	EXPECT_NEAR(run(3), 0.08, 1e-9);
	EXPECT_NEAR(run(5), 0.05, 1e-9);
}

TEST(MotionPrior, AnEvenNumberOfStepsTakesTheMeanOfTheMiddleTwo)
{
	auto m = makePrior(4);
	for (int i = 0; i < 4; i++) m.update(0.1 * i, {0.02 * i * (i + 1) / 2, 0, 0}, std::nullopt);
	m.update(0.4, {0.12 + 0.10, 0, 0}, std::nullopt);
	// Steps of 0.02, 0.04, 0.06, 0.10 m in 0.1 s: the middle two are 0.4
	// and 0.6 m/s.
	EXPECT_NEAR(m.predict(0.5, std::nullopt).x - 0.22, 0.05, 1e-9);
}

TEST(MotionPrior, TheMedianNeedsThreeStepsAndResetForgetsThem)
{
	auto m = makePrior(3);
	m.update(0.0, {0, 0, 0}, std::nullopt);
	m.update(0.1, {0.05, 0, 0}, std::nullopt);
	m.update(0.2, {0.25, 0, 0}, std::nullopt);	// 2 m/s, capped to 1.5
	// Two steps only: the last one is used.
	EXPECT_NEAR(m.predict(0.3, std::nullopt).x - 0.25, 0.15, 1e-9);
	m.reset();
	m.update(1.0, {0, 0, 0}, std::nullopt);
	m.update(1.1, {0.03, 0, 0}, std::nullopt);
	EXPECT_NEAR(m.predict(1.2, std::nullopt).x - 0.03, 0.03, 1e-9);
}

TEST(MotionPrior, TurningIsNotDelayedByTheMedian)
{
	// Straight, then the robot starts turning at 30 deg/s: the rotation
	// velocity is the last step's, so the first turning step is predicted
	// on at once.
	auto m = makePrior(5);
	double t = driveStraight(m, 5);
	t += 0.1;
	m.update(t, {0.25, 0, mrpt::DEG2RAD(3.0)}, std::nullopt);
	const TPose2D p = m.predict(t + 0.1, std::nullopt);
	EXPECT_NEAR(mrpt::RAD2DEG(p.phi), 6.0, 1e-6);
}
