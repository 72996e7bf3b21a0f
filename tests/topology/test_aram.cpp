/* Tests of the multi-channel Bayesian ARAM (paper §II.B, eqs. 7-18) and of
 * the input encoders of its channels. All expected values are worked out by
 * hand (in the comments) or by a direct, plain-arithmetic computation. */
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt_gbaram/topology/ARAMChannels.h>
#include <mrpt_gbaram/topology/BayesianARAM.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

using namespace mrpt_gbaram;

namespace
{
ARAMChannelSpec chan(
	const std::string& name, std::size_t dim, double alpha, double s_max,
	double sigma2_init = 0.01)
{
	ARAMChannelSpec s;
	s.name = name;
	s.dim = dim;
	s.alpha = alpha;
	s.s_max = s_max;
	s.sigma2_init = sigma2_init;
	return s;
}

TARAMOptions withChannels(
	std::vector<ARAMChannelSpec> ch, double floor_ratio = 1e-6)
{
	TARAMOptions o;
	o.channels = std::move(ch);
	o.var_floor_ratio = floor_ratio;
	return o;
}

/** Pose (3, theta circular) + laser (8), S_MAX,k = det of a fresh node
 * (sigma2_init^dim): a node takes an input only if its tentative covariance
 * is no bigger than a fresh node's. */
TARAMOptions poseLaser8()
{
	auto ch = paperChannels(8);
	ch[0].s_max = std::pow(0.01, 3);
	ch[1].s_max = std::pow(0.01, 8);
	return withChannels(ch, 0.01);
}

std::vector<double> laser8(double v) { return std::vector<double>(8, v); }

std::string thrownMessage(const std::function<void()>& f)
{
	try
	{
		f();
	}
	catch (const std::invalid_argument& e)
	{
		return e.what();
	}
	return "(nothing thrown)";
}

double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }
}  // namespace

