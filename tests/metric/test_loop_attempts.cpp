/* KeyframeGraph::loopAttempts(): the record of every loop search that
 * matched a candidate (what gbaram-view draws and the summary counts). The
 * builder runs with loop closure on over two laps of the SimWorld corridor
 * ring (no odometry), so it comes back to mapped corridors and searches. */
#include <gtest/gtest.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>

#include <SimWorld.h>

#include <cstddef>
#include <cstdio>
#include <memory>
#include <set>
#include <utility>

using mrpt_gbaram::CMetricMapBuilderGBARAM;
using mrpt_gbaram::LoopAttempt;

namespace
{
const CMetricMapBuilderGBARAM& loopRun()
{
	static const auto b = [] {
		const auto world = gbaram_test::makeCorridorLoopWorld();
		gbaram_test::TrajectoryOptions to;
		to.loops = 2;
		const auto gt = gbaram_test::makeLoopTrajectory(to);
		gbaram_test::ScanSimOptions so;
		so.rangeNoiseStd = 0.015;
		so.seed = 7;
		const auto scans = gbaram_test::simulateScans(world, gt, so);
		mrpt_gbaram::TGBARAMParams p;
		p.builder.seed = 1;
		p.loop.enabled = true;
		auto r = std::make_unique<CMetricMapBuilderGBARAM>(p);
		for (const auto& s : scans) r->processScan(*s);
		return r;
	}();
	return *b;
}
}  // namespace

TEST(LoopAttempts, RecordedOnRevisits)
{
	const auto& g = loopRun().keyframeGraph();
	// The second lap drives past every first-lap keyframe again.
	ASSERT_FALSE(g.loopAttempts().empty());
	std::size_t accepted = 0;
	for (const auto& a : g.loopAttempts())
		if (a.outcome == LoopAttempt::Outcome::Accepted ||
			a.outcome == LoopAttempt::Outcome::SwitchedOff)
			accepted++;
	std::printf("[ loops    ] %zu attempts, %zu accepted\n", g.loopAttempts().size(), accepted);
	EXPECT_EQ(accepted, g.loopClosures());
	EXPECT_GT(accepted, 0u) << "two laps of the ring close at least one loop";
}

TEST(LoopAttempts, IndicesAndReasonsAreConsistent)
{
	const auto& b = loopRun();
	const auto& g = b.keyframeGraph();
	const unsigned gap = b.params().loop.min_keyframe_gap;
	std::size_t prev = 0;
	for (const auto& a : g.loopAttempts())
	{
		EXPECT_LT(a.keyframe, g.size());
		EXPECT_LE(a.candidate + gap, a.keyframe) << "candidate too recent";
		EXPECT_GT(a.keyframe, prev) << "one attempt per keyframe, in order";
		prev = a.keyframe;
		EXPECT_GE(a.score, 0.0);
		EXPECT_LE(a.score, 1.0);
		if (a.outcome == LoopAttempt::Outcome::Accepted)
			EXPECT_TRUE(a.reason.empty());
		else
			EXPECT_FALSE(a.reason.empty()) << "keyframe " << a.keyframe;
	}
}

TEST(LoopAttempts, AcceptedClosureWasProposedJustBefore)
{
	// A closure needs the previous keyframe's match to confirm it.
	const auto& at = loopRun().keyframeGraph().loopAttempts();
	for (std::size_t i = 0; i < at.size(); i++)
	{
		if (at[i].outcome != LoopAttempt::Outcome::Accepted) continue;
		ASSERT_GT(i, 0u);
		EXPECT_EQ(at[i - 1].keyframe + 1, at[i].keyframe);
		EXPECT_NE(at[i - 1].outcome, LoopAttempt::Outcome::Rejected);
	}
}

TEST(LoopAttempts, NoLoopEdgeTwice)
{
	// Consecutive closures share a keyframe: the second one's confirming
	// match is the first one's edge, which must not be added again (it would
	// count twice in the pose graph).
	const auto& g = loopRun().keyframeGraph();
	std::set<std::pair<std::size_t, std::size_t>> seen;
	std::size_t loops = 0, consecutive = 0;
	for (const auto& e : g.edges())
	{
		if (!e.loop) continue;
		loops++;
		EXPECT_TRUE(seen.insert({e.from, e.to}).second)
			<< "loop edge " << e.from << " -> " << e.to << " added twice";
	}
	const auto& at = g.loopAttempts();
	for (std::size_t i = 1; i < at.size(); i++)
		consecutive += at[i].outcome != LoopAttempt::Outcome::Rejected &&
			at[i].outcome != LoopAttempt::Outcome::Proposed &&
			at[i - 1].outcome != LoopAttempt::Outcome::Rejected &&
			at[i - 1].outcome != LoopAttempt::Outcome::Proposed &&
			at[i - 1].keyframe + 1 == at[i].keyframe;
	std::printf("[ loops    ] %zu loop edges, %zu consecutive closures\n", loops, consecutive);
	// One closure adds two edges, a closure right after another only one.
	EXPECT_EQ(loops, 2 * g.loopClosures() - consecutive);
}

TEST(LoopAttempts, ClearedWithTheGraph)
{
	auto g = loopRun().keyframeGraph();
	ASSERT_FALSE(g.loopAttempts().empty());
	g.clear();
	EXPECT_TRUE(g.loopAttempts().empty());
	EXPECT_EQ(g.loopClosures(), 0u);
}
