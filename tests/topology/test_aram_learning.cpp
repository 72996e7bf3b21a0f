/* Learning in the multi-channel Bayesian ARAM (paper §II.B, Algorithm 2 and
 * eqs. 15-18): node creation and update, the variance floor and the circular
 * heading. All expected values are worked out by hand (in the comments). */
#include <AramOptions.h>
#include <gtest/gtest.h>
#include <mrpt/math/wrap2pi.h>
#include <mrpt_gbaram/topology/ARAMChannels.h>
#include <mrpt_gbaram/topology/BayesianARAM.h>

#include <cmath>
#include <limits>
#include <stdexcept>

using namespace mrpt_gbaram;
using gbaram_test::chan;
using gbaram_test::laser8;
using gbaram_test::poseLaser8;
using gbaram_test::withChannels;

// ---------------------------------------------------------------------------
// Algorithm 2: node creation and update
// ---------------------------------------------------------------------------
TEST(BayesianARAM, FirstInputMakesOneNode)
{
	BayesianARAM aram(paperARAMOptions());	// the paper's: pose + 32 laser sectors
	const ARAMInput x{encodePose({1.0, 2.0, 0.5}), std::vector<double>(32, 0.4)};
	const auto r = aram.learn(x);
	EXPECT_TRUE(r.created);
	EXPECT_EQ(r.winner, 0u);
	EXPECT_FALSE(r.previous_winner.has_value());
	EXPECT_EQ(r.tried, 0u);
	EXPECT_TRUE(r.posterior.empty());
	ASSERT_EQ(aram.size(), 1u);
	const auto& n = aram.nodes()[0];
	EXPECT_EQ(n.channels[0].mean, x[0]);  // mu = x
	EXPECT_EQ(n.channels[1].mean, x[1]);
	EXPECT_EQ(n.channels[1].var, std::vector<double>(32, 0.01));  // sigma2_init
	EXPECT_EQ(n.N, 1.0);
	EXPECT_EQ(n.prior, 1.0);  // P_init = 1
}

TEST(BayesianARAM, SameInputUpdatesThatNode)
{
	BayesianARAM aram(paperARAMOptions());
	const ARAMInput x{encodePose({1.0, 2.0, 0.5}), std::vector<double>(32, 0.4)};
	aram.learn(x);
	for (int i = 0; i < 2; i++)
	{
		const auto r = aram.learn(x);
		EXPECT_FALSE(r.created);
		EXPECT_EQ(r.winner, 0u);
		ASSERT_TRUE(r.previous_winner.has_value());
		EXPECT_EQ(*r.previous_winner, 0u);
		EXPECT_EQ(r.tried, 1u);
		ASSERT_EQ(r.posterior.size(), 1u);
		EXPECT_NEAR(r.posterior[0], 1.0, 1e-12);
	}
	ASSERT_EQ(aram.size(), 1u);
	EXPECT_EQ(aram.nodes()[0].N, 3.0);
	// Same input: the mean stays, the variance shrinks by eq. 16:
	// 0.01 * 1/2 * 2/3 = 0.01/3.
	EXPECT_NEAR(aram.nodes()[0].channels[0].mean[0], 1.0, 1e-12);
	EXPECT_NEAR(aram.nodes()[0].channels[1].var[5], 0.01 / 3, 1e-15);
}

TEST(BayesianARAM, FarInputInAnyChannelMakesNewNode)
{
	BayesianARAM aram(poseLaser8());
	const ARAMInput A{encodePose({0, 0, 0}), laser8(0.3)};
	// Far in the pose only: tentative var_x = 0.005 + 0.5 * 2.5^2 = 3.13,
	// det = 3.13 * 0.005^2 = 7.8e-5 > 1e-6 = S_MAX,pose.
	const ARAMInput B{encodePose({5, 0, 0}), laser8(0.3)};
	// Far in the laser only: tentative var = 0.005 + 0.5 * 0.25^2 = 0.036
	// per sector, det = 0.036^8 = 3e-12 > 1e-16 = S_MAX,laser.
	const ARAMInput C{encodePose({0, 0, 0}), laser8(0.8)};

	EXPECT_TRUE(aram.learn(A).created);
	auto r = aram.learn(B);
	EXPECT_TRUE(r.created);
	EXPECT_EQ(r.winner, 1u);
	ASSERT_TRUE(r.previous_winner.has_value());
	EXPECT_EQ(*r.previous_winner, 0u);	// the caller links 0 -> 1
	EXPECT_EQ(r.tried, 1u);	 // only node 0 existed and it failed

	r = aram.learn(C);
	EXPECT_TRUE(r.created);
	EXPECT_EQ(r.winner, 2u);
	EXPECT_EQ(*r.previous_winner, 1u);
	EXPECT_EQ(r.tried, 2u);	 // both older nodes failed

	r = aram.learn(A);	// back to the first place
	EXPECT_FALSE(r.created);
	EXPECT_EQ(r.winner, 0u);
	EXPECT_EQ(*r.previous_winner, 2u);
	EXPECT_EQ(aram.size(), 3u);
}

