/* Localization on a saved map, global re-localization and continued
 * mapping (CMetricMapBuilderGBARAM::loadMap), on the simulated corridor
 * loop: the first lap is mapped, the second is localized (or mapped on)
 * against that map, and the ground truth says how well. */
#include <gtest/gtest.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/math/wrap2pi.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>

#include <SimRun.h>
#include <SimWorld.h>

#include <cmath>
#include <iostream>
#include <map>
#include <random>

namespace
{
using mrpt_gbaram::CMetricMapBuilderGBARAM;
using mrpt_gbaram::TGBARAMParams;

/** The first lap mapped (fixed seeds); the scans of both laps. */
struct MappedLap
{
	gbaram_test::SimLaps sim;
	std::size_t half = 0;  //!< first scan of the second lap
	std::unique_ptr<CMetricMapBuilderGBARAM> mapper;
	mrpt::maps::CSimpleMap keyframes;
};

const MappedLap& mappedLap()
{
	static const MappedLap m = [] {
		MappedLap r;
		r.sim = gbaram_test::simulateLaps(2);
		r.half = r.sim.scans.size() / 2;
		r.mapper = gbaram_test::builderAtStart(r.sim.gt, gbaram_test::savedMapParams());
		for (std::size_t i = 0; i < r.half; i++) r.mapper->processScan(*r.sim.scans[i]);
		r.mapper->getCurrentlyBuiltMap(r.keyframes);
		return r;
	}();
	return m;
}

std::unique_ptr<CMetricMapBuilderGBARAM> onSavedMap(const MappedLap& m, bool continueMapping)
{
	auto b = std::make_unique<CMetricMapBuilderGBARAM>(TGBARAMParams());
	b->loadMap(
		m.mapper->grid(), m.keyframes, m.mapper->places().topology(), m.mapper->trajectory(),
		m.mapper->scanPlaces(), continueMapping);
	return b;
}

/** Ground truth by time stamp. */
std::map<double, mrpt::math::TPose2D> truthByTime(const mrpt_gbaram::Trajectory& gt)
{
	std::map<double, mrpt::math::TPose2D> r;
	for (const auto& e : gt) r[e.t] = e.pose;
	return r;
}

struct PoseError
{
	double d = 0, a = 0;
};

PoseError errorOf(const mrpt::math::TPose2D& p, const mrpt::math::TPose2D& truth)
{
	return {
		std::hypot(p.x - truth.x, p.y - truth.y),
		std::abs(mrpt::math::wrapToPi(p.phi - truth.phi))};
}

/** A hash of the grid's cells: the map must not change. */
std::size_t gridHash(const mrpt::maps::COccupancyGridMap2D& g)
{
	std::size_t h = g.getSizeX() * 131 + g.getSizeY();
	for (unsigned y = 0; y < g.getSizeY(); y++)
		for (unsigned x = 0; x < g.getSizeX(); x++)
			h = h * 1000003u ^ static_cast<std::size_t>(g.getCell(x, y) * 1000);
	return h;
}

}  // namespace