// ---------------------------------------------------------------------------
// Algorithm 2: node creation and update
// ---------------------------------------------------------------------------
TEST(BayesianARAM, FirstInputMakesOneNode)
{
	BayesianARAM aram;	// the paper's options: pose + 32 laser sectors
	const ARAMInput x{
		encodePose({1.0, 2.0, 0.5}), std::vector<double>(32, 0.4)};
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
	BayesianARAM aram;
	const ARAMInput x{
		encodePose({1.0, 2.0, 0.5}), std::vector<double>(32, 0.4)};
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
	const ARAMInput A{
		encodePose({0, 0, 0}), laser8(0.3), std::vector<double>(16, 0.0)};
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
		aram.learn({encodePose({0, 0, 0}), laser8(0.3), laser8(0.3)}),
		std::invalid_argument);
	EXPECT_THROW(
		aram.learn({encodePose({0, 0, 0}), std::vector<double>(7, 0.3)}),
		std::invalid_argument);
	EXPECT_THROW(
		aram.learn(
			{{0, std::numeric_limits<double>::quiet_NaN(), 0}, laser8(0.3)}),
		std::invalid_argument);
	EXPECT_EQ(aram.size(), 0u);
	EXPECT_THROW((void)aram.recognize({encodePose({0, 0, 0}), laser8(0.3)}),
				 std::logic_error);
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
// Competition in the log domain (eqs. 7-12)
// ---------------------------------------------------------------------------
TEST(BayesianARAM, LogDomainPosteriorsMatchDirectComputation)
{
	auto opts = withChannels(
		{chan("a", 2, 0.3, 1.0, 0.5), chan("b", 3, 0.7, 1.0, 0.5)});
	BayesianARAM aram(opts);
	std::vector<ARAMNode> nodes(3);
	nodes[0].channels = {{{0.0, 0.0}, {1.0, 0.5}}, {{1.0, 2.0, 0.0}, {0.8, 1.2, 2.0}}};
	nodes[0].N = 4;
	nodes[1].channels = {{{1.0, -1.0}, {0.6, 1.5}}, {{0.0, 1.0, 1.0}, {1.0, 1.0, 1.0}}};
	nodes[1].N = 1;
	nodes[2].channels = {{{-0.5, 1.0}, {2.0, 2.0}}, {{2.0, 2.0, -1.0}, {0.5, 0.7, 0.9}}};
	nodes[2].N = 5;
	aram.setNodes(nodes);
	const ARAMInput x{{0.4, -0.3}, {0.9, 1.6, 0.2}};
	// eq. 17 priors recomputed from N by setNodes: (4, 1, 5) / 10
	EXPECT_NEAR(aram.nodes()[0].prior, 0.4, 1e-15);
	EXPECT_NEAR(aram.nodes()[1].prior, 0.1, 1e-15);
	EXPECT_NEAR(aram.nodes()[2].prior, 0.5, 1e-15);

	// Direct computation: eq. 11 with exp and plain products, eq. 17 priors,
	// eq. 10 per channel, eq. 9 mix.
	const double sumN = 4 + 1 + 5;
	std::vector<std::vector<double>> post(2, std::vector<double>(3));
	for (std::size_t k = 0; k < 2; k++)
	{
		double Z = 0;
		for (std::size_t j = 0; j < 3; j++)
		{
			const auto& g = nodes[j].channels[k];
			double p = 1;
			for (std::size_t d = 0; d < g.mean.size(); d++)
			{
				const double e = x[k][d] - g.mean[d];
				p *= std::exp(-0.5 * e * e / g.var[d]) /
					std::sqrt(2 * M_PI * g.var[d]);
			}
			post[k][j] = p * nodes[j].N / sumN;
			Z += post[k][j];
		}
		for (auto& v : post[k]) v /= Z;
	}
	const auto c = aram.compete(x);
	ASSERT_EQ(c.log_posterior.size(), 2u);
	std::size_t best = 0;
	std::vector<double> M(3);
	for (std::size_t j = 0; j < 3; j++)
	{
		M[j] = 0.3 * post[0][j] + 0.7 * post[1][j];
		if (M[j] > M[best]) best = j;
	}
	for (std::size_t k = 0; k < 2; k++)
	{
		double s = 0;
		for (std::size_t j = 0; j < 3; j++)
		{
			EXPECT_NEAR(std::exp(c.log_posterior[k][j]), post[k][j], 1e-12);
			s += std::exp(c.log_posterior[k][j]);
		}
		EXPECT_NEAR(s, 1.0, 1e-12);	 // per channel
	}
	for (std::size_t j = 0; j < 3; j++) EXPECT_NEAR(c.M[j], M[j], 1e-12);
	EXPECT_EQ(c.map, best);
	EXPECT_EQ(aram.recognize(x), best);
	// learn() reports the same M_j in its first round
	const auto r = aram.learn(x);
	ASSERT_EQ(r.posterior.size(), 3u);
	for (std::size_t j = 0; j < 3; j++) EXPECT_NEAR(r.posterior[j], M[j], 1e-12);
}

TEST(BayesianARAM, SixtyDimensionsUnderflowDirectButNotInLogDomain)
{
	const std::size_t D = 60;
	BayesianARAM aram(withChannels({chan("v", D, 1.0, 1.0, 1e-4)}));
	std::vector<ARAMNode> nodes(2);
	nodes[0].channels = {{std::vector<double>(D, 0.0), std::vector<double>(D, 1e-4)}};
	nodes[1].channels = {{std::vector<double>(D, 0.05), std::vector<double>(D, 1e-4)}};
	aram.setNodes(nodes);
	const ARAMInput x{std::vector<double>(D, 0.2)};

	// Direct: per dimension 39.9 * exp(-200) (node 0) and 39.9 * exp(-112.5)
	// (node 1); over 60 dimensions both products are 0 in double.
	double p0 = 1, p1 = 1;
	for (std::size_t d = 0; d < D; d++)
	{
		p0 *= std::exp(-0.5 * 0.04 / 1e-4) / std::sqrt(2 * M_PI * 1e-4);
		p1 *= std::exp(-0.5 * 0.0225 / 1e-4) / std::sqrt(2 * M_PI * 1e-4);
	}
	ASSERT_EQ(p0, 0.0);
	ASSERT_EQ(p1, 0.0);

	// Log domain: same priors and dets, so
	// log P(w_0|x) - log P(w_1|x) = -0.5 * 60 * (0.04 - 0.0225) / 1e-4 = -5250
	const auto c = aram.compete(x);
	ASSERT_TRUE(std::isfinite(c.log_posterior[0][0]));
	ASSERT_TRUE(std::isfinite(c.log_posterior[0][1]));
	EXPECT_NEAR(c.log_posterior[0][0], -5250.0, 1e-6);
	EXPECT_NEAR(c.log_posterior[0][1], 0.0, 1e-12);
	EXPECT_NEAR(
		std::exp(c.log_posterior[0][0]) + std::exp(c.log_posterior[0][1]), 1.0,
		1e-12);
	EXPECT_EQ(c.map, 1u);
}

