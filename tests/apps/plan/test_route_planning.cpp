// Route planning on the hybrid map (issue #3): A* routes on the map the
// builder makes on the simulated corridor loop, compared with the
// ground-truth route along the loop, and gbaram-plan (PlanApp and the
// binary) end to end.
#include <ErrorOf.h>
#include <HybridMaps.h>
#include <Pixels.h>
#include <TempDir.h>
#include <gbaram_apps/io/HybridMap.h>
#include <gbaram_apps/plan/PlanApp.h>
#include <gtest/gtest.h>
#include <mrpt/img/CImage.h>
#include <mrpt_gbaram/eval/MapPicture.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

using namespace gbaram_apps;
using namespace mrpt_gbaram;
using gbaram_test::colorAt;
using gbaram_test::errorOf;
using gbaram_test::LoopRun;
using gbaram_test::loopRun;
using gbaram_test::readFile;
using gbaram_test::sameColor;
using gbaram_test::smallHybridMap;
using gbaram_test::TempDir;
namespace fs = std::filesystem;

namespace
{
// ---- ground truth along the loop

/** Cumulative arc length of gt at each pose. */
std::vector<double> arcLength(const Trajectory& gt)
{
	std::vector<double> s(gt.size(), 0.0);
	for (std::size_t i = 1; i < gt.size(); i++)
		s[i] = s[i - 1] +
			std::hypot(gt[i].pose.x - gt[i - 1].pose.x, gt[i].pose.y - gt[i - 1].pose.y);
	return s;
}

/** Arc length (on the first lap) of the ground-truth point nearest (x, y). */
double arcOfNearest(
	const Trajectory& gt, const std::vector<double>& s, double lap, double x, double y)
{
	double best = 1e300, at = 0;
	for (std::size_t i = 0; i < gt.size() && s[i] < lap; i++)
	{
		const double d = std::hypot(gt[i].pose.x - x, gt[i].pose.y - y);
		if (d < best)
		{
			best = d;
			at = s[i];
		}
	}
	return at;
}

mrpt::math::TPoint2D aligned(const mrpt::math::TPose2D& a, double x, double y)
{
	const double c = std::cos(a.phi), s = std::sin(a.phi);
	return {a.x + c * x - s * y, a.y + s * x + c * y};
}

/** The place whose aligned position is nearest the ground-truth point. */
std::size_t placeNearTruth(const LoopRun& r, double x, double y)
{
	const auto& t = r.map.topology;
	std::size_t best = 0;
	double bd = 1e300;
	for (std::size_t j = 0; j < t.numPlaces(); j++)
	{
		const auto p = aligned(r.alignment, t.place(j).x, t.place(j).y);
		const double d = std::hypot(p.x - x, p.y - y);
		if (d < bd)
		{
			bd = d;
			best = j;
		}
	}
	return best;
}

// ---- PlanApp driving

struct PlanRun
{
	std::unique_ptr<PlanApp> app;
	std::ostringstream out, err;
	bool initialized = false;
	int rc = -1;
};

std::unique_ptr<PlanRun> plan(const std::vector<std::string>& args)
{
	auto r = std::make_unique<PlanRun>();
	r->app = std::make_unique<PlanApp>(r->out, r->err);
	std::vector<const char*> argv{"gbaram-plan"};
	for (const auto& a : args) argv.push_back(a.c_str());
	r->initialized = r->app->initialize(static_cast<int>(argv.size()), argv.data());
	if (r->initialized) r->rc = r->app->run();
	return r;
}

std::string xy(double x, double y)
{
	std::ostringstream s;
	s << x << "," << y;
	return s.str();
}
}  // namespace

// ===================================================================== A*