TEST(LocalizeSim, SecondLapOnTheFirstLapsMapIsPosedAndAccurate)
{
	const auto& m = mappedLap();
	auto b = onSavedMap(m, false);
	ASSERT_TRUE(b->localizationOnly());
	ASSERT_FALSE(b->isLocalized());
	const std::size_t hash = gridHash(b->grid());
	const std::size_t places = b->places().topology().numPlaces();
	const std::size_t kfs = b->keyframes().size();
	for (std::size_t i = m.half; i < m.sim.scans.size(); i++) b->processScan(*m.sim.scans[i]);

	const std::size_t n = m.sim.scans.size() - m.half;
	EXPECT_GE(b->trajectory().size(), static_cast<std::size_t>(std::ceil(0.98 * n)));
	EXPECT_EQ(b->scanPlaces().size(), b->trajectory().size());
	const auto truth = truthByTime(m.sim.gt);
	double sum = 0, worst = 0, worstA = 0;
	for (const auto& e : b->trajectory())
	{
		const auto err = errorOf(e.pose, truth.at(e.t));
		sum += err.d;
		worst = std::max(worst, err.d);
		worstA = std::max(worstA, err.a);
	}
	const double mean = sum / static_cast<double>(b->trajectory().size());
	// The map itself drifted while it was made (no loop closure): the
	// localization is compared with the map's own error on the first lap.
	double mapSum = 0;
	const auto& mapTraj = m.mapper->trajectory();
	for (const auto& e : mapTraj) mapSum += errorOf(e.pose, truth.at(e.t)).d;
	const double mapMean = mapSum / static_cast<double>(mapTraj.size());
	EXPECT_LT(mean, mapMean + 0.1) << "map " << mapMean << ", worst " << worst;
	EXPECT_LT(worst, 0.5);
	EXPECT_LT(worstA, mrpt::DEG2RAD(5.0));
	// The map is frozen: same grid, keyframes and places.
	EXPECT_EQ(gridHash(b->grid()), hash);
	EXPECT_EQ(b->places().topology().numPlaces(), places);
	EXPECT_EQ(b->keyframes().size(), kfs);
	EXPECT_EQ(b->localizationStatus().lost_episodes, 0u);
	// Places are recognized (not -1) on most scans.
	std::size_t withPlace = 0;
	for (const long p : b->scanPlaces()) withPlace += p >= 0 ? 1 : 0;
	EXPECT_GT(withPlace, b->scanPlaces().size() / 2);
}

TEST(LocalizeSim, KidnappedColdStartsAreFixedOrWaitNeverWrong)
{
	const auto& m = mappedLap();
	const auto truth = truthByTime(m.sim.gt);
	std::mt19937 rng(7);
	const std::size_t n = m.sim.scans.size() - m.half;
	std::uniform_int_distribution<std::size_t> pick(0, n - 60);
	const int starts = 12;
	int fixed = 0, wrong = 0;
	for (int k = 0; k < starts; k++)
	{
		const std::size_t s = m.half + pick(rng);
		auto b = onSavedMap(m, false);
		// 5 s of data at 10 Hz.
		for (std::size_t i = s; i < s + 50 && b->trajectory().empty(); i++)
			b->processScan(*m.sim.scans[i]);
		if (b->trajectory().empty()) continue;
		fixed++;
		const auto& e = b->trajectory().front();
		const auto err = errorOf(e.pose, truth.at(e.t));
		if (err.d > 0.5 || err.a > mrpt::DEG2RAD(5.0)) wrong++;
		std::cout << "start " << s << ": fixed after " << (e.t - m.sim.gt[s].t) << " s, off "
				  << err.d << " m, " << mrpt::RAD2DEG(err.a) << " deg\n";
		EXPECT_EQ(b->localizationStatus().relocalizations, 1u);
	}
	EXPECT_EQ(wrong, 0);
	EXPECT_GE(fixed, starts * 3 / 4);
}

/** Cold starts on the first lap's map, the robot driving the loop the
 * other way (clockwise; the map was made counter-clockwise): 5 s pieces at
 * `starts` places of the second lap, reversed. Returns fixed, wrong. */
std::pair<int, int> reversedColdStarts(unsigned wholeMapPoses, int starts)
{
	const auto& m = mappedLap();
	mrpt_gbaram::Trajectory back;
	for (std::size_t i = m.sim.gt.size(); i-- > m.half;)
	{
		auto p = m.sim.gt[i].pose;
		p.phi = mrpt::math::wrapToPi(p.phi + M_PI);
		back.push_back({100.0 + 0.1 * static_cast<double>(back.size()), p});
	}
	gbaram_test::ScanSimOptions so;
	so.beams = 361;
	so.rangeNoiseStd = 0.015;
	so.seed = 3;
	const auto scans = gbaram_test::simulateScans(gbaram_test::makeCorridorLoopWorld(), back, so);
	int fixed = 0, wrong = 0;
	for (int k = 0; k < starts; k++)
	{
		const std::size_t s = static_cast<std::size_t>(k) * (back.size() - 50) / starts;
		auto b = onSavedMap(m, false);
		auto o = b->localizationOptions();
		o.whole_map_poses = wholeMapPoses;
		b->setLocalizationOptions(o);
		for (std::size_t i = s; i < s + 50 && b->trajectory().empty(); i++)
			b->processScan(*scans[i]);
		if (b->trajectory().empty()) continue;
		fixed++;
		const auto& e = b->trajectory().front();
		const auto err = errorOf(
			e.pose, back[s + static_cast<std::size_t>(std::lround((e.t - back[s].t) / 0.1))].pose);
		if (err.d > 0.5 || err.a > mrpt::DEG2RAD(5.0)) wrong++;
	}
	return {fixed, wrong};
}

