/* Relation metric (Kümmerle 2009) and absolute trajectory error, checked
 * against answers worked out by hand. */
#include <gtest/gtest.h>
#include <mrpt_gbaram/eval/RelationMetric.h>
#include <mrpt_gbaram/eval/TrajectoryError.h>

#include <cmath>
#include <stdexcept>

using mrpt::math::TPose2D;
using namespace mrpt_gbaram;

namespace
{
constexpr double kPi = 3.14159265358979323846;
constexpr double deg(double d)
{
	return d * kPi / 180.0;
}

// A square-ish loop, one pose per second, t = 0..7.
Trajectory groundTruth()
{
	return {{0, {0, 0, 0}},		   {1, {1, 0, 0}},		  {2, {2, 0, deg(90)}},
			{3, {2, 1, deg(90)}},  {4, {2, 2, deg(180)}}, {5, {1, 2, deg(180)}},
			{6, {0, 2, deg(-90)}}, {7, {0, 1, deg(-90)}}};
}

// Relations computed by hand from groundTruth() (pose t2 seen from pose t1).
std::vector<Relation> handRelations()
{
	return {{0, 1, {1, 0, 0}},	// straight ahead
			{1, 2, {1, 0, deg(90)}},  // then turn left in place
			{2, 3, {1, 0, 0}},	// heading +y: world +y is local +x
			{3, 4, {1, 0, deg(90)}},  {0, 4, {2, 2, deg(180)}},	 // first frame is the world frame
			{2, 6, {2, 2, deg(180)}},  // (0,2) seen from (2,0) heading +y
			{7, 0, {1, 0, deg(90)}}};  // (0,0,0) seen from (0,1) heading -y
}

Trajectory rigidlyMoved(const Trajectory& tr, const TPose2D& T)
{
	Trajectory out;
	for (const auto& p : tr) out.push_back({p.t, composePose(T, p.pose)});
	return out;
}
}  // namespace

TEST(RelationMetric, PerfectTrajectoryHasZeroError)
{
	const auto r = evaluateRelations(groundTruth(), handRelations());
	EXPECT_EQ(r.relations, 7u);
	EXPECT_EQ(r.missing, 0u);
	EXPECT_EQ(r.trans_m.count, 7u);
	ASSERT_EQ(r.per_relation_trans.size(), 7u);
	for (std::size_t i = 0; i < 7; ++i)
	{
		EXPECT_NEAR(r.per_relation_trans[i], 0, 1e-12) << "relation " << i;
		EXPECT_NEAR(r.per_relation_rot_deg[i], 0, 1e-10) << "relation " << i;
	}
	EXPECT_NEAR(r.trans_m.max, 0, 1e-12);
	EXPECT_NEAR(r.rot_deg.max, 0, 1e-10);
	EXPECT_DOUBLE_EQ(r.per_relation_t2[4], 4.0);
}

TEST(RelationMetric, WorldFrameDeltaIsWrong)
{
	// Relation (2→3) in WORLD coordinates would be (0,1): with the local-frame
	// convention this must score sqrt(2) m, not zero.
	const auto r = evaluateRelations(groundTruth(), {{2, 3, {0, 1, 0}}});
	ASSERT_EQ(r.per_relation_trans.size(), 1u);
	EXPECT_NEAR(r.per_relation_trans[0], std::sqrt(2.0), 1e-12);
}

TEST(RelationMetric, RigidlyMovedTrajectoryHasZeroError)
{
	const auto est = rigidlyMoved(groundTruth(), {5, -3, 0.7});
	const auto r = evaluateRelations(est, handRelations());
	EXPECT_EQ(r.missing, 0u);
	EXPECT_NEAR(r.trans_m.max, 0, 1e-12);
	EXPECT_NEAR(r.rot_deg.max, 0, 1e-10);
}