TEST(HybridMapRoute, LengthMatchesTheGroundTruthRoute)
{
	const auto& run = loopRun();
	const auto& topo = run.map.topology;
	const auto s = arcLength(run.gt);
	// Pairs of ground-truth points on opposite sides of the loop.
	const std::vector<std::pair<mrpt::math::TPoint2D, mrpt::math::TPoint2D>> pairs = {
		{{12, 1}, {12, 15}}, {{20, 1}, {12, 15}}, {{1, 8}, {23, 8}}, {{3, 1}, {20, 15}}};
	for (const auto& [ga, gb] : pairs)
	{
		const std::size_t a = placeNearTruth(run, ga.x, ga.y);
		const std::size_t b = placeNearTruth(run, gb.x, gb.y);
		ASSERT_NE(a, b);
		const auto r = topo.shortestPath(a, b);
		ASSERT_TRUE(r.found) << r.message;
		ASSERT_GE(r.places.size(), 3u);
		EXPECT_EQ(r.places.front(), a);
		EXPECT_EQ(r.places.back(), b);
		double sum = 0;
		for (std::size_t k = 1; k < r.places.size(); k++)
		{
			const auto e = topo.edgeBetween(r.places[k - 1], r.places[k]);
			ASSERT_TRUE(e.has_value())
				<< "places " << r.places[k - 1] << " and " << r.places[k] << " are not linked";
			sum += e->length;
		}
		EXPECT_NEAR(r.length, sum, 1e-9);

		// Ground truth: the shorter way along the centre line between the
		// places' nearest ground-truth points.
		const auto pa = aligned(run.alignment, topo.place(a).x, topo.place(a).y);
		const auto pb = aligned(run.alignment, topo.place(b).x, topo.place(b).y);
		const double d = std::abs(
			arcOfNearest(run.gt, s, run.lapLength, pa.x, pa.y) -
			arcOfNearest(run.gt, s, run.lapLength, pb.x, pb.y));
		const double truth = std::min(d, run.lapLength - d);
		ASSERT_GT(truth, 10.0);
		const double ratio = r.length / truth;
		std::cout << "[ route    ] (" << ga.x << "," << ga.y << ") -> (" << gb.x << "," << gb.y
				  << "): places " << a << " -> " << b << ", " << r.places.size() << " places, A* "
				  << r.length << " m, truth " << truth << " m, ratio " << ratio << "\n";
		EXPECT_GE(ratio, 0.8);
		EXPECT_LE(ratio, 1.2);
	}
}
// ===================================================================== gbaram-plan

TEST(PlanApp, ByCoordinatesWritesRoutePng)
{
	const auto& run = loopRun();
	TempDir tmp("plan");
	const std::string d = tmp.path("map");
	saveHybridMap(d, run.map);
	const auto p = plan({d, "--from", xy(12, 1), "--to", "12,15"});
	ASSERT_TRUE(p->initialized);
	ASSERT_EQ(p->rc, 0) << p->err.str();
	const auto& topo = run.map.topology;
	const auto& app = *p->app;
	EXPECT_EQ(app.from().place, static_cast<long>(*topo.nearestPlace(12, 1)));
	EXPECT_EQ(app.to().place, static_cast<long>(*topo.nearestPlace(12, 15)));
	const auto& pf = topo.place(static_cast<std::size_t>(app.from().place));
	EXPECT_NEAR(app.from().snap_distance, std::hypot(pf.x - 12, pf.y - 1), 1e-12);
	EXPECT_LT(app.from().snap_distance, 1.0);
	EXPECT_LT(app.to().snap_distance, 1.0);
	const auto expect = topo.shortestPath(
		static_cast<std::size_t>(app.from().place), static_cast<std::size_t>(app.to().place));
	EXPECT_EQ(app.route().places, expect.places);
	EXPECT_DOUBLE_EQ(app.route().length, expect.length);
	EXPECT_TRUE(app.message().empty());

	const std::string text = p->out.str();
	std::cout << text;
	EXPECT_NE(text.find("place " + std::to_string(app.from().place)), std::string::npos);
	EXPECT_NE(text.find("m away"), std::string::npos);
	EXPECT_NE(text.find("length: "), std::string::npos);
	std::ostringstream seq;
	for (auto id : expect.places) seq << " " << id;
	EXPECT_NE(text.find("route:" + seq.str()), std::string::npos) << text;
	EXPECT_TRUE(p->err.str().empty());

	// route.png: in MAPDIR, routePicture's framing, the route in its colour,
	// the start place green, the goal red.
	EXPECT_EQ(app.routeImageFile(), (fs::path(d) / "route.png").string());
	mrpt::img::CImage img;
	ASSERT_TRUE(img.loadFromFile(app.routeImageFile()));
	const auto pic = routePicture(run.map, app.route(), app.from(), app.to());
	ASSERT_EQ(img.getWidth(), pic.image().getWidth());
	ASSERT_EQ(img.getHeight(), pic.image().getHeight());
	EXPECT_LE(std::max(img.getWidth(), img.getHeight()), 2000u);
	const auto& m = pic.mapper();
	using mrpt_gbaram::MapPicture;
	const auto& pt = topo.place(static_cast<std::size_t>(app.to().place));
	EXPECT_TRUE(sameColor(colorAt(img, m.px(pf.x), m.py(pf.y)), MapPicture::kStart));
	EXPECT_TRUE(sameColor(colorAt(img, m.px(pt.x), m.py(pt.y)), MapPicture::kEnd));
	std::size_t routed = 0, checked = 0;
	for (std::size_t k = 1; k < expect.places.size(); k++)
	{
		const auto& a = topo.place(expect.places[k - 1]);
		const auto& b = topo.place(expect.places[k]);
		const double x = 0.5 * (a.x + b.x), y = 0.5 * (a.y + b.y);
		checked++;
		routed += sameColor(colorAt(img, m.px(x), m.py(y)), MapPicture::kRoute);
	}
	EXPECT_GE(routed, checked * 9 / 10) << "route links not drawn in the route colour";
	// and hybrid.png has no route colour there (the route is route.png's own)
	mrpt::img::CImage hy;
	ASSERT_TRUE(hy.loadFromFile(d + "/hybrid.png"));
	const auto hm = hybridPicture(run.map.grid, topo).mapper();
	const auto& a = topo.place(expect.places[0]);
	const auto& b = topo.place(expect.places[1]);
	const auto c = colorAt(hy, hm.px(0.5 * (a.x + b.x)), hm.py(0.5 * (a.y + b.y)));
	EXPECT_FALSE(sameColor(c, MapPicture::kRoute));
}

