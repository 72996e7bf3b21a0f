/* Relations / ground-truth / trajectory.txt files (gbaram_apps). */
#include <ErrorOf.h>
#include <TempDir.h>
#include <gbaram_apps/io/RelationsFile.h>
#include <gtest/gtest.h>
#include <mrpt_gbaram/eval/RelationMetric.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using namespace gbaram_apps;

namespace
{
using gbaram_test::errorOf;

/** A fresh directory per test, removed afterwards. */
class RelationsFileTest : public ::testing::Test
{
   protected:
	std::string write(const std::string& name, const std::string& text) const
	{
		return tmp_.write(name, text);
	}

	gbaram_test::TempDir tmp_{"relations"};
};

const std::string kIntel = gbaram_test::radishFile("intel.relations");
const std::string kSimulGT =
	"/usr/share/mrpt/datasets/graphslam-engine-demos/action_observations_map/"
	"simul.rawlog.GT.txt";
}  // namespace

TEST_F(RelationsFileTest, ParsesCraftedFile)
{
	const auto p = write(
		"ok.relations",
		"# Kümmerle relations\n"
		"\n"
		"10.5 12.25 1.0 -2.0 0.3 0.1 0.2 0.5\n"
		"   # indented comment\n"
		"  \t\n"
		"12.25 11 -0.056990 -0.128430 0 0 0 -1.682210\r\n");
	const auto rels = loadRelations(p);
	ASSERT_EQ(rels.size(), 2u);
	EXPECT_DOUBLE_EQ(rels[0].t1, 10.5);
	EXPECT_DOUBLE_EQ(rels[0].t2, 12.25);
	EXPECT_DOUBLE_EQ(rels[0].delta.x, 1.0);
	EXPECT_DOUBLE_EQ(rels[0].delta.y, -2.0);
	EXPECT_DOUBLE_EQ(rels[0].delta.phi, 0.5);  // yaw, not z/roll/pitch
	EXPECT_DOUBLE_EQ(rels[1].t1, 12.25);
	EXPECT_DOUBLE_EQ(rels[1].t2, 11.0);	 // order kept, t2 < t1 allowed
	EXPECT_DOUBLE_EQ(rels[1].delta.x, -0.056990);
	EXPECT_DOUBLE_EQ(rels[1].delta.phi, -1.682210);
}

TEST_F(RelationsFileTest, BadLinesReportFileAndLine)
{
	const std::string good = "1 2 0 0 0 0 0 0\n";
	struct Case
	{
		const char* line;
		const char* what;
	};
	const Case cases[] = {
		{"1 2 3 4 5 6 7", "too few fields"}, {"1 2 3 4 5 6 7 8 9", "too many fields"},
		{"1 2 3 x 5 6 7 8", "not a number"}, {"1 2 3 4.5abc 5 6 7 8", "not a number"},
		{"1 2 nan 4 5 6 7 8", "not finite"}, {"1 2 3 4 5 6 7 inf", "not finite"}};
	for (const auto& c : cases)
	{
		const auto p = write("bad.relations", "# header\n" + good + c.line + "\n" + good);
		const auto msg = errorOf([&] { loadRelations(p); });
		EXPECT_EQ(msg.rfind(p + ":3: ", 0), 0u) << msg;
		EXPECT_NE(msg.find(c.what), std::string::npos) << msg;
		EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
	}
}

TEST_F(RelationsFileTest, MissingFileThrows)
{
	const auto p = tmp_.path("does_not_exist.relations");
	const auto msg = errorOf([&] { loadRelations(p); });
	EXPECT_NE(msg.find(p), std::string::npos) << msg;
	EXPECT_THROW(loadGroundTruthPath(p), std::runtime_error);
	EXPECT_THROW(loadTrajectoryTxt(p), std::runtime_error);
}