TEST(RelationMetric, ExtraTranslationOnOnePose)
{
	auto est = groundTruth();
	est[2].pose.x += 0.18;	// |(0.18, 0.24)| = 0.3, in the world frame
	est[2].pose.y += 0.24;
	const std::vector<Relation> rels = {
		{0, 1, {1, 0, 0}},
		{1, 2, {1, 0, deg(90)}},  // pose 2 second
		{2, 3, {1, 0, 0}},
		{3, 4, {1, 0, deg(90)}}};  // pose 2 first, untouched
	const auto r = evaluateRelations(est, rels);
	ASSERT_EQ(r.per_relation_trans.size(), 4u);
	EXPECT_NEAR(r.per_relation_trans[0], 0.0, 1e-12);
	EXPECT_NEAR(r.per_relation_trans[1], 0.3, 1e-12);
	EXPECT_NEAR(r.per_relation_trans[2], 0.3, 1e-12);
	EXPECT_NEAR(r.per_relation_trans[3], 0.0, 1e-12);
	for (double rot : r.per_relation_rot_deg) EXPECT_NEAR(rot, 0, 1e-10);
	// Values {0, .3, .3, 0}: mean .15, POPULATION std .15 (sample std would
	// be .1732), max .3.
	EXPECT_NEAR(r.trans_m.mean, 0.15, 1e-12);
	EXPECT_NEAR(r.trans_m.std, 0.15, 1e-12);
	EXPECT_NEAR(r.trans_m.max, 0.3, 1e-12);
	EXPECT_EQ(r.trans_m.count, 4u);
}

TEST(RelationMetric, RotationErrorOnSecondAndFirstPose)
{
	auto est = groundTruth();
	est[2].pose.phi += deg(-2);
	const auto r = evaluateRelations(est, {{1, 2, {1, 0, deg(90)}}, {2, 3, {1, 0, 0}}});
	ASSERT_EQ(r.per_relation_rot_deg.size(), 2u);
	// Second pose rotated: pure 2° rotation error (absolute value).
	EXPECT_NEAR(r.per_relation_rot_deg[0], 2.0, 1e-10);
	EXPECT_NEAR(r.per_relation_trans[0], 0.0, 1e-12);
	// First pose rotated: the 1 m delta is seen 2° off, chord 2·sin(1°).
	EXPECT_NEAR(r.per_relation_rot_deg[1], 2.0, 1e-10);
	EXPECT_NEAR(r.per_relation_trans[1], 0.034904812874567, 1e-12);
}

TEST(RelationMetric, RotationErrorWrapsAroundPi)
{
	// Estimated relative heading -179°, ground truth +179°: 2°, not 358°.
	const Trajectory est = {{0, {0, 0, 0}}, {1, {0, 0, deg(-179)}}};
	const auto r = evaluateRelations(est, {{0, 1, {0, 0, deg(179)}}});
	ASSERT_EQ(r.per_relation_rot_deg.size(), 1u);
	EXPECT_NEAR(r.per_relation_rot_deg[0], 2.0, 1e-9);
}

TEST(RelationMetric, NearestTimeLookupAndMissing)
{
	const auto gt = groundTruth();
	const std::vector<Relation> rels = {
		{1.04, 2.0, {1, 0, deg(90)}},  // 0.04 s off: matched to t=1
		{1.0, 1.94, {1, 0, deg(90)}},  // 0.06 s off: missing
		{0.0, 10.0, {0, 0, 0}},	 // after the end: missing
		{-0.06, 1.0, {1, 0, 0}}};  // before the start: missing
	const auto r = evaluateRelations(gt, rels, 0.05);
	EXPECT_EQ(r.relations, 4u);
	EXPECT_EQ(r.missing, 3u);
	EXPECT_EQ(r.trans_m.count, 1u);
	ASSERT_EQ(r.per_relation_trans.size(), 1u);
	EXPECT_NEAR(r.per_relation_trans[0], 0, 1e-12);
	EXPECT_DOUBLE_EQ(r.per_relation_t2[0], 2.0);

	// With a larger gap the two 0.06 s ones are matched too.
	EXPECT_EQ(evaluateRelations(gt, rels, 0.07).missing, 1u);

	// Nearest, not the next one: 1.6 is closer to 2 than to 1; 1.4 to 1.
	EXPECT_EQ(nearestInTime(gt, 1.6, 1.0), std::optional<std::size_t>(2));
	EXPECT_EQ(nearestInTime(gt, 1.4, 1.0), std::optional<std::size_t>(1));
	EXPECT_EQ(nearestInTime(gt, 7.3, 1.0), std::optional<std::size_t>(7));
	EXPECT_EQ(nearestInTime(gt, -0.3, 1.0), std::optional<std::size_t>(0));
	EXPECT_FALSE(nearestInTime(gt, 1.5, 0.4).has_value());
	EXPECT_FALSE(nearestInTime({}, 0.0, 1.0).has_value());
}