TEST(PlanApp, ByPlaceIdsWithOut)
{
	const auto& run = loopRun();
	const auto& topo = run.map.topology;
	TempDir tmp("plan");
	const std::string d = tmp.path("map");
	saveHybridMap(d, run.map);
	const std::size_t goal = topo.numPlaces() / 2;
	const std::string out = tmp.path("r.png");
	const auto p = plan(
		{"--from-place", "0", d, "--to-place=" + std::to_string(goal), "--out", out});
	ASSERT_TRUE(p->initialized);
	ASSERT_EQ(p->rc, 0) << p->err.str();
	const auto expect = topo.shortestPath(0, goal);
	ASSERT_TRUE(expect.found);
	EXPECT_EQ(p->app->route().places, expect.places);
	EXPECT_FALSE(p->app->from().query.has_value());
	EXPECT_EQ(p->app->from().snap_distance, 0.0);
	EXPECT_EQ(p->app->routeImageFile(), out);
	EXPECT_TRUE(fs::is_regular_file(out));
	EXPECT_FALSE(fs::exists(fs::path(d) / "route.png"));
	char len[64];
	std::snprintf(len, sizeof(len), "length: %.3f m", expect.length);
	EXPECT_NE(p->out.str().find(len), std::string::npos) << p->out.str();

	// from == to: one place, length 0
	const auto same = plan({d, "--from-place", "3", "--to-place", "3"});
	ASSERT_EQ(same->rc, 0);
	EXPECT_EQ(same->app->route().places, (std::vector<std::size_t>{3}));
	EXPECT_EQ(same->app->route().length, 0.0);
}

TEST(PlanApp, UnreachableAndBadIdsExitWithNoRoute)
{
	const auto& run = loopRun();
	HybridMap m = run.map;
	PlaceNode island;  // inside the loop's inner block: no link to anything
	island.x = 12;
	island.y = 8;
	const std::size_t isl = m.topology.addPlace(island);
	TempDir tmp("plan");
	const std::string d = tmp.path("map");
	saveHybridMap(d, m);

	auto expectNoRoute = [&](const std::vector<std::string>& args, const std::string& part) {
		const auto p = plan(args);
		ASSERT_TRUE(p->initialized);
		EXPECT_EQ(p->rc, kExitNoRoute);
		const std::string e = p->err.str();
		EXPECT_NE(e.find(part), std::string::npos) << e;
		EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), 1) << e;
		EXPECT_EQ(e.rfind("gbaram-plan: ", 0), 0u) << e;
		EXPECT_FALSE(p->app->message().empty());
		EXPECT_FALSE(p->app->route().found);
		EXPECT_TRUE(p->app->routeImageFile().empty());
		EXPECT_FALSE(fs::exists(fs::path(d) / "route.png"));
	};
	expectNoRoute({d, "--from-place", "0", "--to-place", std::to_string(isl)}, "not connected");
	expectNoRoute({d, "--from", "12,1", "--to", "12.1,8.2"}, "not connected");
	expectNoRoute({d, "--from-place", "0", "--to-place", "99999"}, "no place 99999");
	expectNoRoute({d, "--from-place", "-4", "--to-place", "1"}, "no place -4");
}

