// The robust score (issue #10): beams that end where the map has repeatedly
// seen free space are left out of the match ([MATCHER] dynamic_min_free),
// and a cell stamps the match field only once several insertions have hit
// it ([GRID] field_confirm_hits).
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt_gbaram/metric/GridMapper.h>
#include <mrpt_gbaram/metric/ScanBeams.h>
#include <mrpt_gbaram/metric/ScanMatcher.h>
#include "metric/DynamicBeams.h"
#include "metric/MatchField.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

using mrpt::math::TPose2D;
using namespace mrpt_gbaram;

namespace
{
/** Beams with the given robot-frame endpoints (sensor at the origin). */
ScanBeams beamsAt(const std::vector<std::pair<float, float>>& pts)
{
	ScanBeams b;
	for (const auto& [x, y] : pts)
	{
		b.x.push_back(x);
		b.y.push_back(y);
		b.range.push_back(std::hypot(x, y));
		b.angle.push_back(std::atan2(y, x));
	}
	return b;
}

/** A 4 m x 4 m grid: free (p_free 0.95) for x < 1, a wall at x in [1, 1.05),
 * unknown beyond. */
mrpt::maps::COccupancyGridMap2D roomGrid()
{
	mrpt::maps::COccupancyGridMap2D g(-2.0f, 2.0f, -2.0f, 2.0f, 0.05f);
	for (unsigned y = 0; y < g.getSizeY(); y++)
		for (unsigned x = 0; x < g.getSizeX(); x++)
		{
			const double wx = g.idx2x(x);
			if (wx < 1.0)
				g.setCell(x, y, 0.95f);
			else if (wx < 1.05)
				g.setCell(x, y, 0.05f);
		}
	return g;
}

/** A 361-beam scan over 180 deg facing +x, every beam at range r(angle). */
template <class F>
mrpt::obs::CObservation2DRangeScan scanOf(F r)
{
	mrpt::obs::CObservation2DRangeScan s;
	s.aperture = static_cast<float>(M_PI);
	s.maxRange = 10.0f;
	s.resizeScan(361);
	for (std::size_t i = 0; i < 361; i++)
	{
		s.setScanRange(i, static_cast<float>(r(s.getScanAngle(i))));
		s.setScanRangeValidity(i, true);
	}
	return s;
}

/** Range to the wall x = 2 (beams beyond +-60 deg: 2 m). */
double wallRange(double a)
{
	return std::abs(a) < M_PI / 3 ? 2.0 / std::cos(a) : 2.0;
}
}  // namespace

TEST(DynamicBeams, FlagsOnlyEndpointsDeepInFreeSpace)
{
	const auto g = roomGrid();
	// 0: in open free space; 1: on the wall; 2: 0.1 m in front of the wall
	// (a small pose error); 3: in unknown space; 4: off the grid.
	const ScanBeams b = beamsAt({{0.0f, 0.0f}, {1.02f, 0.5f}, {0.92f, 0.0f}, {1.5f, 0.0f}, {9, 9}});
	std::vector<uint8_t> flags;
	const std::size_t n = flagDynamicBeams(g, b, TPose2D(0, 0, 0), 0.9, 3, flags);
	ASSERT_EQ(flags.size(), 5u);
	EXPECT_EQ(n, 1u);
	EXPECT_EQ(flags[0], 1);
	EXPECT_EQ(flags[1], 0);
	EXPECT_EQ(flags[2], 0) << "within the margin of the wall";
	EXPECT_EQ(flags[3], 0);
	EXPECT_EQ(flags[4], 0);
	// Without a margin the beam in front of the wall is taken as moving.
	flagDynamicBeams(g, b, TPose2D(0, 0, 0), 0.9, 0, flags);
	EXPECT_EQ(flags[2], 1);
	// A stricter free probability than the grid holds flags nothing.
	EXPECT_EQ(flagDynamicBeams(g, b, TPose2D(0, 0, 0), 0.99, 0, flags), 0u);
	// The pose moves the endpoints: shifted by +1 m, beam 0 lands on the wall.
	flagDynamicBeams(g, b, TPose2D(1.02, 0, 0), 0.9, 0, flags);
	EXPECT_EQ(flags[0], 0);
	const ScanBeams kept = keepUnflagged(b, flags);
	EXPECT_EQ(
		kept.size(),
		b.size() - static_cast<std::size_t>(std::count(flags.begin(), flags.end(), uint8_t(1))));
}

