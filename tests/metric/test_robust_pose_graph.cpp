/* The keyframe graph's robust back end (src/metric/RobustPoseGraph.h): a
 * square path of keyframes whose odometry edges drift, closed by a true loop
 * edge, and a false loop edge injected between two distant keyframes. The
 * truth is the simulated path, never the solver's own output. */
#include <gtest/gtest.h>
#include <mrpt/core/bits_math.h>
#include <mrpt/poses/CPose2D.h>

#include <metric/RobustPoseGraph.h>

#include <cmath>
#include <limits>
#include <vector>

using mrpt::math::TPose2D;
using mrpt::poses::CPose2D;
using mrpt_gbaram::GraphEdge;
using mrpt_gbaram::detail::solveRobustPoseGraph;

namespace
{
constexpr double kSigmaXY = 0.05, kSigmaPhi = mrpt::DEG2RAD(1.0);
constexpr double kSwitchSigma = 0.1;  // the [LOOP_CLOSURE] default (0.05-0.3 pass)

/** 4 sides of 20 steps of 0.5 m: a 10 m square, 80 keyframes, the last one
 * a step short of the first. */
std::vector<TPose2D> squarePath()
{
	std::vector<TPose2D> p;
	CPose2D cur(0, 0, 0);
	for (int side = 0; side < 4; side++)
		for (int i = 0; i < 20; i++)
		{
			p.push_back(cur.asTPose());
			cur = cur + CPose2D(0.5, 0, i == 19 ? M_PI / 2 : 0);
		}
	return p;
}

GraphEdge edgeBetween(const TPose2D& a, const TPose2D& b, std::size_t i, std::size_t j, bool loop)
{
	GraphEdge e;
	e.from = i;
	e.to = j;
	e.rel = (CPose2D(b) - CPose2D(a)).asTPose();
	e.sigma_xy = kSigmaXY;
	e.sigma_phi = kSigmaPhi;
	e.loop = loop;
	return e;
}

/** Odometry edges of `gt`, each with `bias_deg` of rotation error; the
 * start poses are their dead reckoning. */
void odometry(
	const std::vector<TPose2D>& gt, double bias_deg, std::vector<GraphEdge>& edges,
	std::vector<TPose2D>& init)
{
	init = {gt[0]};
	for (std::size_t i = 1; i < gt.size(); i++)
	{
		auto e = edgeBetween(gt[i - 1], gt[i], i - 1, i, false);
		e.rel.phi += mrpt::DEG2RAD(bias_deg);
		edges.push_back(e);
		init.push_back((CPose2D(init.back()) + CPose2D(e.rel)).asTPose());
	}
}

double maxError(const std::vector<TPose2D>& a, const std::vector<TPose2D>& b)
{
	double m = 0;
	for (std::size_t i = 0; i < a.size(); i++)
		m = std::max(m, std::hypot(a[i].x - b[i].x, a[i].y - b[i].y));
	return m;
}
}  // namespace

TEST(RobustPoseGraph, FalseClosureBetweenDistantKeyframesMovesNothing)
{
	const auto gt = squarePath();
	std::vector<GraphEdge> edges;
	std::vector<TPose2D> init;
	odometry(gt, 0, edges, init);
	// Keyframes 10 (bottom side) and 50 (top side) are 10 m apart; the
	// wrong edge says they are at the same place.
	GraphEdge bad = edgeBetween(gt[10], gt[10], 10, 50, true);
	edges.push_back(bad);
	const auto s = solveRobustPoseGraph(init, edges, kSwitchSigma, 50);
	ASSERT_TRUE(s.ok) << s.message;
	const double moved = maxError(s.poses, gt);
	std::printf(
		"[ graph    ] false closure: largest keyframe move %.4f m, switch %.4f\n", moved,
		s.weights.back());
	EXPECT_LT(moved, 0.1);
	EXPECT_LT(s.weights.back(), 0.5);  // switched off
}

TEST(RobustPoseGraph, TrueClosureCorrectsDrift)
{
	const auto gt = squarePath();
	std::vector<GraphEdge> edges;
	std::vector<TPose2D> init;
	odometry(gt, 0.1, edges, init);	 // 8 deg of heading drift over the loop
	const double before = maxError(init, gt);
	ASSERT_GT(before, 0.5);
	edges.push_back(edgeBetween(gt[0], gt.back(), 0, gt.size() - 1, true));
	const auto s = solveRobustPoseGraph(init, edges, kSwitchSigma, 50);
	ASSERT_TRUE(s.ok) << s.message;
	const double after = maxError(s.poses, gt);
	std::printf(
		"[ graph    ] true closure: drift %.3f m -> %.3f m, switch %.3f\n", before, after,
		s.weights.back());
	EXPECT_LT(after, 0.25 * before);
	EXPECT_GT(s.weights.back(), 0.5);  // kept on
}

TEST(RobustPoseGraph, TrueAndFalseClosureTogether)
{
	const auto gt = squarePath();
	std::vector<GraphEdge> edges;
	std::vector<TPose2D> init;
	odometry(gt, 0.1, edges, init);
	const double before = maxError(init, gt);
	edges.push_back(edgeBetween(gt[0], gt.back(), 0, gt.size() - 1, true));
	edges.push_back(edgeBetween(gt[30], gt[30], 30, 70, true));	 // 10 m apart
	const auto s = solveRobustPoseGraph(init, edges, kSwitchSigma, 50);
	ASSERT_TRUE(s.ok) << s.message;
	EXPECT_LT(maxError(s.poses, gt), 0.25 * before);
	EXPECT_GT(s.weights[s.weights.size() - 2], 0.5);
	EXPECT_LT(s.weights.back(), 0.5);
}

TEST(RobustPoseGraph, NonFiniteInputIsRefusedNotSolved)
{
	const auto gt = squarePath();
	std::vector<GraphEdge> edges;
	std::vector<TPose2D> init;
	odometry(gt, 0, edges, init);
	auto e = edgeBetween(gt[0], gt.back(), 0, gt.size() - 1, true);
	e.rel.x = std::numeric_limits<double>::quiet_NaN();
	edges.push_back(e);
	const auto s = solveRobustPoseGraph(init, edges, kSwitchSigma, 50);
	EXPECT_FALSE(s.ok);
	EXPECT_FALSE(s.message.empty());
	// An edge to a node that does not exist.
	edges.back() = edgeBetween(gt[0], gt[1], 0, gt.size() + 3, true);
	EXPECT_FALSE(solveRobustPoseGraph(init, edges, kSwitchSigma, 50).ok);
}