TEST(PlanApp, BadInputThrows)
{
	TempDir tmp("plan");
	const std::string d = tmp.path("m");
	saveHybridMap(d, smallHybridMap());
	// A bad command line is a UsageError (exit 2); a missing map folder is
	// bad input (std::runtime_error, exit 1).
	auto msgOf = [&](const std::vector<std::string>& args) {
		return errorOf<UsageError>([&] { plan(args); });
	};
	for (const std::string bad : {"3;4", "3", "abc,1", "1,2,3", "1,", ",1", "1,inf", ""})
	{
		const std::string msg = msgOf({d, "--from", bad, "--to", "1,1"});
		EXPECT_NE(msg.find("--from"), std::string::npos) << "'" << bad << "': " << msg;
	}
	EXPECT_NE(
		msgOf({d, "--from-place", "x1", "--to-place", "1"}).find("--from-place"),
		std::string::npos);
	EXPECT_NE(msgOf({d, "--from", "1,1"}).find("goal"), std::string::npos);
	EXPECT_NE(msgOf({d, "--to", "1,1"}).find("start"), std::string::npos);
	EXPECT_NE(
		msgOf({d, "--from", "1,1", "--from-place", "1", "--to", "1,1"}).find("not both"),
		std::string::npos);
	EXPECT_NE(msgOf({"--from", "1,1", "--to", "1,1"}).find("MAPDIR"), std::string::npos);
	EXPECT_NE(
		msgOf({d, "--from", "1,1", "--to", "1,1", "--bogus"}).find("--bogus"), std::string::npos);
	EXPECT_NE(msgOf({d, "--from", "1,1", "--to"}).find("missing value"), std::string::npos);
	EXPECT_EQ(msgOf({d, "--from=1,1", "--to=1,1", "--out="}), "--out: missing value");
	const std::string missing = tmp.path("nowhere");
	EXPECT_NE(
		errorOf([&] {
			plan({missing, "--from", "1,1", "--to", "1,1"});
		}).find(missing),
		std::string::npos);

	// the small map by coordinates: 0 -> 1 -> 2, negative coordinates parse
	const auto p = plan({d, "--from", "-0.5,-0.2", "--to", "3.1,0.1"});
	ASSERT_EQ(p->rc, 0) << p->err.str();
	EXPECT_EQ(p->app->route().places, (std::vector<std::size_t>{0, 1, 2}));
	EXPECT_NEAR(p->app->route().length, 3.0, 1e-12);
	EXPECT_NEAR(p->app->from().snap_distance, std::hypot(0.5, 0.2), 1e-12);

	// --help: usage, nothing run
	const auto h = plan({"--help"});
	EXPECT_FALSE(h->initialized);
	EXPECT_NE(h->out.str().find("Usage: gbaram-plan"), std::string::npos);
}

TEST(PlanApp, BinaryExitCodes)
{
	const std::string bin = std::string(GBARAM_BINARY_DIR) + "/apps/gbaram-plan";
	if (!fs::exists(bin)) GTEST_SKIP() << "gbaram-plan not built: " << bin;
	TempDir tmp("plan");
	const std::string d = tmp.path("m");
	saveHybridMap(d, smallHybridMap());
	auto runBin = [&](const std::string& args, std::string& out, std::string& err) {
		const std::string cmd = "'" + bin + "' " + args + " > '" + tmp.path("o.txt") + "' 2> '" +
			tmp.path("e.txt") + "'";
		const int rc = std::system(cmd.c_str());
		out = readFile(tmp.path("o.txt"));
		err = readFile(tmp.path("e.txt"));
		return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
	};
	std::string out, err;
	EXPECT_EQ(runBin("'" + d + "' --from-place 0 --to-place 2", out, err), 0) << err;
	EXPECT_NE(out.find("route: 0 1 2"), std::string::npos) << out;
	EXPECT_TRUE(fs::is_regular_file(d + "/route.png"));

	EXPECT_EQ(runBin("'" + d + "' --from-place=0 --to-place=3", out, err), 1);
	EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
	EXPECT_NE(err.find("not connected"), std::string::npos) << err;

	EXPECT_EQ(runBin("'" + d + "' --from-place 0 --to-place 9", out, err), 1);
	EXPECT_NE(err.find("no place 9"), std::string::npos) << err;

	EXPECT_EQ(runBin("'" + d + "' --from 1x2 --to 0,0", out, err), 2);
	EXPECT_EQ(err, "gbaram-plan: error: --from: expected X,Y (two numbers in metres), got '1x2'\n");

	EXPECT_EQ(runBin("'" + tmp.path("none") + "' --from 1,2 --to 0,0", out, err), 1);
	EXPECT_NE(err.find(tmp.path("none")), std::string::npos) << err;

	EXPECT_EQ(runBin("--help", out, err), 0);
	EXPECT_NE(out.find("Usage"), std::string::npos);
}