TEST_F(RelationsFileTest, TrajectoryTxtRoundTrip)
{
	const mrpt_gbaram::Trajectory tr = {
		{976052905.167303, {1.5, -2.25, 0.125}}, {976052906.5, {0, 0, -3.0}}};
	std::ostringstream os;
	writeTrajectoryTxt(os, tr);
	EXPECT_EQ(
		os.str(),
		"976052905.167303 1.500000 -2.250000 0.125000\n"
		"976052906.500000 0.000000 0.000000 -3.000000\n");

	// With a comment and the optional place_id column.
	const auto p = write(
		"trajectory.txt", "# timestamp x y theta place_id\n" + os.str() + "976052907 1 2 3 7\n");
	const auto back = loadTrajectoryTxt(p);
	ASSERT_EQ(back.size(), 3u);
	EXPECT_DOUBLE_EQ(back[0].t, 976052905.167303);
	EXPECT_DOUBLE_EQ(back[0].pose.y, -2.25);
	EXPECT_DOUBLE_EQ(back[1].pose.phi, -3.0);
	EXPECT_DOUBLE_EQ(back[2].pose.x, 1.0);

	const auto bad = write("back.txt", "2 0 0 0\n1 0 0 0\n");
	const auto msg = errorOf([&] { loadTrajectoryTxt(bad); });
	EXPECT_EQ(msg.rfind(bad + ":2: ", 0), 0u) << msg;
	const auto six = write("six.txt", "1 0 0 0 1 2\n");
	EXPECT_NE(
		errorOf([&] { loadTrajectoryTxt(six); }).find(six + ":1: too many"), std::string::npos);
}

TEST_F(RelationsFileTest, GroundTruthPathCrafted)
{
	const auto p = write("gt.txt", "0.5 1 2 0.25\n# c\n0.6 1.5 2.5 0.3 99\n");
	const auto gt = loadGroundTruthPath(p);
	ASSERT_EQ(gt.size(), 2u);
	EXPECT_DOUBLE_EQ(gt[1].t, 0.6);
	EXPECT_DOUBLE_EQ(gt[1].pose.x, 1.5);
	EXPECT_DOUBLE_EQ(gt[1].pose.phi, 0.3);
	const auto bad = write("gt_bad.txt", "0.5 1 2\n");
	EXPECT_NE(
		errorOf([&] { loadGroundTruthPath(bad); }).find(bad + ":1: too few"), std::string::npos);
}

TEST(RelationsFileData, MrptSimulatedGroundTruth)
{
	if (!fs::exists(kSimulGT)) GTEST_SKIP() << "not installed: " << kSimulGT;
	const auto gt = loadGroundTruthPath(kSimulGT);
	ASSERT_EQ(gt.size(), 1734u);
	EXPECT_DOUBLE_EQ(gt[0].t, 1464600320.989009);
	// Line 100: "1464600329.066684 4.203 0.000 0.000"
	EXPECT_DOUBLE_EQ(gt[99].t, 1464600329.066684);
	EXPECT_DOUBLE_EQ(gt[99].pose.x, 4.203);
	// Last line: "1464600553.136479 -9.498 -18.341 -2.522"
	EXPECT_DOUBLE_EQ(gt.back().pose.y, -18.341);
	EXPECT_DOUBLE_EQ(gt.back().pose.phi, -2.522);
}

TEST(RelationsFileData, IntelRelations)
{
	if (!fs::exists(kIntel)) GTEST_SKIP() << "dataset missing: " << kIntel;
	const auto rels = loadRelations(kIntel);
	ASSERT_EQ(rels.size(), 2984u);
	// First line: 976052905.167303 976052911.885496 -0.056990 -0.128430 0 0 0 -1.682210
	EXPECT_DOUBLE_EQ(rels[0].t1, 976052905.167303);
	EXPECT_DOUBLE_EQ(rels[0].t2, 976052911.885496);
	EXPECT_DOUBLE_EQ(rels[0].delta.x, -0.056990);
	EXPECT_DOUBLE_EQ(rels[0].delta.y, -0.128430);
	EXPECT_DOUBLE_EQ(rels[0].delta.phi, -1.682210);

	// A trajectory made of the relation timestamps themselves: every
	// relation time is found, even with a zero time gap.
	mrpt_gbaram::Trajectory tr;
	for (const auto& r : rels)
	{
		tr.push_back({r.t1, {}});
		tr.push_back({r.t2, {}});
	}
	std::sort(tr.begin(), tr.end(), [](const auto& a, const auto& b) { return a.t < b.t; });
	const auto rep = mrpt_gbaram::evaluateRelations(tr, rels, 0.0);
	EXPECT_EQ(rep.relations, 2984u);
	EXPECT_EQ(rep.missing, 0u);
	EXPECT_EQ(rep.trans_m.count, 2984u);
	// All poses are identity, so each error is |delta|: the first one's.
	EXPECT_NEAR(rep.per_relation_trans[0], std::hypot(-0.056990, -0.128430), 1e-12);
}