TEST(RelationMetric, ErrorStatsByHand)
{
	const auto s = computeErrorStats({1, 2, 3, 4});
	EXPECT_DOUBLE_EQ(s.mean, 2.5);
	EXPECT_NEAR(s.std, std::sqrt(1.25), 1e-15);	 // population std
	EXPECT_DOUBLE_EQ(s.max, 4.0);
	EXPECT_EQ(s.count, 4u);
	const auto e = computeErrorStats({});
	EXPECT_EQ(e.count, 0u);
	EXPECT_EQ(e.mean, 0.0);
	EXPECT_EQ(e.std, 0.0);
	EXPECT_EQ(e.max, 0.0);
}

TEST(RelationMetric, EmptyInputs)
{
	const auto r = evaluateRelations({}, handRelations());
	EXPECT_EQ(r.relations, 7u);
	EXPECT_EQ(r.missing, 7u);
	EXPECT_EQ(r.trans_m.count, 0u);
	EXPECT_EQ(evaluateRelations(groundTruth(), {}).relations, 0u);
}

TEST(RelationMetric, UnsortedEstimateThrows)
{
	auto est = groundTruth();
	std::swap(est[3], est[4]);
	EXPECT_THROW(evaluateRelations(est, handRelations()), std::invalid_argument);
	EXPECT_THROW(evaluateRelations(groundTruth(), handRelations(), -1.0), std::invalid_argument);
}

TEST(PoseAlgebra, ComposeAndRelative)
{
	const TPose2D a(1, 2, deg(90));
	const TPose2D p = composePose(a, {1, 0, 0});
	EXPECT_NEAR(p.x, 1, 1e-12);
	EXPECT_NEAR(p.y, 3, 1e-12);
	EXPECT_NEAR(p.phi, deg(90), 1e-12);
	const TPose2D q = relativePose(a, {1, 3, deg(180)});
	EXPECT_NEAR(q.x, 1, 1e-12);
	EXPECT_NEAR(q.y, 0, 1e-12);
	EXPECT_NEAR(q.phi, deg(90), 1e-12);
}

TEST(TrajectoryError, PerfectIsZero)
{
	const auto r = absoluteTrajectoryError(groundTruth(), groundTruth());
	EXPECT_EQ(r.matched, 8u);
	EXPECT_EQ(r.missing, 0u);
	EXPECT_NEAR(r.rmse_m, 0, 1e-12);
	EXPECT_NEAR(r.alignment.x, 0, 1e-12);
	EXPECT_NEAR(r.alignment.y, 0, 1e-12);
	EXPECT_NEAR(r.alignment.phi, 0, 1e-12);
}

TEST(TrajectoryError, RecoversKnownRigidTransform)
{
	// est = T ⊕ gt with T = (1, 2, 90°); the alignment must be T⁻¹, which is
	// (-Rᵀt, -90°) = (-2, 1, -90°) worked out by hand.
	const auto est = rigidlyMoved(groundTruth(), {1, 2, deg(90)});
	const auto r = absoluteTrajectoryError(est, groundTruth());
	EXPECT_EQ(r.matched, 8u);
	EXPECT_NEAR(r.rmse_m, 0, 1e-12);
	EXPECT_NEAR(r.max_m, 0, 1e-12);
	EXPECT_NEAR(r.alignment.x, -2, 1e-12);
	EXPECT_NEAR(r.alignment.y, 1, 1e-12);
	EXPECT_NEAR(r.alignment.phi, deg(-90), 1e-12);

	const auto aligned = alignTrajectory(est, r.alignment);
	ASSERT_EQ(aligned.size(), 8u);
	for (std::size_t i = 0; i < 8; ++i)
	{
		EXPECT_DOUBLE_EQ(aligned[i].t, groundTruth()[i].t);
		EXPECT_NEAR(aligned[i].pose.x, groundTruth()[i].pose.x, 1e-12);
		EXPECT_NEAR(aligned[i].pose.y, groundTruth()[i].pose.y, 1e-12);
	}
}