TEST(DynamicBeams, MatcherLeavesAPersonOut)
{
	// A map of a room (walls at x = 2 and y = +-2, inserted 5 times: the
	// inside is seen free), then a scan with a "person" 1 m ahead of the
	// robot: its beams end in space the map holds free.
	TGridOptions go;
	GridMapper m(go);
	auto room = [](double a) {
		const double c = std::cos(a), s = std::sin(a);
		double r = 10;
		if (c > 1e-6) r = std::min(r, 2.0 / c);
		if (std::abs(s) > 1e-6) r = std::min(r, 2.0 / std::abs(s));
		return r;
	};
	const auto roomScan = scanOf(room);
	const ScanBeams rb = makeScanBeams(roomScan);
	for (int k = 0; k < 5; k++) m.insert(roomScan, rb, TPose2D(0, 0, 0));
	const auto withPerson = scanOf([&](double a) { return std::abs(a) < 0.1 ? 1.0 : room(a); });
	const ScanBeams pb = makeScanBeams(withPerson);
	TMatcherOptions mo;
	TSSGAOptions ga;
	std::mt19937_64 rng(1);
	mo.dynamic_min_free = 0;
	const MatchResult off = ScanMatcher(ga, mo).match(m, pb, TPose2D(0, 0, 0), rng);
	EXPECT_EQ(off.dynamic_beams, 0u);
	mo.dynamic_min_free = 0.9;
	const MatchResult on = ScanMatcher(ga, mo).match(m, pb, TPose2D(0, 0, 0), rng);
	// The person covers +-0.1 rad: about 23 of the 361 beams.
	EXPECT_GE(on.dynamic_beams, 15u);
	EXPECT_LE(on.dynamic_beams, 25u);
	// Scored on the static beams only, the match fits better.
	EXPECT_GT(on.score, off.score);
	EXPECT_LT(std::hypot(on.pose.x, on.pose.y), 0.05);
}

TEST(FieldConfirmHits, ACellStampsOnlyAfterEnoughInsertions)
{
	TGridOptions o;
	o.field_confirm_hits = 3;
	GridMapper m(o);
	const auto wall = scanOf(wallRange);
	const ScanBeams wb = makeScanBeams(wall);
	m.insert(wall, wb, TPose2D(0, 0, 0));  // the first insertion stamps at once
	// The field's highest value within a cell of (x, y).
	auto fieldAt = [&](double x, double y) {
		float v = 0;
		for (int dy = -1; dy <= 1; dy++)
			for (int dx = -1; dx <= 1; dx++)
				v = std::max(v, m.field().at(m.grid().x2idx(x) + dx, m.grid().y2idx(y) + dy));
		return v;
	};
	EXPECT_GT(fieldAt(2.0, 0.0), 0.9f);
	// Something new 1 m ahead (a post, or a person who stopped there).
	const auto post = scanOf([&](double a) { return std::abs(a) < 0.05 ? 1.0 : wallRange(a); });
	const ScanBeams pb = makeScanBeams(post);
	m.insert(post, pb, TPose2D(0, 0, 0));
	EXPECT_LT(fieldAt(1.0, 0.0), 0.1f) << "hit by one insertion";
	m.insert(post, pb, TPose2D(0, 0, 0));
	EXPECT_LT(fieldAt(1.0, 0.0), 0.1f) << "hit by two insertions";
	m.insert(post, pb, TPose2D(0, 0, 0));
	EXPECT_GT(fieldAt(1.0, 0.0), 0.5f) << "hit by three insertions";
	// With the default (1) the post stamps at once.
	GridMapper d{TGridOptions()};
	d.insert(wall, wb, TPose2D(0, 0, 0));
	d.insert(post, pb, TPose2D(0, 0, 0));
	EXPECT_GT(d.field().at(d.grid().x2idx(0.99), d.grid().y2idx(0.0)), 0.5f);
}

TEST(RobustScoreOptions, AreValidatedNamingTheKey)
{
	const std::vector<std::pair<std::string, std::string>> bad = {
		{"[MATCHER]\ndynamic_min_free = 0.5\n", "dynamic_min_free"},
		{"[MATCHER]\ndynamic_min_free = 1\n", "dynamic_min_free"},
		{"[MATCHER]\ndynamic_min_free = -0.2\n", "dynamic_min_free"},
		{"[MATCHER]\ndynamic_min_free = nan\n", "dynamic_min_free"},
		{"[MATCHER]\ndynamic_margin = -0.1\n", "dynamic_margin"},
		{"[MATCHER]\ndynamic_margin = 5\n", "dynamic_margin"},
		{"[GRID]\nfield_confirm_hits = 0\n", "field_confirm_hits"},
		{"[GRID]\nfield_confirm_hits = 256\n", "field_confirm_hits"},
		{"[GRID]\nfield_confirm_hits = 1.5\n", "field_confirm_hits"}};
	for (const auto& [text, key] : bad)
	{
		mrpt::config::CConfigFileMemory f(text);
		try
		{
			if (text.find("[GRID]") != std::string::npos)
				TGridOptions().loadFromConfigFile(f, "GRID");
			else
				TMatcherOptions().loadFromConfigFile(f, "MATCHER");
			ADD_FAILURE() << "accepted: " << text;
		}
		catch (const std::exception& e)
		{
			const std::string what = e.what();
			EXPECT_NE(what.find(key), std::string::npos) << what;
			EXPECT_EQ(what.find('\n'), std::string::npos) << what;
		}
	}
	mrpt::config::CConfigFileMemory ok(
		"[MATCHER]\ndynamic_min_free = 0.9\ndynamic_margin = 0\n[GRID]\nfield_confirm_hits = 3\n");
	TMatcherOptions mo;
	mo.loadFromConfigFile(ok, "MATCHER");
	EXPECT_DOUBLE_EQ(mo.dynamic_min_free, 0.9);
	EXPECT_DOUBLE_EQ(mo.dynamic_margin, 0.0);
	TGridOptions go;
	go.loadFromConfigFile(ok, "GRID");
	EXPECT_EQ(go.field_confirm_hits, 3u);
}
