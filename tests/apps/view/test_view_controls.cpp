// gbaram-view's controls without a window (issue #15): play / pause, step,
// speed, jump to scan N forwards and backwards (a backward jump replays the
// log from its start and must reach the same state as the first time), and
// the loop-closure searches a replay shows.
#include <Program.h>
#include <SimRun.h>
#include <TempDir.h>
#include <TestData.h>
#include <gbaram_apps/view/ReplaySession.h>
#include <gbaram_apps/view/ViewApp.h>
#include <gbaram_apps/view/ViewControls.h>
#include <gtest/gtest.h>
#include <mrpt/obs/CRawlog.h>

#include <string>
#include <vector>

using namespace gbaram_apps;
using gbaram_test::TempDir;

namespace
{
/** A source of `n` scans that counts its steps and rewinds. */
class CountingSource : public ViewSource
{
   public:
	CountingSource(std::size_t n, bool canRewind) : n_(n), can_rewind_(canRewind) {}
	bool canStep() const override { return pos_ < n_; }
	bool step() override { return pos_ < n_ && ++pos_ > 0; }
	bool rewind() override
	{
		if (!can_rewind_) return false;
		pos_ = 0;
		rewinds++;
		return true;
	}
	std::size_t position() const override { return pos_; }
	ViewFrame frame() const override { return {}; }
	bool click(double, double, double) override { return false; }
	std::string title() const override { return "counting"; }
	int rewinds = 0;

   private:
	std::size_t n_, pos_ = 0;
	bool can_rewind_;
};

constexpr double kBudgetMs = 1e6;  // never the limit here

template <class App>
void init(App& app, const std::vector<std::string>& args)
{
	std::vector<const char*> argv;
	for (const auto& a : args) argv.push_back(a.c_str());
	ASSERT_TRUE(app.initialize(static_cast<int>(argv.size()), argv.data()));
}

std::string fr079()
{
	return gbaram_test::radishFile("fr079.clf.gz");
}

std::string defaultIni()
{
	return gbaram_test::configDir() + "/gbaram-slam.ini";
}
}  // namespace

TEST(ViewControls, PlayAdvancesBySpeedAndStopsAtTheEnd)
{
	CountingSource src(12, false);
	ViewControls c(src);
	EXPECT_FALSE(c.tick(kBudgetMs)) << "paused: nothing moves";
	EXPECT_TRUE(c.togglePlay());
	c.setSpeed(5);
	EXPECT_TRUE(c.tick(kBudgetMs));
	EXPECT_EQ(src.position(), 5u);
	EXPECT_TRUE(c.tick(kBudgetMs));
	EXPECT_EQ(src.position(), 10u);
	EXPECT_TRUE(c.tick(kBudgetMs));
	EXPECT_EQ(src.position(), 12u);
	EXPECT_FALSE(c.playing()) << "the end pauses";
	EXPECT_FALSE(c.togglePlay()) << "nothing left to play";
}

TEST(ViewControls, SpeedIsClampedAndStepPauses)
{
	CountingSource src(100, false);
	ViewControls c(src);
	c.setSpeed(0);
	EXPECT_EQ(c.speed(), ViewControls::kMinSpeed);
	c.setSpeed(1000);
	EXPECT_EQ(c.speed(), ViewControls::kMaxSpeed);
	c.togglePlay();
	EXPECT_TRUE(c.stepOnce());
	EXPECT_FALSE(c.playing());
	EXPECT_EQ(src.position(), 1u);
	EXPECT_FALSE(c.tick(kBudgetMs));
}

TEST(ViewControls, JumpForwardAndPastTheEnd)
{
	CountingSource src(30, false);
	ViewControls c(src);
	c.togglePlay();
	ASSERT_TRUE(c.jumpTo(17));
	EXPECT_FALSE(c.playing()) << "a jump pauses";
	ASSERT_TRUE(c.jumpTarget());
	EXPECT_TRUE(c.tick(kBudgetMs));
	EXPECT_EQ(src.position(), 17u);
	EXPECT_FALSE(c.jumpTarget());
	ASSERT_TRUE(c.jumpTo(1000));
	c.tick(kBudgetMs);
	EXPECT_EQ(src.position(), 30u);
	EXPECT_FALSE(c.jumpTarget()) << "the end ends the jump";
}

TEST(ViewControls, JumpBackRewindsOrRefuses)
{
	CountingSource fixed(30, false);
	ViewControls c1(fixed);
	ASSERT_TRUE(c1.jumpTo(20));
	c1.tick(kBudgetMs);
	EXPECT_FALSE(c1.jumpTo(5)) << "a source that cannot rewind";
	EXPECT_EQ(fixed.position(), 20u);

	CountingSource src(30, true);
	ViewControls c2(src);
	ASSERT_TRUE(c2.jumpTo(20));
	c2.tick(kBudgetMs);
	ASSERT_TRUE(c2.jumpTo(5));
	EXPECT_EQ(src.rewinds, 1);
	c2.tick(kBudgetMs);
	EXPECT_EQ(src.position(), 5u);
	ASSERT_TRUE(c2.jumpTo(0));
	EXPECT_EQ(src.position(), 0u);
	EXPECT_FALSE(c2.jumpTarget());
}

