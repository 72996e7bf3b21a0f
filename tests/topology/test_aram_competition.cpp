/* Competition and recognition in the multi-channel Bayesian ARAM (paper
 * §II.B): log-domain posteriors (eqs. 7-12) checked against a direct,
 * plain-arithmetic computation, vigilance (eqs. 13-14) and recognizing the
 * learnt places. */
#include <AramOptions.h>
#include <gtest/gtest.h>
#include <mrpt_gbaram/topology/ARAMChannels.h>
#include <mrpt_gbaram/topology/BayesianARAM.h>

#include <cmath>
#include <limits>
#include <vector>

using namespace mrpt_gbaram;
using gbaram_test::chan;
using gbaram_test::laser8;
using gbaram_test::poseLaser8;
using gbaram_test::withChannels;

// ---------------------------------------------------------------------------
// Competition in the log domain (eqs. 7-12)
// ---------------------------------------------------------------------------
TEST(BayesianARAM, LogDomainPosteriorsMatchDirectComputation)
{
	auto opts = withChannels({chan("a", 2, 0.3, 1.0, 0.5), chan("b", 3, 0.7, 1.0, 0.5)});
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
				p *= std::exp(-0.5 * e * e / g.var[d]) / std::sqrt(2 * M_PI * g.var[d]);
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
	EXPECT_NEAR(std::exp(c.log_posterior[0][0]) + std::exp(c.log_posterior[0][1]), 1.0, 1e-12);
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
		EXPECT_EQ(aram.recognize({encodePose(p), laser8(0.1 + 0.2 * i + 0.02)}), std::size_t(i));
	}
	EXPECT_EQ(aram.nodes(), before);  // no learning
	// A map loaded from its nodes recognizes the same way.
	BayesianARAM loaded(poseLaser8());
	loaded.setNodes(before);
	EXPECT_EQ(loaded.recognize({encodePose({5.1, 4.9, 3.1}), laser8(0.5)}), 2u);
}
