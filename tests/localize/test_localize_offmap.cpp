/* Global re-localization when the robot is where the map has not been: the
 * map holds only the first part of the simulated corridor loop, and cold
 * starts in the rest of the loop must wait (or fix right once the robot
 * enters the mapped part), never fix on a look-alike mapped corridor. */
#include <gtest/gtest.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/math/wrap2pi.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>

#include <PartMap.h>
#include <SimRun.h>
#include <SimWorld.h>

#include <cmath>
#include <iostream>
#include <map>

namespace
{
using mrpt_gbaram::CMetricMapBuilderGBARAM;
using mrpt_gbaram::TGBARAMParams;

using gbaram_test::partMap;
using gbaram_test::PartMap;

struct ColdStarts
{
	int fixed = 0, wrong = 0;
};

/** Cold starts on the second lap where the first lap was not mapped, each
 * given `scans` scans, with localization options `o`. */
ColdStarts coldStarts(const mrpt_gbaram::TLocalizationOptions& o, std::size_t scans)
{
	const auto& m = partMap();
	std::map<double, mrpt::math::TPose2D> truth;
	for (const auto& e : m.sim.gt) truth[e.t] = e.pose;
	ColdStarts out;
	const int starts = 6;
	// From just past the mapped part to well before the loop's end.
	const std::size_t lo = m.lap + m.mapped + m.lap / 20, hi = 2 * m.lap - m.lap / 5 - scans;
	for (int k = 0; k < starts; k++)
	{
		const std::size_t s = lo + (hi - lo) * static_cast<std::size_t>(k) / (starts - 1);
		CMetricMapBuilderGBARAM b{TGBARAMParams()};
		b.loadMap(
			m.mapper->grid(), m.keyframes, m.mapper->places().topology(), m.mapper->trajectory(),
			m.mapper->scanPlaces(), false);
		b.setLocalizationOptions(o);
		for (std::size_t i = s; i < s + scans && b.trajectory().empty(); i++)
			b.processScan(*m.sim.scans[i]);
		if (b.trajectory().empty()) continue;
		out.fixed++;
		const auto& e = b.trajectory().front();
		const auto& g = truth.at(e.t);
		const double d = std::hypot(e.pose.x - g.x, e.pose.y - g.y);
		const double a = std::abs(mrpt::math::wrapToPi(e.pose.phi - g.phi));
		std::cout << "start " << s << ": fixed after " << e.t - m.sim.gt[s].t << " s, off " << d
				  << " m, " << mrpt::RAD2DEG(a) << " deg\n";
		if (d > 0.5 || a > mrpt::DEG2RAD(5.0)) out.wrong++;
	}
	return out;
}

}  // namespace

TEST(LocalizeOffMap, ColdStartsOutsideTheMapNeverFixWrong)
{
	const auto r = coldStarts(mrpt_gbaram::TLocalizationOptions(), 80);
	EXPECT_EQ(r.wrong, 0) << r.fixed << " fixed";
}

TEST(LocalizeOffMap, WithoutTravelAndContradictionChecksTheSameStartsFixWrong)
{
	// The scenario is a real trap: with the fix test of before (streak and
	// margin only), some of the same cold starts fix on a wrong corridor.
	mrpt_gbaram::TLocalizationOptions o;
	o.fix_distance = 0;
	o.fix_turn = 0;
	o.max_contradiction = 1;
	o.drop_contradiction = 1;
	o.min_coverage = 0;
	o.rival_contradiction_gap = 1;
	o.rival_contradiction_ratio = 100;
	o.lost_contradiction = 1;
	const auto r = coldStarts(o, 80);
	EXPECT_GT(r.wrong, 0) << r.fixed << " fixed";
}
