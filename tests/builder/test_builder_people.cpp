// The SLAM builder among walking people (issue #10, part A): the corridor
// loop of test_builder_sim driven twice at 0.5 m/s, scanned by 1081 beams
// over 270 deg, with five people in the robot's corridor (SimPeople.h: one
// walking towards the robot, one walking with it at its speed, the others in
// both directions at 0.5-1.5 m/s). Ground truth is the simulated path and
// the static world, never the builder's own output. Default parameters,
// fixed seeds.
#include <SimPeople.h>
#include <SimRun.h>
#include <gtest/gtest.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>
#include <mrpt_gbaram/eval/PoseHelpers.h>
#include <mrpt_gbaram/eval/TrajectoryError.h>
#include <mrpt_gbaram/metric/GridMapper.h>
#include "metric/MatchField.h"

#include <cmath>
#include <cstdio>
#include <map>

using mrpt_gbaram::CMetricMapBuilderGBARAM;
using mrpt_gbaram::TGBARAMParams;
using mrpt_gbaram::Trajectory;

namespace
{
using ScanList = std::vector<mrpt::obs::CObservation2DRangeScan::Ptr>;
constexpr unsigned kLaps = 2;

struct PeopleSim
{
	mrpt::maps::COccupancyGridMap2D world;
	Trajectory gt;
	ScanList scans, scansNoPeople;
	std::size_t personBeams = 0;
};

ScanList copyScans(const ScanList& s)
{
	ScanList out;
	for (const auto& p : s) out.push_back(std::make_shared<mrpt::obs::CObservation2DRangeScan>(*p));
	return out;
}

const PeopleSim& sim()
{
	static const PeopleSim d = [] {
		PeopleSim s;
		s.world = gbaram_test::makeCorridorLoopWorld();
		gbaram_test::TrajectoryOptions to;
		to.loops = kLaps;
		s.gt = gbaram_test::makeLoopTrajectory(to);
		gbaram_test::ScanSimOptions so;	 // 1081 beams over 270 deg
		so.rangeNoiseStd = 0.015;
		so.seed = 11;
		s.scansNoPeople = gbaram_test::simulateScans(s.world, s.gt, so);
		s.scans = copyScans(s.scansNoPeople);
		gbaram_test::PeopleOptions po;	// 5 people, seed 1
		const gbaram_test::PeopleWorld people(s.gt, po);
		s.personBeams = people.addToScans(s.scans, so.rangeNoiseStd);
		return s;
	}();
	return d;
}

struct RunResult
{
	mrpt_gbaram::ATEReport ate, ateLap1;
	std::size_t lap1Places = 0, laterPlaces = 0;
};

/** The builder (default parameters but field_erase_below and
 * field_confirm_hits; no odometry) over `scans` with `seed`, its map
 * started at the truth's first pose. */
RunResult run(const ScanList& scans, uint64_t seed, double eraseBelow, unsigned confirmHits)
{
	TGBARAMParams p;
	p.builder.seed = seed;
	p.grid.field_erase_below = eraseBelow;
	p.grid.field_confirm_hits = confirmHits;
	const auto& gt = sim().gt;
	const auto b = gbaram_test::builderAtStart(gt, p);
	RunResult r;
	for (std::size_t i = 0; i < scans.size(); i++)
	{
		b->processScan(*scans[i]);
		if (i + 1 == gt.size() / kLaps) r.lap1Places = b->places().aram().size();
	}
	r.laterPlaces = b->places().aram().size() - r.lap1Places;
	r.ate = mrpt_gbaram::absoluteTrajectoryError(b->trajectory(), gt);
	const Trajectory lap1(b->trajectory().begin(), b->trajectory().begin() + gt.size() / kLaps);
	r.ateLap1 = mrpt_gbaram::absoluteTrajectoryError(lap1, gt);
	return r;
}

/** The seeds every configuration runs with: its figures are the mean and the
 * worst over them (one seed decides nothing here: erasing was better than
 * not at seeds 1 and 2 and worse at seed 3 with the old prior). */
constexpr uint64_t kSeeds[] = {1, 2, 3};

/** One configuration over kSeeds. */
struct SeedRuns
{
	double mean = 0, worst = 0;	 //!< ATE rmse [m]
	std::size_t lap1Places = 0, laterPlaces = 0;  //!< summed over the seeds
	bool allMatched = true;
};

/** The runs, by name, made once per process (the file is one CTest test).
 * "people-off": field_erase_below = -1 (the default: stamps are
 * permanent); "people-on": 0 (seen-through cells leave the field);
 * "people-confirm": field_confirm_hits = 3; "no-people": the default
 * without people. */
const SeedRuns& cached(const std::string& key)
{
	static std::map<std::string, SeedRuns> runs;
	auto it = runs.find(key);
	if (it != runs.end()) return it->second;
	SeedRuns out;
	for (const uint64_t seed : kSeeds)
	{
		const RunResult r = key == "people-on" ? run(sim().scans, seed, 0.0, 1)
			: key == "people-off"			   ? run(sim().scans, seed, -1.0, 1)
			: key == "people-confirm"		   ? run(sim().scans, seed, -1.0, 3)
											   : run(sim().scansNoPeople, seed, -1.0, 1);
		std::printf(
			"[ people   ] %-16s seed %u: ATE rmse %.4f m (max %.3f; lap 1 %.4f), places lap 1 "
			"%zu, later %zu\n",
			key.c_str(), static_cast<unsigned>(seed), r.ate.rmse_m, r.ate.max_m, r.ateLap1.rmse_m,
			r.lap1Places, r.laterPlaces);
		out.mean += r.ate.rmse_m / static_cast<double>(std::size(kSeeds));
		out.worst = std::max(out.worst, r.ate.rmse_m);
		out.lap1Places += r.lap1Places;
		out.laterPlaces += r.laterPlaces;
		out.allMatched = out.allMatched && r.ate.matched == sim().gt.size();
	}
	std::printf("[ people   ] %-16s mean %.4f m, worst %.4f m\n", key.c_str(), out.mean, out.worst);
	return runs.emplace(key, out).first->second;
}

/** Ghosts of mapping at the TRUE poses (tracking errors left out): grid
 * cells occupied (p >= 0.8) and match-field stamps where the static world is
 * free (0.1 m of slack: the simulator overshoots walls by up to a cell). */
struct MappingGhosts
{
	std::size_t grid = 0, field = 0, erased = 0;
};
MappingGhosts mapAtTruth(double eraseBelow, unsigned confirmHits = 1)
{
	mrpt_gbaram::TGridOptions o;  // the defaults but for these two
	o.field_erase_below = eraseBelow;
	o.field_confirm_hits = confirmHits;
	mrpt_gbaram::GridMapper m(o);
	const auto& s = sim();
	for (std::size_t i = 0; i < s.scans.size(); i++)
		m.insert(
			*s.scans[i], mrpt_gbaram::makeScanBeams(*s.scans[i], static_cast<float>(o.min_range)),
			s.gt[i].pose);
	MappingGhosts r;
	r.grid = gbaram_test::countGhostCells(s.world, m.grid(), {0, 0, 0}, 0.1, 0.8);
	const auto& g = m.grid();
	for (int y = 0; y < m.field().sizeY(); y++)
		for (int x = 0; x < m.field().sizeX(); x++)
			if (m.field().stamped(x, y) &&
				gbaram_test::freeInStaticWorld(s.world, g.idx2x(x), g.idx2y(y), 0.1))
				r.field++;
	r.erased = m.fieldErased();
	std::printf(
		"[ people   ] mapped at the truth, field_erase_below %g, field_confirm_hits %u: ghost "
		"cells %zu in the grid, %zu in the field (%zu erased)\n",
		eraseBelow, confirmHits, r.grid, r.field, r.erased);
	return r;
}

// Measured (2026-12-25, 2 laps, no odometry, seeds 1-3, mean / worst ATE
// rmse): field_erase_below = -1 (the default) 3.74 / 4.77 m, 0: 2.77 / 2.92
// m; without people 0.121 / 0.156 m. Issue #10's target (0.10 m, <= 1.5x
// without people) is NOT met: erasing the trails is not enough. This bound
// catches a regression of what erasing does gain.
constexpr double kErasingGain = 0.85;  // mean ATE(on) < 0.85 x mean ATE(off)

// [GRID] field_confirm_hits = 3 (a cell stamps the field once three
// insertions have hit it; off by default, docs/ACCURACY.md says why).
// Measured (2026-12-25, no odometry, seeds 1-3): ATE rmse 0.325 / 0.229 /
// 0.197 m (default: 2.75 / 4.77 / 3.70 m). Issue #10's targets are not met:
// 0.250 m mean, 2.1x the 0.121 m without people.
constexpr double kConfirmedWorstMax = 0.5;	// [m], the worst seed
constexpr double kConfirmedGain = 0.2;	// mean ATE(confirm) < 0.2 x mean ATE(off)
}  // namespace