TEST(BayesianARAM, ThirdChannelNeedsNoChange)
{
	// A camera descriptor as a third channel: only options and inputs change.
	auto ch = poseLaser8().channels;
	ch[0].alpha = 0.2;
	ch[1].alpha = 0.5;
	ch.push_back(chan("camera", 16, 0.3, std::pow(0.01, 16)));
	BayesianARAM aram(withChannels(ch, 0.01));
	const ARAMInput A{encodePose({0, 0, 0}), laser8(0.3), std::vector<double>(16, 0.0)};
	ARAMInput B = A;
	B[2].assign(16, 1.0);  // another view at the same pose and scan
	EXPECT_TRUE(aram.learn(A).created);
	EXPECT_FALSE(aram.learn(A).created);
	EXPECT_TRUE(aram.learn(B).created);
	EXPECT_EQ(aram.nodes()[1].channels.size(), 3u);
	EXPECT_EQ(aram.nodes()[1].channels[2].mean, B[2]);
}

TEST(BayesianARAM, InputShapeIsChecked)
{
	BayesianARAM aram(poseLaser8());
	EXPECT_THROW(aram.learn({encodePose({0, 0, 0})}), std::invalid_argument);
	EXPECT_THROW(
		aram.learn({encodePose({0, 0, 0}), laser8(0.3), laser8(0.3)}), std::invalid_argument);
	EXPECT_THROW(
		aram.learn({encodePose({0, 0, 0}), std::vector<double>(7, 0.3)}), std::invalid_argument);
	EXPECT_THROW(
		aram.learn({{0, std::numeric_limits<double>::quiet_NaN(), 0}, laser8(0.3)}),
		std::invalid_argument);
	EXPECT_EQ(aram.size(), 0u);
	EXPECT_THROW((void)aram.recognize({encodePose({0, 0, 0}), laser8(0.3)}), std::logic_error);
}

// ---------------------------------------------------------------------------
// Eqs. 15-18 by hand
// ---------------------------------------------------------------------------
TEST(BayesianARAM, LearningMatchesHandComputation)
{
	// One 2-D channel, sigma2_init = 0.01, S_MAX = 1e-3, floor negligible.
	BayesianARAM aram(withChannels({chan("p", 2, 1.0, 1e-3)}, 1e-6));
	auto mean = [&](std::size_t j) { return aram.nodes()[j].channels[0].mean; };
	auto var = [&](std::size_t j) { return aram.nodes()[j].channels[0].var; };
	const double tol = 1e-12;

	// x1 = (0, 0): new node 0, mu = (0, 0), sigma2 = (0.01, 0.01), N = 1.
	aram.learn({{0.0, 0.0}});

	// x2 = (0.2, -0.1), N = 1:
	// eq. 15: mu = 1/2 (0, 0) + 1/2 (0.2, -0.1) = (0.1, -0.05)
	// eq. 16: x - mu_new = (0.1, -0.05)
	//   sigma2 = 1/2 (0.01, 0.01) + 1/2 (0.01, 0.0025) = (0.01, 0.00625)
	//   (vigilance on it: det = 6.25e-5 <= 1e-3, passes)
	// eq. 18: N = 2
	auto r = aram.learn({{0.2, -0.1}});
	EXPECT_FALSE(r.created);
	EXPECT_NEAR(mean(0)[0], 0.1, tol);
	EXPECT_NEAR(mean(0)[1], -0.05, tol);
	EXPECT_NEAR(var(0)[0], 0.01, tol);
	EXPECT_NEAR(var(0)[1], 0.00625, tol);
	EXPECT_EQ(aram.nodes()[0].N, 2.0);

	// x3 = (0.4, 0.1), N = 2:
	// eq. 15: mu = 2/3 (0.1, -0.05) + 1/3 (0.4, 0.1) = (0.2, 0.0)
	// eq. 16: x - mu_new = (0.2, 0.1)
	//   sigma2 = 2/3 (0.01, 0.00625) + 1/3 (0.04, 0.01) = (0.02, 0.0075)
	//   (det = 1.5e-4 <= 1e-3, passes); N = 3
	r = aram.learn({{0.4, 0.1}});
	EXPECT_FALSE(r.created);
	EXPECT_NEAR(mean(0)[0], 0.2, tol);
	EXPECT_NEAR(mean(0)[1], 0.0, tol);
	EXPECT_NEAR(var(0)[0], 0.02, tol);
	EXPECT_NEAR(var(0)[1], 0.0075, tol);
	EXPECT_EQ(aram.nodes()[0].N, 3.0);
	EXPECT_NEAR(aram.nodes()[0].prior, 1.0, tol);

	// x4 = (10, 10): tentative mu = (2.65, 2.5), x - mu = (7.35, 7.5),
	// sigma2 = 3/4 (0.02, 0.0075) + 1/4 (54.02, 56.25), det ~ 190 > 1e-3:
	// fails -> new node 1. (Tested BEFORE the update, node 0 would pass with
	// det 1.5e-4 and take this far input.)
	// eq. 17: P = N_j / sum N = (3/4, 1/4).
	r = aram.learn({{10.0, 10.0}});
	ASSERT_TRUE(r.created);
	ASSERT_EQ(aram.size(), 2u);
	EXPECT_EQ(r.winner, 1u);
	EXPECT_NEAR(aram.nodes()[0].prior, 0.75, tol);
	EXPECT_NEAR(aram.nodes()[1].prior, 0.25, tol);
	EXPECT_EQ(var(1), (std::vector<double>{0.01, 0.01}));

	// x5 = (10, 10.1) -> node 1 (N = 1):
	// mu = (10, 10.05); x - mu_new = (0, 0.05);
	// sigma2 = 1/2 (0.01, 0.01) + 1/2 (0, 0.0025) = (0.005, 0.00625)
	// N = (3, 2) -> P = (3/5, 2/5).
	r = aram.learn({{10.0, 10.1}});
	EXPECT_FALSE(r.created);
	EXPECT_EQ(r.winner, 1u);
	EXPECT_NEAR(mean(1)[0], 10.0, tol);
	EXPECT_NEAR(mean(1)[1], 10.05, tol);
	EXPECT_NEAR(var(1)[0], 0.005, tol);
	EXPECT_NEAR(var(1)[1], 0.00625, tol);
	EXPECT_EQ(aram.nodes()[1].N, 2.0);
	EXPECT_NEAR(aram.nodes()[0].prior, 0.6, tol);
	EXPECT_NEAR(aram.nodes()[1].prior, 0.4, tol);
}

