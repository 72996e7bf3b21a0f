/* CMetricMapBuilderGBARAM with loop closure on, around the SimWorld corridor
 * ring of test_builder_sim (one lap, 1081 beams, 1.5 cm range noise, no
 * odometry). Every stretch of the ring's 2 m corridors looks like the next:
 * a loop match can slide along one, and the verification (covered beams,
 * unique peak; LoopVerification.h) must refuse it. Truth: the simulated
 * path. */
#include <gtest/gtest.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>
#include <mrpt_gbaram/eval/TrajectoryError.h>

#include <SimWorld.h>

#include <cstdio>
#include <memory>
#include <string>

using mrpt_gbaram::CMetricMapBuilderGBARAM;
using mrpt_gbaram::LoopAttempt;

namespace
{
const char* outcomeName(LoopAttempt::Outcome o)
{
	switch (o)
	{
		case LoopAttempt::Outcome::Proposed: return "proposed";
		case LoopAttempt::Outcome::Accepted: return "accepted";
		case LoopAttempt::Outcome::Rejected: return "rejected";
		case LoopAttempt::Outcome::SwitchedOff: return "switched off";
	}
	return "?";
}

struct LoopRun
{
	mrpt_gbaram::Trajectory gt;
	std::unique_ptr<CMetricMapBuilderGBARAM> b;
};

const LoopRun& ring()
{
	static const LoopRun r = [] {
		LoopRun out;
		const auto world = gbaram_test::makeCorridorLoopWorld();
		out.gt = gbaram_test::makeLoopTrajectory();
		gbaram_test::ScanSimOptions so;
		so.rangeNoiseStd = 0.015;
		so.seed = 7;
		const auto scans = gbaram_test::simulateScans(world, out.gt, so);
		mrpt_gbaram::TGBARAMParams p;
		p.builder.seed = 1;
		p.loop.enabled = true;
		out.b = std::make_unique<CMetricMapBuilderGBARAM>(p);
		for (const auto& s : scans) out.b->processScan(*s);
		for (const auto& a : out.b->keyframeGraph().loopAttempts())
			std::printf(
				"[ loops    ] keyframe %zu vs %zu: %s, score %.3f %s\n", a.keyframe, a.candidate,
				outcomeName(a.outcome), a.score, a.reason.c_str());
		return out;
	}();
	return r;
}
}  // namespace

// The ring without loop closure: ATE 0.084 m (test_builder_sim, seed 1).
// With loop closure and only the score and conditioning checks, a corridor
// slide was accepted and folded the map to 1.07 m.
constexpr double kRingAteBoundM = 0.10;

TEST(BuilderLoops, CorridorRingStaysAccurate)
{
	const auto& r = ring();
	const auto ate = mrpt_gbaram::absoluteTrajectoryError(r.b->trajectory(), r.gt);
	const auto& st = r.b->keyframeGraph().loopStats();
	std::printf(
		"[ loops    ] ring ATE rmse %.4f m (bound %.2f); loop searches %zu, verified %zu, "
		"rejected %zu, switched off %zu\n",
		ate.rmse_m, kRingAteBoundM, st.proposed, st.verified, st.rejected, st.switched_off);
	EXPECT_EQ(ate.missing, 0u);
	EXPECT_LT(ate.rmse_m, kRingAteBoundM);
	EXPECT_EQ(st.failures, 0u);
	// The slide at the end of the lap: on the beams the first keyframes'
	// submap covers, the front end's own estimate scores better.
	bool slideRefused = false;
	for (const auto& a : r.b->keyframeGraph().loopAttempts())
		slideRefused |= a.outcome == LoopAttempt::Outcome::Rejected &&
			a.reason.find("min_score_gain") != std::string::npos;
	EXPECT_TRUE(slideRefused);
}

TEST(BuilderLoops, StatsAddUp)
{
	const auto& g = ring().b->keyframeGraph();
	const auto& st = g.loopStats();
	std::size_t rejected = 0, closed = 0, off = 0;
	for (const auto& a : g.loopAttempts())
	{
		rejected += a.outcome == LoopAttempt::Outcome::Rejected;
		closed += a.outcome == LoopAttempt::Outcome::Accepted ||
			a.outcome == LoopAttempt::Outcome::SwitchedOff;
		off += a.outcome == LoopAttempt::Outcome::SwitchedOff;
		if (a.outcome == LoopAttempt::Outcome::Rejected)
		{
			EXPECT_FALSE(a.reason.empty());
		}
	}
	EXPECT_EQ(st.proposed, g.loopAttempts().size());
	EXPECT_EQ(st.rejected, rejected);
	EXPECT_EQ(st.verified, closed);
	EXPECT_EQ(st.verified, g.loopClosures());
	EXPECT_EQ(st.switched_off, off);
}