TEST(BuilderPeople, WorldHasPeopleInTheScans)
{
	const auto& s = sim();
	ASSERT_EQ(s.scans.size(), s.gt.size());
	// Each person covers tens of beams when near; over 2 laps that adds up.
	std::printf("[ people   ] %zu beams hit a person\n", s.personBeams);
	EXPECT_GT(s.personBeams, 50000u);
	gbaram_test::PeopleWorld pw(s.gt);
	ASSERT_GE(pw.people().size(), 4u);
	int withRobot = 0, against = 0;
	for (const auto& p : pw.people())
	{
		EXPECT_GE(p.radius, 0.2);
		EXPECT_LE(p.radius, 0.3);
		if (!p.follower)
		{
			EXPECT_GE(p.speed, 0.5);
			EXPECT_LE(p.speed, 1.5);
		}
		(p.dir > 0 ? withRobot : against)++;
	}
	EXPECT_GE(withRobot, 2);
	EXPECT_GE(against, 2);
	// Person 0 starts ahead of the robot in its corridor and walks at it.
	const auto p0 = pw.position(0, 0), p0later = pw.position(0, 10);
	EXPECT_NEAR(p0.y, 1.0, 1.0);
	EXPECT_GT(p0.x, s.gt[0].pose.x + 3.0);
	EXPECT_LT(p0later.x, p0.x);
	// Person 1 keeps its distance to the robot.
	for (std::size_t i : {0u, 500u, 1000u})
	{
		const auto f = pw.position(1, i);
		const double d = std::hypot(f.x - s.gt[i].pose.x, f.y - s.gt[i].pose.y);
		EXPECT_GT(d, 3.0);
		EXPECT_LT(d, 8.5);
	}
}

