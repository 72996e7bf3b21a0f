/* The relation loaders' stream entry points (RelationsFile.h) and the
 * error statistics on extreme values; the inputs found by fuzz_relations
 * (tests/fuzz) are kept here as regression tests. */
#include <gbaram_apps/io/RelationsFile.h>
#include <gtest/gtest.h>
#include <mrpt_gbaram/eval/RelationMetric.h>

#include <cfloat>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

using namespace gbaram_apps;
using mrpt_gbaram::computeErrorStats;

TEST(RelationsStream, ReadsRelationsAndNamesTheStreamInErrors)
{
	std::istringstream good("# t1 t2 x y z roll pitch yaw\n1 2 0.5 -0.25 0 0 0 0.1\r\n\n");
	const auto rels = loadRelations(good, "given.relations");
	ASSERT_EQ(rels.size(), 1u);
	EXPECT_EQ(rels[0].t2, 2.0);
	EXPECT_EQ(rels[0].delta.y, -0.25);
	EXPECT_EQ(rels[0].delta.phi, 0.1);

	std::istringstream bad("1 2 0.5 -0.25 0 0 0 0.1\n1 2 x 0 0 0 0 0\n");
	try
	{
		loadRelations(bad, "given.relations");
		FAIL() << "a non-numeric field must throw";
	}
	catch (const std::runtime_error& e)
	{
		EXPECT_EQ(std::string(e.what()).rfind("given.relations:2: field 3", 0), 0u) << e.what();
	}
}

TEST(RelationsStream, ReadsAGroundTruthPath)
{
	std::istringstream in("0 0 0 0\n1 1 0 0.1 9 9\n");
	const auto traj = loadGroundTruthPath(in, "gt.txt");
	ASSERT_EQ(traj.size(), 2u);
	EXPECT_EQ(traj[1].t, 1.0);
	EXPECT_EQ(traj[1].pose.phi, 0.1);
	std::istringstream back("1 0 0 0\n0.5 0 0 0\n");
	EXPECT_THROW(loadGroundTruthPath(back, "gt.txt"), std::runtime_error);
}

TEST(ErrorStats, OrdinaryValuesAreExact)
{
	const auto s = computeErrorStats({1, 2, 3, 4});
	EXPECT_EQ(s.mean, 2.5);
	EXPECT_EQ(s.std, std::sqrt(1.25));
	EXPECT_EQ(s.max, 4.0);
}

TEST(ErrorStats, ValuesNearDblMaxGiveAFiniteMeanAndStd)
{
	// Summing them overflowed to inf: the mean of finite values is finite.
	const auto same = computeErrorStats({1e308, 1e308, 1e308});
	EXPECT_DOUBLE_EQ(same.mean, 1e308);
	EXPECT_EQ(same.std, 0.0);
	const auto spread = computeErrorStats({0, DBL_MAX});
	EXPECT_DOUBLE_EQ(spread.mean, DBL_MAX / 2);
	EXPECT_DOUBLE_EQ(spread.std, DBL_MAX / 2);
	EXPECT_EQ(spread.max, DBL_MAX);
}

TEST(ErrorStats, FuzzRegressionHugeGroundTruthCoordinate)
{
	// fuzz_relations' crash (tests/fuzz/regressions/relations/
	// overflowing-mean.GT.txt): a path 1e308 m out gave errors whose mean
	// was inf.
	std::istringstream in("0 0 1e308 0 0\r\n\r\n1 2 0 0.\r\n2 0 0.5 -4");
	const auto traj = loadGroundTruthPath(in, "overflowing-mean.GT.txt");
	ASSERT_EQ(traj.size(), 3u);
	const std::vector<mrpt_gbaram::Relation> rels = {
		{0.0, 1.0, {1.0, 0.0, 0.1}}, {0.5, 2.5, {2.0, 0.5, -0.2}}};
	const auto rep = mrpt_gbaram::evaluateRelations(traj, rels, 0.5);
	ASSERT_EQ(rep.per_relation_trans.size(), 2u);
	for (double v : rep.per_relation_trans) ASSERT_TRUE(std::isfinite(v));
	EXPECT_TRUE(std::isfinite(rep.trans_m.mean));
	EXPECT_TRUE(std::isfinite(rep.trans_m.std));
	EXPECT_GT(rep.trans_m.mean, 1e307);
}