TEST(LocalizeSim, RobotDrivingTheLoopTheOtherWayIsFoundByTheWholeMapSearch)
{
	// The places' laser signatures are in the robot's frame: a robot that
	// drives the loop the other way than when it was mapped looks like no
	// place. The whole-map search (every heading) finds it within 5 s.
	const int starts = 8;
	const auto [fixed, wrong] = reversedColdStarts(4, starts);
	const auto [fixedOff, wrongOff] = reversedColdStarts(0, starts);
	std::cout << "reversed cold starts fixed within 5 s: " << fixed << " of " << starts << " ("
			  << wrong << " wrong); without the whole-map search " << fixedOff << " (" << wrongOff
			  << " wrong)\n";
	EXPECT_EQ(wrong, 0);
	EXPECT_GE(fixed, starts * 3 / 4);
	EXPECT_GT(fixed, fixedOff);	 // what the whole-map search adds
	EXPECT_EQ(wrongOff, 0);
}

/** A w x h room (walls 0.2 m thick, corner at the origin) with square
 * boxes of 0.6 m at `boxes` (their centres): free inside, unknown outside. */
mrpt::maps::COccupancyGridMap2D room(
	const std::vector<mrpt::math::TPoint2D>& boxes, float w = 8, float h = 4)
{
	mrpt::maps::COccupancyGridMap2D world(-1.0f, w + 1, -1.0f, h + 1, 0.05f);
	for (unsigned y = 0; y < world.getSizeY(); y++)
		for (unsigned x = 0; x < world.getSizeX(); x++)
		{
			const double wx = world.idx2x(x), wy = world.idx2y(y);
			const bool inRoom = wx > 0 && wx < w && wy > 0 && wy < h;
			const bool wall = !inRoom && wx > -0.2 && wx < w + 0.2 && wy > -0.2 && wy < h + 0.2;
			bool inBox = false;
			for (const auto& c : boxes)
				inBox = inBox || (std::abs(wx - c.x) < 0.3 && std::abs(wy - c.y) < 0.3);
			world.setCell(x, y, inRoom && !inBox ? 1.0f : (wall || inBox ? 0.0f : 0.5f));
		}
	return world;
}

/** Cold start in `world` (also the map, with a path through it) on a
 * robot standing still at `pose`: 40 scans 0.1 s apart. */
std::unique_ptr<CMetricMapBuilderGBARAM> standingStill(
	const mrpt::maps::COccupancyGridMap2D& world, const mrpt::math::TPose2D& pose,
	double decisiveMargin)
{
	mrpt_gbaram::Trajectory gt;
	for (int k = 0; k < 40; k++) gt.push_back({0.1 * k, pose});
	gbaram_test::ScanSimOptions so;
	so.beams = 361;
	const auto scans = gbaram_test::simulateScans(world, gt, so);
	mrpt_gbaram::Trajectory path;
	for (int k = 0; k < 7; k++) path.push_back({0.0, {1.0 + k, 2.0, 0.0}});
	auto b = std::make_unique<CMetricMapBuilderGBARAM>();
	b->loadMap(world, mrpt::maps::CSimpleMap(), mrpt_gbaram::TopologicalMap(), path, {}, false);
	auto o = b->localizationOptions();
	o.decisive_margin = decisiveMargin;
	b->setLocalizationOptions(o);
	for (const auto& s : scans)
		if (b->trajectory().empty()) b->processScan(*s);
	return b;
}