TEST(BayesianARAM, VarianceFloorKeepsCovariancePositive)
{
	// Same input repeated: eq. 16 gives sigma2 = 0.01 * prod N/(N+1)
	// = 0.01 / (m + 1) after m updates, until the floor
	// var_floor_ratio * sigma2_init = 0.01 * 0.01 = 1e-4 stops it.
	BayesianARAM aram(withChannels({chan("p", 2, 1.0, 1.0)}, 0.01));
	aram.learn({{1.0, 1.0}});
	for (int m = 1; m <= 50; m++) aram.learn({{1.0, 1.0}});
	EXPECT_NEAR(aram.nodes()[0].channels[0].var[0], 0.01 / 51, 1e-15);
	for (int m = 51; m <= 200; m++) aram.learn({{1.0, 1.0}});
	EXPECT_DOUBLE_EQ(aram.nodes()[0].channels[0].var[0], 1e-4);
	EXPECT_DOUBLE_EQ(aram.nodes()[0].channels[0].var[1], 1e-4);
	EXPECT_EQ(aram.size(), 1u);
}

// ---------------------------------------------------------------------------
// Circular heading
// ---------------------------------------------------------------------------
TEST(BayesianARAM, HeadingIsCircular)
{
	const auto spec = poseChannelSpec(1.0, std::pow(0.01, 3), 0.01);
	{
		BayesianARAM aram(withChannels({spec}));
		aram.learn({encodePose({0, 0, M_PI - 0.01})});
		const auto r = aram.learn({encodePose({0, 0, -M_PI + 0.01})});
		EXPECT_FALSE(r.created);
		ASSERT_EQ(aram.size(), 1u);
		// wrapped difference 0.02 -> mean pi - 0.01 + 0.01 = pi;
		// x - mu_new = 0.01 -> sigma2 = 0.005 + 0.5 * 1e-4 = 0.00505
		const auto& g = aram.nodes()[0].channels[0];
		EXPECT_NEAR(mrpt::math::wrapToPi(g.mean[2] - M_PI), 0.0, 1e-12);
		EXPECT_NEAR(g.var[2], 0.00505, 1e-12);
	}
	{
		BayesianARAM aram(withChannels({spec}));
		aram.learn({encodePose({0, 0, 0})});
		EXPECT_TRUE(aram.learn({encodePose({0, 0, M_PI})}).created);
		EXPECT_EQ(aram.size(), 2u);
	}
	{
		// Control: the same heading pair without the circular flag is far
		// (difference 2 pi - 0.02).
		auto lin = spec;
		lin.circular.clear();
		BayesianARAM aram(withChannels({lin}));
		aram.learn({{0, 0, M_PI - 0.01}});
		EXPECT_TRUE(aram.learn({{0, 0, -M_PI + 0.01}}).created);
	}
}