TEST(BuilderPeople, StaticWorldQueries)
{
	const auto& w = sim().world;
	EXPECT_TRUE(gbaram_test::freeInStaticWorld(w, 12.0, 1.0, 0.15));
	EXPECT_FALSE(gbaram_test::freeInStaticWorld(w, 8.0, 2.1, 0.0));	 // inner block wall
	EXPECT_FALSE(gbaram_test::freeInStaticWorld(w, 8.0, 1.9, 0.15));  // near it
	EXPECT_FALSE(gbaram_test::freeInStaticWorld(w, 12.0, 8.0, 0.0));  // unknown inside
}

TEST(BuilderPeople, PeopleLeaveNoTrailInTheField)
{
	const auto on = mapAtTruth(0.0);
	const auto off = mapAtTruth(-1);
	ASSERT_GT(off.field, 500u) << "without erasing, people leave trails (else this tests nothing)";
	// Measured: 5388 trail stamps without erasing, 38 with.
	EXPECT_LT(on.field, 150u);
	EXPECT_LT(on.field, off.field / 20);
	EXPECT_GT(on.erased, 0u);
	// The grid itself (MRPT's Bayesian update) clears the trails either way.
	EXPECT_LT(on.grid, 100u);
}

TEST(BuilderPeople, ErasingTrailsTracksBetter)
{
	const auto& on = cached("people-on");
	const auto& off = cached("people-off");
	const auto& none = cached("no-people");
	EXPECT_TRUE(on.allMatched);
	EXPECT_LT(on.mean, kErasingGain * off.mean);
	// People still cost accuracy (the targets are not met): if this
	// fails, tighten the bound above instead.
	EXPECT_GT(on.mean, none.mean);
}

TEST(BuilderPeople, ConfirmedStampsDoNotFollowPeople)
{
	const auto& confirm = cached("people-confirm");
	const auto& off = cached("people-off");
	EXPECT_TRUE(confirm.allMatched);
	EXPECT_LT(confirm.worst, kConfirmedWorstMax);
	EXPECT_LT(confirm.mean, kConfirmedGain * off.mean);
	// The places layer recognises lap 1's places on lap 2 (measured: 23 new
	// places after 208 on lap 1, over the three seeds; the default makes
	// 162).
	EXPECT_LT(confirm.laterPlaces, confirm.lap1Places / 5);
}

TEST(BuilderPeople, ConfirmedStampsLeaveNoTrail)
{
	// Here every scan is inserted (10 Hz, 5 cm apart), so a slow person's
	// cells are hit by three insertions more often than in the builder
	// (every 0.1 m). Measured: 751 trail stamps (5388 without).
	const auto confirm = mapAtTruth(-1, 3);
	const auto off = mapAtTruth(-1);
	EXPECT_LT(confirm.field, off.field / 4);
}