TEST(LocalizeSim, RobotStandingStillIsFixedWhenOnePoseIsFarAhead)
{
	// The fix test asks for travel (fix_distance, fix_turn) so that alike
	// corridors fall apart; a robot that stands still never travels. When
	// one hypothesis leads every other by decisive_margin, it is declared
	// anyway, and it is the right pose; without that rule nothing is.
	const auto world = room({{1.5, 0.8}, {5.2, 3.1}, {6.6, 1.2}, {2.4, 3.4}, {7.3, 3.3}});
	for (const mrpt::math::TPose2D pose :
		 {mrpt::math::TPose2D(3.0, 2.0, 0.3), mrpt::math::TPose2D(6.0, 2.2, -2.0),
		  mrpt::math::TPose2D(2.2, 2.8, 1.6)})
	{
		const auto still = standingStill(world, pose, 0.25);
		ASSERT_FALSE(still->trajectory().empty()) << "at " << pose.asString();
		const auto err = errorOf(still->trajectory().front().pose, pose);
		EXPECT_LT(err.d, 0.1) << "at " << pose.asString();
		EXPECT_LT(err.a, mrpt::DEG2RAD(2.0)) << "at " << pose.asString();
		EXPECT_TRUE(standingStill(world, pose, 0)->trajectory().empty())
			<< "at " << pose.asString() << ": fixed without travel or the rule";
	}
}

TEST(LocalizeSim, AfterALostTrackAStandingRobotWaitsForTravel)
{
	// Localized at a given pose, then 15 scans of another building (a
	// 16 m x 12 m hall) lose the track; back in the room, standing still
	// where a cold start is fixed at once (the test above), the search
	// after a lost track asks for travel and declares nothing.
	const auto world = room({{1.5, 0.8}, {5.2, 3.1}, {6.6, 1.2}, {2.4, 3.4}, {7.3, 3.3}});
	const auto hall = room({}, 16, 12);
	const mrpt::math::TPose2D pose(3.0, 2.0, 0.3);
	gbaram_test::ScanSimOptions so;
	so.beams = 361;
	auto scansAt = [&](const mrpt::maps::COccupancyGridMap2D& w, double t0, int n) {
		mrpt_gbaram::Trajectory gt;
		for (int k = 0; k < n; k++) gt.push_back({t0 + 0.1 * k, pose});
		return gbaram_test::simulateScans(w, gt, so);
	};
	mrpt_gbaram::Trajectory path;
	for (int k = 0; k < 7; k++) path.push_back({0.0, {1.0 + k, 2.0, 0.0}});
	CMetricMapBuilderGBARAM b;
	b.loadMap(world, mrpt::maps::CSimpleMap(), mrpt_gbaram::TopologicalMap(), path, {}, false);
	b.relocalize(pose);
	for (const auto& s : scansAt(world, 0.0, 5)) b.processScan(*s);
	ASSERT_TRUE(b.isLocalized());
	for (const auto& s : scansAt(hall, 0.5, 15)) b.processScan(*s);
	ASSERT_EQ(b.localizationStatus().lost_episodes, 1u);
	ASSERT_FALSE(b.isLocalized());
	const std::size_t posed = b.trajectory().size();
	for (const auto& s : scansAt(world, 2.0, 40)) b.processScan(*s);
	EXPECT_FALSE(b.isLocalized());
	EXPECT_EQ(b.trajectory().size(), posed);
	EXPECT_EQ(b.localizationStatus().relocalizations, 0u);
}

TEST(LocalizeSim, RobotStandingStillInASymmetricRoomWaits)
{
	// Without boxes a pose and its twin turned 180 deg about the room's
	// centre see the same scan: no hypothesis leads, nothing is declared.
	const auto still = standingStill(room({}), {3.0, 1.4, 0.3}, 0.25);
	EXPECT_TRUE(still->trajectory().empty())
		<< "fixed at " << still->trajectory().front().pose.asString();
}