// ---------------------------------------------------------------------------
// Vigilance (eqs. 13-14)
// ---------------------------------------------------------------------------
TEST(BayesianARAM, TinySMaxGivesOneNodePerInput)
{
	BayesianARAM aram(withChannels({chan("p", 2, 1.0, 1e-300)}));
	for (int i = 0; i < 5; i++)
	{
		const auto r = aram.learn({{0.0, 0.0}});  // even the same input
		EXPECT_TRUE(r.created);
		EXPECT_EQ(r.tried, std::size_t(i));	 // all existing nodes failed
	}
	EXPECT_EQ(aram.size(), 5u);
}

TEST(BayesianARAM, HugeSMaxGivesSingleNode)
{
	for (double smax : {1e300, std::numeric_limits<double>::infinity()})
	{
		BayesianARAM aram(withChannels({chan("p", 2, 1.0, smax)}));
		const double pts[5][2] = {{0, 0}, {50, -3}, {-20, 80}, {7, 7}, {1e3, 0}};
		for (const auto& p : pts) aram.learn({{p[0], p[1]}});
		ASSERT_EQ(aram.size(), 1u);
		EXPECT_EQ(aram.nodes()[0].N, 5.0);
		// eq. 15 over all inputs is their plain mean: x = 1037/5 = 207.4
		EXPECT_NEAR(aram.nodes()[0].channels[0].mean[0], 207.4, 1e-9);
	}
}

