/* Localization on a saved map of a building that changed since: the first
 * lap of the simulated corridor loop is mapped, and the second lap is
 * driven after the boxes along the corridor walls were moved (another
 * clutter placement) and new ones put in. Where the saved map no longer
 * fits the scans, the track must stay on (the local submap of the last
 * scans takes it, [LOCALIZATION] map_support). At 200 boxes, as here, both
 * map_support 0.7 and the old 0.55 pass. At 400 the outcome depends on the
 * range noise: with this noise 0.7 keeps the lap posed (0.21 m) and 0.55
 * loses it twice (83% posed, 1.78 m mean, 8.2 m worst); with another, 0.7
 * lost it once (90% posed) and 0.55 stayed posed 0.88 m off. So 400 would
 * test the noise as much as the method. */
#include <gtest/gtest.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/math/wrap2pi.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>

#include <SimRun.h>
#include <SimWorld.h>

#include <cmath>
#include <iostream>
#include <map>

namespace
{
using mrpt_gbaram::CMetricMapBuilderGBARAM;

struct ChangedBuilding
{
	mrpt_gbaram::Trajectory gt;
	std::size_t half = 0;  //!< first pose of the second lap
	std::vector<mrpt::obs::CObservation2DRangeScan::Ptr> scans;	 //!< lap 1: before, lap 2: after
	std::unique_ptr<CMetricMapBuilderGBARAM> mapper;
	mrpt::maps::CSimpleMap keyframes;
};

const ChangedBuilding& changedBuilding()
{
	static const ChangedBuilding c = [] {
		ChangedBuilding r;
		gbaram_test::WorldOptions after;
		after.clutterSeed = 2;	// the boxes moved ...
		after.clutterCount = 200;  // ... and many more of them
		const auto before = gbaram_test::simulateLaps(2);
		const auto changed = gbaram_test::simulateLaps(2, after);
		r.gt = before.gt;
		r.half = r.gt.size() / 2;
		r.scans.assign(before.scans.begin(), before.scans.begin() + r.half);
		r.scans.insert(r.scans.end(), changed.scans.begin() + r.half, changed.scans.end());
		r.mapper = gbaram_test::builderAtStart(r.gt, gbaram_test::savedMapParams());
		for (std::size_t i = 0; i < r.half; i++) r.mapper->processScan(*r.scans[i]);
		r.mapper->getCurrentlyBuiltMap(r.keyframes);
		return r;
	}();
	return c;
}

struct Outcome
{
	double posed = 0;  //!< share of the second lap's scans with a pose
	double mean = 0, worst = 0;	 //!< position error of those [m]
	unsigned lost = 0;
};

Outcome localizeSecondLap(double mapSupport)
{
	const auto& c = changedBuilding();
	CMetricMapBuilderGBARAM b{mrpt_gbaram::TGBARAMParams()};
	b.setMinLoggingLevel(mrpt::system::LVL_ERROR);
	b.loadMap(
		c.mapper->grid(), c.keyframes, c.mapper->places().topology(), c.mapper->trajectory(),
		c.mapper->scanPlaces(), false);
	auto o = b.localizationOptions();
	o.map_support = mapSupport;
	b.setLocalizationOptions(o);
	b.relocalize(c.gt[c.half].pose);
	for (std::size_t i = c.half; i < c.scans.size(); i++) b.processScan(*c.scans[i]);
	std::map<double, mrpt::math::TPose2D> truth;
	for (const auto& e : c.gt) truth[e.t] = e.pose;
	Outcome r;
	for (const auto& e : b.trajectory())
	{
		const auto& g = truth.at(e.t);
		const double d = std::hypot(e.pose.x - g.x, e.pose.y - g.y);
		r.mean += d;
		r.worst = std::max(r.worst, d);
	}
	r.mean /= std::max<double>(1.0, static_cast<double>(b.trajectory().size()));
	r.posed = static_cast<double>(b.trajectory().size()) /
		static_cast<double>(c.scans.size() - c.half);
	r.lost = b.localizationStatus().lost_episodes;
	return r;
}
}  // namespace

TEST(LocalizeChanged, SecondLapAfterTheBoxesMovedStaysPosedAndOnTheMap)
{
	const auto& c = changedBuilding();
	// The map drifted while it was made (no loop closure): the localization
	// is compared with the map's own error on the first lap.
	std::map<double, mrpt::math::TPose2D> truth;
	for (const auto& e : c.gt) truth[e.t] = e.pose;
	double mapSum = 0;
	for (const auto& e : c.mapper->trajectory())
		mapSum += std::hypot(e.pose.x - truth.at(e.t).x, e.pose.y - truth.at(e.t).y);
	const double mapMean = mapSum / static_cast<double>(c.mapper->trajectory().size());

	const Outcome r = localizeSecondLap(mrpt_gbaram::TLocalizationOptions().map_support);
	std::cout << "posed " << r.posed << ", error mean " << r.mean << " m (map " << mapMean
			  << " m), worst " << r.worst << " m, lost episodes " << r.lost << "\n";
	EXPECT_GE(r.posed, 0.98);
	EXPECT_LT(r.mean, mapMean + 0.1);
	EXPECT_LT(r.worst, 2.0);
	EXPECT_EQ(r.lost, 0u);
}