TEST(LocalizeSim, SymmetricRoomWaitsRatherThanGuesses)
{
	// An empty 8 m x 4 m room: a pose and the same pose turned by 180 deg
	// about the room's centre see the same scan.
	mrpt::maps::COccupancyGridMap2D world(-1.0f, 9.0f, -1.0f, 5.0f, 0.05f);
	for (unsigned y = 0; y < world.getSizeY(); y++)
		for (unsigned x = 0; x < world.getSizeX(); x++)
		{
			const double wx = world.idx2x(x), wy = world.idx2y(y);
			const bool inside = wx > 0 && wx < 8 && wy > 0 && wy < 4;
			const bool wall = !inside && wx > -0.2 && wx < 8.2 && wy > -0.2 && wy < 4.2;
			world.setCell(x, y, inside ? 1.0f : (wall ? 0.0f : 0.5f));
		}
	mrpt_gbaram::Trajectory gt;
	for (int k = 0; k < 60; k++) gt.push_back({0.1 * k, {2.0 + 0.04 * k, 1.4, 0.0}});
	gbaram_test::ScanSimOptions so;
	so.beams = 361;
	const auto scans = gbaram_test::simulateScans(world, gt, so);
	// The map: the room and a trajectory through it (no places).
	mrpt_gbaram::Trajectory path;
	for (int k = 0; k < 7; k++) path.push_back({0.0, {1.0 + k, 2.0, 0.0}});
	CMetricMapBuilderGBARAM b;
	b.loadMap(world, mrpt::maps::CSimpleMap(), mrpt_gbaram::TopologicalMap(), path, {}, false);
	for (const auto& s : scans) b.processScan(*s);
	EXPECT_TRUE(b.trajectory().empty()) << "fixed at " << b.trajectory().front().pose.asString();
	EXPECT_FALSE(b.isLocalized());
	EXPECT_GE(b.globalLocalizer().searches(), 1u);
}

TEST(LocalizeSim, ContinuedMappingKeepsPlaceIdsAndOneTimeOrderedTrajectory)
{
	const auto& m = mappedLap();
	auto b = onSavedMap(m, true);
	ASSERT_FALSE(b->localizationOnly());
	const std::size_t oldPlaces = m.mapper->places().topology().numPlaces();
	const std::size_t oldPoses = m.mapper->trajectory().size();
	ASSERT_GT(oldPlaces, 3u);
	const std::size_t end = std::min(m.sim.scans.size(), m.half + 700);
	for (std::size_t i = m.half; i < end; i++) b->processScan(*m.sim.scans[i]);
	ASSERT_TRUE(b->isLocalized());

	const auto& traj = b->trajectory();
	ASSERT_GT(traj.size(), oldPoses + (end - m.half) * 9 / 10);
	for (std::size_t i = 0; i < oldPoses; i++) EXPECT_EQ(traj[i].t, m.mapper->trajectory()[i].t);
	for (std::size_t i = 1; i < traj.size(); i++) ASSERT_LE(traj[i - 1].t, traj[i].t) << i;
	// The same places again: the revisit mostly wins old places, and makes
	// few new ones.
	std::size_t old = 0, fed = 0;
	for (std::size_t i = oldPoses; i < b->scanPlaces().size(); i++)
	{
		const long p = b->scanPlaces()[i];
		if (p < 0) continue;
		fed++;
		old += static_cast<std::size_t>(p) < oldPlaces ? 1 : 0;
	}
	EXPECT_GT(old, fed * 3 / 4);
	const auto& topo = b->places().topology();
	std::size_t placesOnLap1Stretch = 0;
	for (std::size_t j = 0; j < oldPlaces; j++)
		if (topo.place(j).first_seen <= traj[oldPoses - 1].t) placesOnLap1Stretch++;
	EXPECT_EQ(placesOnLap1Stretch, oldPlaces);
	EXPECT_LE(topo.numPlaces() - oldPlaces, oldPlaces / 2);
	// The continued map is in the first lap's frame.
	const auto truth = truthByTime(m.sim.gt);
	const auto err = errorOf(traj.back().pose, truth.at(traj.back().t));
	EXPECT_LT(err.d, 0.5);
}