TEST(BayesianARAM, FailedWinnerIsRemovedAndNextTried)
{
	// Node 0 near the input but already wide (fails), node 1 a bit farther
	// and narrow (passes): node 0 wins the competition, fails vigilance,
	// and node 1 takes the input.
	BayesianARAM aram(withChannels({chan("p", 1, 1.0, 0.05, 0.01)}));
	std::vector<ARAMNode> nodes(2);
	// node 0: tentative sigma2 = 0.06 + (x - mu_new)^2 / 2 > 0.05 whatever x
	nodes[0].channels = {{{0.0}, {0.12}}};
	nodes[1].channels = {{{0.3}, {0.01}}};
	aram.setNodes(nodes, 1);
	const ARAMInput x{{0.1}};
	ASSERT_EQ(aram.recognize(x), 0u);
	const auto r = aram.learn(x);
	EXPECT_FALSE(r.created);
	EXPECT_EQ(r.winner, 1u);
	EXPECT_EQ(r.tried, 2u);
	EXPECT_EQ(*r.previous_winner, 1u);
	// node 1, N = 1: mu = 0.2, sigma2 = 0.005 + 0.5 * 0.1^2 = 0.01
	EXPECT_NEAR(aram.nodes()[1].channels[0].mean[0], 0.2, 1e-12);
	EXPECT_NEAR(aram.nodes()[1].channels[0].var[0], 0.01, 1e-12);
	EXPECT_EQ(aram.nodes()[0].N, 1.0);	// untouched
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
		EXPECT_NEAR(wrap(g.mean[2] - M_PI), 0.0, 1e-12);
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

// ---------------------------------------------------------------------------
// Place recognition
// ---------------------------------------------------------------------------
TEST(BayesianARAM, RecognizeFindsTheRightNode)
{
	BayesianARAM aram(poseLaser8());
	const mrpt::math::TPose2D poses[4] = {
		{0, 0, 0}, {5, 0, M_PI / 2}, {5, 5, M_PI}, {0, 5, -M_PI / 2}};
	for (int i = 0; i < 4; i++)
	{
		const auto r = aram.learn({encodePose(poses[i]), laser8(0.1 + 0.2 * i)});
		ASSERT_TRUE(r.created);
		ASSERT_EQ(r.winner, std::size_t(i));
	}
	const auto before = aram.nodes();
	for (int i = 0; i < 4; i++)
	{
		auto p = poses[i];
		p.x += 0.05;
		p.y -= 0.03;
		p.phi += 0.02;
		EXPECT_EQ(
			aram.recognize({encodePose(p), laser8(0.1 + 0.2 * i + 0.02)}),
			std::size_t(i));
	}
	EXPECT_EQ(aram.nodes(), before);  // no learning
	// A map loaded from its nodes recognizes the same way.
	BayesianARAM loaded(poseLaser8());
	loaded.setNodes(before);
	EXPECT_EQ(loaded.recognize({encodePose({5.1, 4.9, 3.1}), laser8(0.5)}), 2u);
}

// ---------------------------------------------------------------------------
// Options
// ---------------------------------------------------------------------------
TEST(TARAMOptions, PaperDefaults)
{
	const TARAMOptions o;
	ASSERT_EQ(o.channels.size(), 2u);
	EXPECT_EQ(o.channels[0].name, "pose");
	EXPECT_EQ(o.channels[0].alpha, 0.2);
	EXPECT_EQ(o.channels[1].name, "laser");
	EXPECT_EQ(o.channels[1].alpha, 0.8);
	for (const auto& c : o.channels)
	{
		EXPECT_EQ(c.s_max, 1.0);
		EXPECT_EQ(c.sigma2_init, 0.01);
	}
	EXPECT_EQ(o.channels[0].circular, (std::vector<bool>{false, false, true}));
	EXPECT_EQ(o.prior_init, 1.0);
	EXPECT_NO_THROW(o.validate());
}

TEST(TARAMOptions, ValidateNamesTheKey)
{
	TARAMOptions o;
	o.channels[1].alpha = 0.7;	// sum 0.9
	EXPECT_NE(thrownMessage([&] { o.validate(); }).find("[ARAM] alpha:"),
			  std::string::npos);
	EXPECT_THROW(BayesianARAM{o}, std::invalid_argument);

	o = TARAMOptions();
	o.channels[1].sigma2_init = -0.01;
	EXPECT_NE(
		thrownMessage([&] { o.validate(); }).find("[ARAM] laser.sigma2_init:"),
		std::string::npos);

	o = TARAMOptions();
	o.channels[0].circular = {false, true};
	EXPECT_NE(thrownMessage([&] { o.validate(); }).find("[ARAM] pose.circular:"),
			  std::string::npos);

	o = TARAMOptions();
	o.channels[0].s_max = 0;
	EXPECT_NE(thrownMessage([&] { o.validate(); }).find("[ARAM] pose.s_max:"),
			  std::string::npos);
}

TEST(TARAMOptions, ConfigFileRoundTrip)
{
	TARAMOptions o;
	o.channels[0].s_max = 1e-6;
	o.channels[1].dim = 64;
	o.channels[1].alpha = 0.5;
	o.channels[1].s_max = 1.234567890123e-40;
	o.channels.push_back(chan("camera", 16, 0.3, 1.0 / 3.0, 0.02));
	o.var_floor_ratio = 0.05;
	o.scan_max_range = 30;
	mrpt::config::CConfigFileMemory saved;
	o.saveToConfigFile(saved, "ARAM");
	const mrpt::config::CConfigFileMemory f(saved.getContent());  // as text

	TARAMOptions back;	// defaults, then the file
	back.loadFromConfigFile(f, "ARAM");
	EXPECT_EQ(back.channels, o.channels);
	EXPECT_EQ(back.var_floor_ratio, 0.05);
	EXPECT_EQ(back.scan_max_range, 30.0);

	// A bad value in the file is reported with its key.
	const mrpt::config::CConfigFileMemory g(
		std::string("[ARAM]\nlaser.alpha = 0.9\n"));
	TARAMOptions t;
	EXPECT_NE(thrownMessage([&] { t.loadFromConfigFile(g, "ARAM"); })
				  .find("[ARAM] alpha:"),
			  std::string::npos);
}

// ---------------------------------------------------------------------------
// Channel encoders
// ---------------------------------------------------------------------------
TEST(ARAMChannels, EncodePoseWrapsHeading)
{
	const auto v = encodePose({1.0, -2.0, 1.5 * M_PI});
	ASSERT_EQ(v.size(), 3u);
	EXPECT_EQ(v[0], 1.0);
	EXPECT_EQ(v[1], -2.0);
	EXPECT_NEAR(v[2], -0.5 * M_PI, 1e-12);
	EXPECT_NEAR(encodePose({0, 0, -M_PI})[2], M_PI, 1e-12);  // (-pi, pi]
	const auto s = poseChannelSpec();
	EXPECT_EQ(s.dim, 3u);
	EXPECT_EQ(s.circular, (std::vector<bool>{false, false, true}));
	EXPECT_EQ(laserChannelSpec(24).dim, 24u);
}

TEST(ARAMChannels, EncodeScanMinPoolsAndNormalizes)
{
	// 9 beams over 180 deg, right to left: beam i at -90 + 22.5 i deg, i.e.
	// at fraction i/8 of the aperture; with 3 sectors: beams 0-2 -> sector
	// 0 (fractions 0, .125, .25), 3-5 -> sector 1, 6-8 -> sector 2.
	mrpt::obs::CObservation2DRangeScan scan;
	scan.aperture = float(M_PI);
	scan.rightToLeft = true;
	scan.maxRange = 10.0f;
	const float r[9] = {2, 1, 3, 5, 0.5f, 6, 4, 4, 4};
	const bool valid[9] = {true, true, true, true, false, true, false, false, false};
	scan.resizeScan(9);
	for (std::size_t i = 0; i < 9; i++)
	{
		scan.setScanRange(i, r[i]);
		scan.setScanRangeValidity(i, valid[i]);
	}
	// sector 0: min(2, 1, 3) / 10 = 0.1
	// sector 1: min(5, 6) / 10 = 0.5 (the invalid 0.5 is ignored)
	// sector 2: no valid beam -> 1
	auto v = encodeScan(scan, 3, 10.0);
	ASSERT_EQ(v.size(), 3u);
	EXPECT_NEAR(v[0], 0.1, 1e-6);
	EXPECT_NEAR(v[1], 0.5, 1e-6);
	EXPECT_EQ(v[2], 1.0);

	// max_range 0: the scan's own maxRange (10) is used, same result;
	// max_range 4: 5 and 6 -> clamped to 1, 1 -> 0.25.
	EXPECT_EQ(encodeScan(scan, 3, 0.0), v);
	v = encodeScan(scan, 3, 4.0);
	EXPECT_NEAR(v[0], 0.25, 1e-6);
	EXPECT_EQ(v[1], 1.0);

	// Scanning left to right: beam i is at +90 - 22.5 i deg, so the same
	// ranges land in reversed sectors.
	scan.rightToLeft = false;
	v = encodeScan(scan, 3, 10.0);
	EXPECT_EQ(v[0], 1.0);
	EXPECT_NEAR(v[1], 0.5, 1e-6);
	EXPECT_NEAR(v[2], 0.1, 1e-6);

	// A zero range counts as invalid even with the flag on.
	scan.rightToLeft = true;
	scan.setScanRange(1, 0.0f);
	EXPECT_NEAR(encodeScan(scan, 3, 10.0)[0], 0.2, 1e-6);
	EXPECT_THROW(encodeScan(scan, 0, 10.0), std::invalid_argument);
}

TEST(ARAMChannels, PaperChannels)
{
	const auto ch = paperChannels(16);
	ASSERT_EQ(ch.size(), 2u);
	EXPECT_EQ(ch[0].name, "pose");
	EXPECT_EQ(ch[0].alpha, 0.2);
	EXPECT_EQ(ch[1].name, "laser");
	EXPECT_EQ(ch[1].dim, 16u);
	EXPECT_EQ(ch[1].alpha, 0.8);
	EXPECT_EQ(ch[1].s_max, 1.0);
	EXPECT_EQ(ch[1].sigma2_init, 0.01);
}