TEST(ViewControls, JumpBackInAReplayGivesTheSameTrajectory)
{
	if (!gbaram_test::fileExists(fr079())) GTEST_SKIP() << "no dataset " << fr079();
	ViewApp once, twice;
	init(once, {"gbaram-view", "-q", "--seed", "5", defaultIni(), fr079()});
	init(twice, {"gbaram-view", "-q", "--seed", "5", defaultIni(), fr079()});
	ViewControls c(twice.source());
	ASSERT_TRUE(c.jumpTo(60));
	c.tick(kBudgetMs);
	ASSERT_EQ(twice.source().position(), 60u);
	const auto at60 = twice.source().frame().path;
	ASSERT_TRUE(c.jumpTo(25));
	c.tick(kBudgetMs);
	ASSERT_EQ(twice.source().position(), 25u);
	for (int i = 0; i < 25; i++) ASSERT_TRUE(once.source().step());
	const auto a = once.source().frame().path, b = twice.source().frame().path;
	ASSERT_EQ(a.size(), b.size());
	for (std::size_t i = 0; i < a.size(); i++)
	{
		EXPECT_EQ(a[i].pose.x, b[i].pose.x) << i;
		EXPECT_EQ(a[i].pose.y, b[i].pose.y) << i;
		EXPECT_EQ(a[i].pose.phi, b[i].pose.phi) << i;
	}
	// And forwards again to the first state.
	ASSERT_TRUE(c.jumpTo(60));
	c.tick(kBudgetMs);
	const auto again = twice.source().frame().path;
	ASSERT_EQ(again.size(), at60.size());
	for (std::size_t i = 0; i < again.size(); i++) EXPECT_EQ(again[i].pose.x, at60[i].pose.x) << i;
}

TEST(ViewReplay, ShowsLoopSearchesAtTheirKeyframes)
{
	// Two laps of the simulated ring as a rawlog, replayed with loop
	// closure on: the second lap searches, so loop lines appear.
	TempDir tmp("view_loops");
	const auto laps = gbaram_test::simulateLaps(2);
	mrpt::obs::CRawlog log;
	for (const auto& s : laps.scans) log.insert(s);
	const std::string rawlog = tmp.path("ring.rawlog");
	ASSERT_TRUE(log.saveToRawLogFile(rawlog));
	ViewApp view;
	init(
		view,
		{"gbaram-view", "-q", "--seed", "1", gbaram_test::configDir() + "/gbaram-slam-loops.ini",
		 rawlog});
	while (view.source().step())
	{
	}
	const auto& rs = dynamic_cast<const ReplaySession&>(view.source());
	const auto& g = rs.builder().keyframeGraph();
	const ViewFrame f = view.source().frame();
	ASSERT_FALSE(g.loopAttempts().empty());
	ASSERT_FALSE(f.loops.empty());
	std::size_t accepted = 0, proposed = 0, rejected = 0;
	using O = mrpt_gbaram::LoopAttempt::Outcome;
	for (const auto& l : f.loops)
		(l.outcome == O::Accepted || l.outcome == O::SwitchedOff ? accepted
			 : l.outcome == O::Rejected							 ? rejected
																 : proposed)++;
	EXPECT_EQ(accepted, g.loopClosures());
	EXPECT_LE(proposed, 1u) << "only a proposal still waiting is drawn";
	EXPECT_EQ(accepted + rejected + proposed <= g.loopAttempts().size(), true);
	// Each line joins the two keyframes' current poses.
	const auto& kfs = g.keyframes();
	std::size_t i = 0;
	for (const auto& a : g.loopAttempts())
	{
		if (a.outcome == O::Proposed && a.keyframe + 1 < kfs.size()) continue;
		ASSERT_LT(i, f.loops.size());
		EXPECT_EQ(f.loops[i].from.x, kfs[a.keyframe].pose.x);
		EXPECT_EQ(f.loops[i].to.y, kfs[a.candidate].pose.y);
		i++;
	}
	EXPECT_EQ(i, f.loops.size());
	// The panel counts them.
	bool counted = false;
	for (const auto& line : f.panel)
		if (line.rfind("loop searches:", 0) == 0)
			counted = line.find(std::to_string(g.loopClosures()) + " accepted") !=
				std::string::npos;
	EXPECT_TRUE(counted);
	// The layer can be hidden by name.
	ViewLayers layers;
	hideLayers(layers, "loops");
	EXPECT_FALSE(layers.loops);
}
