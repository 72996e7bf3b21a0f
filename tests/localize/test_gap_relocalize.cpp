// The builder after a gap in the scans during which the robot drove on (a
// link outage): the scans of 4 s of the simulated corridor loop are never
// given to it. It must not bridge the gap with its motion prior: it pauses
// mapping, finds the robot again on its own map (near the last pose, or on
// the whole map) from the scans after the gap, and only then maps on. The
// truth is the simulated path (the builder starts at its first pose).
#include <SimRun.h>
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/math/wrap2pi.h>
#include <mrpt/system/datetime.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>

#include <cmath>
#include <map>

using mrpt_gbaram::CMetricMapBuilderGBARAM;
using mrpt_gbaram::TGBARAMParams;

namespace
{
/** The options with the re-localization after a gap on (off by default). */
TGBARAMParams withGapSearch()
{
	TGBARAMParams p;
	p.builder.relocalize_after_gap_s = 1.0;
	return p;
}

/** 40 s of the loop at 0.5 m/s, 10 Hz, 361 beams; the gap drops scans
 * [150, 190): 4 s, 2 m driven, just before the first corner. */
constexpr std::size_t kScans = 400, kGapFrom = 150, kGapTo = 190;

struct SimData
{
	mrpt_gbaram::Trajectory gt;
	std::vector<mrpt::obs::CObservation2DRangeScan::Ptr> scans;
};

const SimData& simRun()
{
	static const SimData r = [] {
		SimData run;
		run.gt = gbaram_test::makeLoopTrajectory();
		run.gt.resize(kScans);
		gbaram_test::ScanSimOptions so;
		so.beams = 361;
		so.rangeNoiseStd = 0.015;
		run.scans = gbaram_test::simulateScans(gbaram_test::makeCorridorLoopWorld(), run.gt, so);
		return run;
	}();
	return r;
}

/** Feeds the scans, without those in [from, to). */
std::unique_ptr<CMetricMapBuilderGBARAM> feed(
	const TGBARAMParams& p, std::size_t from = kGapFrom, std::size_t to = kGapTo,
	std::size_t n = kScans)
{
	const SimData& r = simRun();
	auto b = gbaram_test::builderAtStart(r.gt, p);
	for (std::size_t i = 0; i < n; i++)
		if (i < from || i >= to) b->processScan(*r.scans[i]);
	return b;
}

/** Position [m] and heading [rad] error of each trajectory entry, by time. */
std::vector<std::pair<double, double>> errors(const CMetricMapBuilderGBARAM& b)
{
	std::map<double, mrpt::math::TPose2D> truth;
	for (const auto& e : simRun().gt) truth[e.t] = e.pose;
	std::vector<std::pair<double, double>> out;
	for (const auto& e : b.trajectory())
	{
		const auto it = truth.find(e.t);
		if (it == truth.end()) return {{1e9, 1e9}};
		out.push_back(
			{std::hypot(e.pose.x - it->second.x, e.pose.y - it->second.y),
			 std::abs(mrpt::math::wrapToPi(e.pose.phi - it->second.phi))});
	}
	return out;
}

/** Checks the re-localization after the gap and every pose after it. */
void expectFoundAgain(const CMetricMapBuilderGBARAM& b)
{
	const auto& gt = simRun().gt;
	const double back = gt[kGapTo].t;
	const auto& g = b.gapRelocalization();
	ASSERT_EQ(g.gaps, 1u);
	ASSERT_EQ(g.fixes(), 1u) << "not found again";
	EXPECT_NEAR(g.gap_s.front(), gt[kGapTo].t - gt[kGapFrom - 1].t, 1e-6);
	EXPECT_LE(g.time_to_fix_s.front(), 2.0);
	EXPECT_FALSE(b.relocalizingAfterGap());
	EXPECT_TRUE(b.isLocalized());
	// The scans until the fix have no pose; every other scan has one.
	const auto& tr = b.trajectory();
	ASSERT_EQ(tr.size(), kScans - (kGapTo - kGapFrom) - g.unposed_scans);
	EXPECT_NEAR(tr[kGapFrom].t - back, g.time_to_fix_s.front(), 1e-6);
	const auto err = errors(b);
	for (std::size_t i = 0; i < err.size(); i++)
	{
		EXPECT_LT(err[i].first, 0.3) << "entry " << i << " t=" << tr[i].t - back << " s";
		EXPECT_LT(err[i].second, mrpt::DEG2RAD(3.0)) << "entry " << i;
	}
}
}  // namespace

