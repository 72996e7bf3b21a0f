/* Tracking beyond a saved map's edge (MapTrack, LocalSubmap): the map holds
 * only the first part of the simulated corridor loop; the second lap starts
 * in the mapped part, drives through the rest of the loop, which the map
 * never saw, and comes back into the mapped part. */
#include <gtest/gtest.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/math/wrap2pi.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>

#include <PartMap.h>
#include <SimRun.h>
#include <SimWorld.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>

namespace
{
using mrpt_gbaram::CMetricMapBuilderGBARAM;
using mrpt_gbaram::TGBARAMParams;
using mrpt_gbaram::TLocalizationOptions;

using gbaram_test::partMap;
using gbaram_test::PartMap;

/** Distance from p to the mapped part of the first lap (ground truth). */
double distanceToMapped(const PartMap& m, const mrpt::math::TPose2D& p)
{
	double d = 1e9;
	for (std::size_t i = 0; i < m.mapped; i++)
		d = std::min(d, std::hypot(p.x - m.sim.gt[i].pose.x, p.y - m.sim.gt[i].pose.y));
	return d;
}

struct LapRun
{
	std::size_t scans = 0, posed = 0, offTruth = 0, offmapScans = 0, lost = 0, fixes = 0;
	double worstOff = 0, worstOn = 0, worstAngle = 0, sumOff = 0;
	bool localizedAtEnd = false;
};

/** Localizes the second lap on the part map, from a cold start (the global
 * search) unless `given`: then from the true first pose. */
LapRun localizeSecondLap(const TLocalizationOptions& o, bool given)
{
	const auto& m = partMap();
	CMetricMapBuilderGBARAM b{TGBARAMParams()};
	b.loadMap(
		m.mapper->grid(), m.keyframes, m.mapper->places().topology(), m.mapper->trajectory(),
		m.mapper->scanPlaces(), false);
	b.setLocalizationOptions(o);
	if (given) b.relocalize(m.sim.gt[m.lap].pose);
	for (std::size_t i = m.lap; i < 2 * m.lap; i++) b.processScan(*m.sim.scans[i]);
	std::map<double, mrpt::math::TPose2D> truth;
	for (const auto& e : m.sim.gt) truth[e.t] = e.pose;
	LapRun r;
	r.scans = m.lap;
	r.posed = b.trajectory().size();
	for (const auto& e : b.trajectory())
	{
		const auto& g = truth.at(e.t);
		const double d = std::hypot(e.pose.x - g.x, e.pose.y - g.y);
		r.worstAngle = std::max(r.worstAngle, std::abs(mrpt::math::wrapToPi(e.pose.phi - g.phi)));
		if (distanceToMapped(m, g) > 3.0)
		{
			r.offTruth++;
			r.sumOff += d;
			r.worstOff = std::max(r.worstOff, d);
		}
		else
			r.worstOn = std::max(r.worstOn, d);
	}
	const auto& st = b.localizationStatus();
	r.offmapScans = st.offmap_scans;
	r.lost = st.lost_episodes;
	r.fixes = st.relocalizations;
	r.localizedAtEnd = b.isLocalized();
	std::cout << "posed " << r.posed << " of " << r.scans << ", " << r.offTruth
			  << " far from the map (" << r.offmapScans << " tracked off it), worst error off "
			  << r.worstOff << " m, on " << r.worstOn << " m, " << r.lost << " lost, " << r.fixes
			  << " fixes\n";
	return r;
}

}  // namespace

TEST(LocalizeBeyondMap, ColdStartTracksThroughTheUnmappedPartAndBack)
{
	const auto r = localizeSecondLap(TLocalizationOptions(), false);
	// Most of the lap is where the map never was.
	ASSERT_GT(r.offTruth, r.scans / 3);
	EXPECT_GE(r.posed, static_cast<std::size_t>(std::ceil(0.98 * static_cast<double>(r.scans))));
	EXPECT_GE(r.offmapScans, r.offTruth / 2);
	EXPECT_EQ(r.lost, 0u);
	EXPECT_EQ(r.fixes, 1u);
	EXPECT_TRUE(r.localizedAtEnd);
	// Off the map the track is dead reckoning by scan matching on the local
	// submap: it drifts, but not far; back on the map it is pulled in again.
	EXPECT_LT(r.sumOff / static_cast<double>(std::max<std::size_t>(1, r.offTruth)), 0.4);
	EXPECT_LT(r.worstOff, 0.6);
	EXPECT_LT(r.worstOn, 0.4);
	EXPECT_LT(r.worstAngle, mrpt::DEG2RAD(5.0));
}

TEST(LocalizeBeyondMap, WithoutTheLocalSubmapTheTrackIsLostOffTheMap)
{
	// The scenario is a real test: tracking on the saved map alone loses the
	// robot where the map ends and poses far fewer scans.
	TLocalizationOptions o;
	o.offmap_tracking = false;
	const auto r = localizeSecondLap(o, true);
	EXPECT_GE(r.lost, 1u);
	EXPECT_LT(r.posed, static_cast<std::size_t>(0.9 * static_cast<double>(r.scans)));
	EXPECT_EQ(r.offmapScans, 0u);
}

TEST(LocalizeBeyondMap, ALostTrackIsNotReFixedWhereTheRobotCannotHaveGone)
{
	// With the whole-map search at the cold start the first fix is 2.5 cm
	// from the one without, and the track is lost where it comes back onto
	// the map. The corners of the loop look alike: the re-fix took the
	// mirror-image corner, 16 m from where the track was lost 2.2 s before
	// (docs/ACCURACY.md, "The whole map at every heading"). Far from there
	// a re-fix needs decisive_margin of lead: the robot waits instead.
	TLocalizationOptions o;
	o.whole_map_poses = 4;
	const auto gated = localizeSecondLap(o, false);
	o.refix_radius = 0;	 // off
	const auto open = localizeSecondLap(o, false);
	ASSERT_GE(open.lost, 1u) << "the scenario no longer loses the track";
	EXPECT_GT(open.worstOn, 5.0) << "the scenario no longer re-fixes far off";
	EXPECT_GE(gated.lost, 1u);
	EXPECT_LT(gated.worstOn, 0.4);
	// Off the map this run is dead reckoning on the local submap through the
	// lost episode (measured 0.577 m with cv_velocity_median_steps = 1,
	// 0.608 m with the default 5); ColdStartTracksThroughTheUnmappedPartAndBack
	// bounds that drift at 0.6 m without a lost episode.
	EXPECT_LT(gated.worstOff, 0.7);
	EXPECT_LT(gated.worstAngle, mrpt::DEG2RAD(5.0));
}
