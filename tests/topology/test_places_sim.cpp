// The topological layer in the SLAM pipeline, on a corridor loop simulated
// in the test and driven three times (range noise, no odometry): issue #3's
// regression. Places learnt on lap 1 must be recognized on laps 2 and 3.
#include <SimRun.h>
#include <gtest/gtest.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>
#include <mrpt_gbaram/eval/TrajectoryError.h>

#include <cmath>
#include <sstream>

using namespace mrpt_gbaram;

namespace
{
struct LapsRun
{
	std::size_t lap1 = 0, later = 0;  //!< places created on lap 1, on laps 2-3
	std::size_t judged = 0, within = 0;	 //!< later scans won by a lap-1 place; within 1.5 m
	TopologicalMap topo;
};

LapsRun runThreeLaps()
{
	const auto sim = gbaram_test::simulateLaps(3);
	const auto& gt = sim.gt;
	const auto& scans = sim.scans;
	const auto builder = gbaram_test::builderAtStart(gt);
	CMetricMapBuilderGBARAM& b = *builder;
	const std::size_t lap = gt.size() / 3;
	LapsRun r;
	for (std::size_t i = 0; i < scans.size(); i++)
	{
		b.processScan(*scans[i]);
		if (i + 1 == lap) r.lap1 = b.places().aram().size();
	}
	r.later = b.places().aram().size() - r.lap1;
	r.topo = b.places().topology();

	// Place positions compared with the truth after the best SE(2)
	// alignment of the estimated trajectory.
	const auto ate = absoluteTrajectoryError(b.trajectory(), gt);
	const double c = std::cos(ate.alignment.phi), s = std::sin(ate.alignment.phi);
	for (std::size_t i = lap; i < scans.size(); i++)
	{
		const long pl = b.scanPlaces()[i];
		if (pl < 0 || static_cast<std::size_t>(pl) >= r.lap1) continue;	 // lap-1 places only
		const auto& P = r.topo.place(static_cast<std::size_t>(pl));
		const double px = ate.alignment.x + c * P.x - s * P.y;
		const double py = ate.alignment.y + s * P.x + c * P.y;
		r.judged++;
		if (std::hypot(px - gt[i].pose.x, py - gt[i].pose.y) < 1.5) r.within++;
	}
	return r;
}

const LapsRun& laps()
{
	static const LapsRun r = runThreeLaps();
	return r;
}
}  // namespace

TEST(PlacesSim, LaterLapsAddFewPlaces)
{
	const auto& r = laps();
	std::cout << "[ places   ] lap 1: " << r.lap1 << " places, laps 2-3: " << r.later
			  << " more (ratio " << double(r.later) / r.lap1 << ")\n";
	ASSERT_GT(r.lap1, 20u) << "a 70 m loop should give tens of places";
	EXPECT_LE(double(r.later), 0.6 * double(r.lap1));
}

TEST(PlacesSim, OldPlacesWinWhereTheyAre)
{
	const auto& r = laps();
	ASSERT_GT(r.judged, 1000u) << "later laps should be won by lap-1 places";
	const double precision = double(r.within) / double(r.judged);
	std::cout << "[ places   ] precision within 1.5 m: " << precision << " (" << r.judged
			  << " scans)\n";
	EXPECT_GE(precision, 0.95);
}

TEST(PlacesSim, TopologyIsConnectedAndRoundTrips)
{
	const auto& r = laps();
	const auto& t = r.topo;
	ASSERT_GT(t.numPlaces(), 1u);
	EXPECT_GE(t.numEdges(), t.numPlaces() - 1);
	// Every place is reachable from place 0 (one robot, one connected path).
	for (std::size_t j = 1; j < t.numPlaces(); j += 7)
		EXPECT_TRUE(t.shortestPath(0, j).found) << "place " << j;
	std::ostringstream a, b;
	t.writeGraphML(a);
	std::istringstream in(a.str());
	TopologicalMap::readGraphML(in).writeGraphML(b);
	EXPECT_EQ(a.str(), b.str());
}