TEST(GapRelocalization, RobotThatDroveOnIsFoundNearItsLastPose)
{
	const auto b = feed(withGapSearch());
	expectFoundAgain(*b);
	EXPECT_EQ(b->gapRelocalization().local_fixes, 1u);
	EXPECT_GT(b->gapRelocalization().unposed_scans, 0u) << "the fix waits for the next scans";
}

TEST(GapRelocalization, FarFromTheLastPoseTheWholeMapSearchFindsIt)
{
	// 20 s of mapping (x = 12 .. 22 m), then a 2.1 s gap after which the
	// robot is back where it was at 6 s (x = 15 m; as if it drove back):
	// 7 m away, beyond the 3.2 m the gap allows. Scans 60 .. 159 again,
	// restamped 16 s later.
	const SimData& r = simRun();
	constexpr double kShift = 16.0;
	auto b = gbaram_test::builderAtStart(r.gt, withGapSearch());
	for (std::size_t i = 0; i < 200; i++) b->processScan(*r.scans[i]);
	const std::size_t before = b->trajectory().size();
	for (std::size_t i = 60; i < 160; i++)
	{
		auto s = std::make_shared<mrpt::obs::CObservation2DRangeScan>(*r.scans[i]);
		s->timestamp = mrpt::Clock::fromDouble(r.gt[i].t + kShift);
		b->processScan(*s);
	}
	const auto& g = b->gapRelocalization();
	ASSERT_EQ(g.gaps, 1u);
	EXPECT_EQ(g.local_fixes, 0u) << "no fix near the last pose: the robot is not there";
	ASSERT_EQ(g.global_fixes, 1u);
	EXPECT_FALSE(b->relocalizingAfterGap());
	const auto& tr = b->trajectory();
	ASSERT_GT(tr.size(), before);
	EXPECT_EQ(tr.size(), before + 100 - g.unposed_scans);
	for (std::size_t k = before; k < tr.size(); k++)
	{
		const auto i = static_cast<std::size_t>(std::lround((tr[k].t - kShift) * 10));
		ASSERT_LT(i, r.gt.size());
		const auto& t = r.gt[i].pose;
		EXPECT_LT(std::hypot(tr[k].pose.x - t.x, tr[k].pose.y - t.y), 0.3) << "scan " << i;
		EXPECT_LT(std::abs(mrpt::math::wrapToPi(tr[k].pose.phi - t.phi)), mrpt::DEG2RAD(3.0));
	}
}

TEST(GapRelocalization, WithoutAGapNothingChanges)
{
	TGBARAMParams off;
	off.builder.relocalize_after_gap_s = 0;
	// 0.9 s without scans is below the 1 s default: no search either.
	const auto a = feed(withGapSearch(), 150, 159, 250), b = feed(off, 150, 159, 250);
	EXPECT_EQ(a->gapRelocalization().gaps, 0u);
	ASSERT_EQ(a->trajectory().size(), b->trajectory().size());
	for (std::size_t i = 0; i < a->trajectory().size(); i++)
	{
		EXPECT_EQ(a->trajectory()[i].t, b->trajectory()[i].t);
		EXPECT_EQ(a->trajectory()[i].pose.x, b->trajectory()[i].pose.x) << i;
		EXPECT_EQ(a->trajectory()[i].pose.y, b->trajectory()[i].pose.y) << i;
		EXPECT_EQ(a->trajectory()[i].pose.phi, b->trajectory()[i].pose.phi) << i;
	}
}

TEST(GapRelocalization, OffBridgesTheGapWithThePrior)
{
	const TGBARAMParams off;  // the default
	EXPECT_EQ(off.builder.relocalize_after_gap_s, 0.0);
	const auto b = feed(off, kGapFrom, kGapTo, kGapTo + 5);
	EXPECT_EQ(b->gapRelocalization().gaps, 0u);
	EXPECT_EQ(b->trajectory().size(), kGapFrom + 5) << "every scan posed, none searched";
}

TEST(GapRelocalization, BadOptionsNameTheKey)
{
	for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
			 {"relocalize_after_gap_s", "-1"},
			 {"relocalize_after_gap_s", "nan"},
			 {"relocalize_local_scans", "-3"},
			 {"relocalize_local_scans", "x"}})
	{
		mrpt::config::CConfigFileMemory c;
		c.write("GBARAM", key, value);
		TGBARAMParams p;
		try
		{
			p.loadFromConfigFile(c);
			ADD_FAILURE() << key << " = " << value << " accepted";
		}
		catch (const std::exception& e)
		{
			EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
		}
	}
}