TEST(TrajectoryError, KnownResidualAfterAlignment)
{
	// gt: a diamond of radius 1. est: the same diamond of radius 1.1, moved
	// by T. By symmetry the best alignment undoes T exactly and leaves a
	// 0.1 m error on every point. One extra pose has no gt in time.
	const Trajectory gt = {{0, {1, 0, 0}}, {1, {0, 1, 0}}, {2, {-1, 0, 0}}, {3, {0, -1, 0}}};
	Trajectory est = {
		{0.01, {1.1, 0, 0}},
		{1, {0, 1.1, 0}},
		{2, {-1.1, 0, 0}},
		{2.99, {0, -1.1, 0}},
		{9, {0, 0, 0}}};
	est = rigidlyMoved(est, {1, 2, deg(90)});
	const auto r = absoluteTrajectoryError(est, gt, 0.05);
	EXPECT_EQ(r.matched, 4u);
	EXPECT_EQ(r.missing, 1u);
	EXPECT_NEAR(r.rmse_m, 0.1, 1e-12);
	EXPECT_NEAR(r.mean_m, 0.1, 1e-12);
	EXPECT_NEAR(r.max_m, 0.1, 1e-12);
	EXPECT_NEAR(r.alignment.x, -2, 1e-12);
	EXPECT_NEAR(r.alignment.y, 1, 1e-12);
	EXPECT_NEAR(r.alignment.phi, deg(-90), 1e-12);
}

TEST(TrajectoryError, RmseMeanMaxDiffer)
{
	// Radial errors {0.3, 0.3, 0, 0} on a symmetric cross: centroids stay at
	// the origin and the cross-covariance has no rotational part, so the
	// alignment is the identity and the residuals stay as they are:
	// rmse = sqrt(0.18 / 4), mean = 0.15, max = 0.3.
	const Trajectory gt = {{0, {1, 0, 0}}, {1, {-1, 0, 0}}, {2, {0, 1, 0}}, {3, {0, -1, 0}}};
	const Trajectory est = {{0, {1.3, 0, 0}}, {1, {-1.3, 0, 0}}, {2, {0, 1, 0}}, {3, {0, -1, 0}}};
	const auto r = absoluteTrajectoryError(est, gt);
	EXPECT_NEAR(r.rmse_m, std::sqrt(0.045), 1e-12);
	EXPECT_NEAR(r.mean_m, 0.15, 1e-12);
	EXPECT_NEAR(r.max_m, 0.3, 1e-12);
	EXPECT_NEAR(r.alignment.phi, 0, 1e-12);
}

TEST(TrajectoryError, SingleMatchIsAlignedByTranslation)
{
	const auto r = absoluteTrajectoryError({{0, {5, 5, 1}}}, {{0, {-1, 2, 0}}});
	EXPECT_EQ(r.matched, 1u);
	EXPECT_NEAR(r.rmse_m, 0, 1e-12);
	EXPECT_NEAR(r.alignment.x, -6, 1e-12);
	EXPECT_NEAR(r.alignment.y, -3, 1e-12);
	EXPECT_NEAR(r.alignment.phi, 0, 1e-12);
}

TEST(TrajectoryError, NoMatchesAndUnsortedGt)
{
	const auto r = absoluteTrajectoryError({{100, {1, 1, 0}}}, groundTruth());
	EXPECT_EQ(r.matched, 0u);
	EXPECT_EQ(r.missing, 1u);
	EXPECT_EQ(r.rmse_m, 0.0);

	auto gt = groundTruth();
	std::swap(gt[0], gt[5]);
	EXPECT_THROW(absoluteTrajectoryError(groundTruth(), gt), std::invalid_argument);
}
