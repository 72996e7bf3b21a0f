// gbaram-view without a window (issue #15): the replay gives gbaram-slam's
// trajectory, the SSGA population and prediction it shows, explore mode's
// routes, the camera's pixel mapping, bad input and the no-display exit.
#include <ErrorOf.h>
#include <HybridMaps.h>
#include <Program.h>
#include <TempDir.h>
#include <TestData.h>
#include <gbaram_apps/io/HybridMap.h>
#include <gbaram_apps/run/SlamApp.h>
#include <gbaram_apps/view/ExploreSession.h>
#include <gbaram_apps/view/ViewApp.h>
#include <gbaram_apps/view/ViewCamera.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

using namespace gbaram_apps;
using gbaram_test::errorOf;
using gbaram_test::TempDir;
namespace fs = std::filesystem;

namespace
{
std::string defaultIni()
{
	return gbaram_test::configDir() + "/gbaram-slam.ini";
}

std::string fr079()
{
	return gbaram_test::radishFile("fr079.clf.gz");
}

template <class App>
void init(App& app, const std::vector<std::string>& args)
{
	std::vector<const char*> argv;
	for (const auto& a : args) argv.push_back(a.c_str());
	ASSERT_TRUE(app.initialize(static_cast<int>(argv.size()), argv.data()));
}
}  // namespace

TEST(ViewReplay, SameTrajectoryAsGbaramSlam)
{
	if (!gbaram_test::fileExists(fr079())) GTEST_SKIP() << "no dataset " << fr079();
	TempDir tmp("view_replay");
	const std::size_t n = 150;
	SlamApp slam;
	init(
		slam,
		{"gbaram-slam", "-q", "--seed", "11", "--max-scans", std::to_string(n), "--out",
		 tmp.path("slam"), defaultIni(), fr079()});
	ASSERT_EQ(slam.run(), 0);

	ViewApp view;
	init(view, {"gbaram-view", "-q", "--seed", "11", defaultIni(), fr079()});
	ASSERT_FALSE(view.exploring());
	for (std::size_t i = 0; i < n; i++) ASSERT_TRUE(view.source().step()) << "scan " << i;
	EXPECT_EQ(view.source().position(), n);
	const ViewFrame f = view.source().frame();
	const auto& want = slam.builder().trajectory();
	ASSERT_EQ(f.path.size(), want.size());
	for (std::size_t i = 0; i < want.size(); i++)
	{
		// Bit for bit: the same builder, options, seed and scans.
		EXPECT_EQ(f.path[i].t, want[i].t) << i;
		EXPECT_EQ(f.path[i].pose.x, want[i].pose.x) << i;
		EXPECT_EQ(f.path[i].pose.y, want[i].pose.y) << i;
		EXPECT_EQ(f.path[i].pose.phi, want[i].pose.phi) << i;
	}
	// Another seed gives another trajectory: the comparison can fail.
	ViewApp other;
	init(other, {"gbaram-view", "-q", "--seed", "12", defaultIni(), fr079()});
	for (std::size_t i = 0; i < n; i++) other.source().step();
	const auto g = other.source().frame();
	double diff = 0;
	for (std::size_t i = 0; i < n; i++) diff += std::abs(g.path[i].pose.x - want[i].pose.x);
	EXPECT_GT(diff, 0.0);
}

TEST(ViewReplay, FrameShowsPopulationPredictionAndScan)
{
	if (!gbaram_test::fileExists(fr079())) GTEST_SKIP() << "no dataset " << fr079();
	ViewApp view;
	init(view, {"gbaram-view", "-q", "--seed", "3", defaultIni(), fr079()});
	for (int i = 0; i < 30; i++) ASSERT_TRUE(view.source().step());
	const ViewFrame f = view.source().frame();
	ASSERT_TRUE(f.pose && f.predicted);
	ASSERT_GE(f.population.size(), 2u);
	// The fittest candidate is where the match ended (no refinement in the
	// default config), and the population sits around the prediction.
	const auto best = std::max_element(
		f.population.begin(), f.population.end(),
		[](const auto& a, const auto& b) { return a.fitness < b.fitness; });
	EXPECT_LT(std::hypot(best->pose.x - f.pose->x, best->pose.y - f.pose->y), 1e-9);
	double meanDist = 0;
	for (const auto& c : f.population)
		meanDist += std::hypot(c.pose.x - f.predicted->x, c.pose.y - f.predicted->y);
	EXPECT_LT(meanDist / f.population.size(), 1.0);
	// Scan endpoints lie within the laser's range of the pose.
	ASSERT_GT(f.scan.size(), 100u);
	for (const auto& p : f.scan) EXPECT_LT(std::hypot(p.x - f.pose->x, p.y - f.pose->y), 82.0);
	EXPECT_NE(f.panel.at(0).find("scan 30"), std::string::npos);
}

TEST(ViewExplore, TwoClicksPlanTheRouteOfGbaramPlan)
{
	TempDir tmp("view_explore");
	const HybridMap m = gbaram_test::smallHybridMap();
	saveHybridMap(tmp.path("map"), m);
	ExploreSession ex(tmp.path("map"));
	const auto& a = m.topology.place(0);
	const auto& c = m.topology.place(2);
	EXPECT_FALSE(ex.click(a.x + 5, a.y + 5, 0.5));	// nothing there
	EXPECT_TRUE(ex.click(a.x + 0.1, a.y, 0.5));
	EXPECT_TRUE(ex.click(c.x, c.y - 0.1, 0.5));
	const auto want = m.topology.shortestPath(0, 2);
	ASSERT_TRUE(ex.route().found);
	EXPECT_EQ(ex.route().places, want.places);
	EXPECT_DOUBLE_EQ(ex.route().length, want.length);
	const ViewFrame f = ex.frame();
	EXPECT_EQ(f.route, want.places);
	bool shown = false;
	for (const auto& line : f.panel) shown = shown || line.find("route 3.0 m") == 0;
	EXPECT_TRUE(shown);
	// Place 3 is not linked: no route, and the panel says so.
	EXPECT_TRUE(ex.select(0));
	EXPECT_TRUE(ex.select(3));
	EXPECT_FALSE(ex.route().found);
	EXPECT_FALSE(ex.select(99));
}

TEST(ViewCameraMapping, PixelsAndFit)
{
	ViewCamera c;
	c.cx = 2;
	c.cy = -1;
	c.zoom = 10;  // 5 m tall
	const auto p = c.toPixel({3, 0}, 400, 300);	 // 60 px / m
	EXPECT_DOUBLE_EQ(p.x, 260);
	EXPECT_DOUBLE_EQ(p.y, 90);
	const auto w = c.toWorld(p.x, p.y, 400, 300);
	EXPECT_NEAR(w.x, 3, 1e-12);
	EXPECT_NEAR(w.y, 0, 1e-12);
	ViewBox b;
	b.x0 = -10;
	b.x1 = 30;
	b.y0 = 0;
	b.y1 = 10;
	const ViewCamera f = fitCamera(b, 800, 600);
	for (const auto& corner : {mrpt::math::TPoint2D(-10, 0), mrpt::math::TPoint2D(30, 10)})
	{
		const auto q = f.toPixel(corner, 800, 600);
		EXPECT_GE(q.x, 0);
		EXPECT_LE(q.x, 800);
		EXPECT_GE(q.y, 0);
		EXPECT_LE(q.y, 600);
	}
	EXPECT_NEAR(f.pxPerMetre(600), 800 / 44.0, 1e-9);
}

TEST(ViewApp, BadInputAndCommandLine)
{
	TempDir tmp("view_bad");
	ViewApp a;
	std::vector<const char*> argv = {"gbaram-view", "-q", "/nonexistent/x.ini", "y.clf"};
	const std::string e = errorOf([&] { a.initialize(4, argv.data()); });
	EXPECT_NE(e.find("/nonexistent/x.ini"), std::string::npos) << e;
	// An incomplete map folder names the missing file.
	HybridMap m = gbaram_test::smallHybridMap();
	saveHybridMap(tmp.path("map"), m);
	fs::remove(tmp.path("map/topology.graphml"));
	ViewApp b;
	const std::string dir = tmp.path("map");
	std::vector<const char*> argv2 = {"gbaram-view", dir.c_str()};
	const std::string e2 = errorOf([&] { b.initialize(2, argv2.data()); });
	EXPECT_NE(e2.find("topology.graphml"), std::string::npos) << e2;
	ViewApp c;
	std::vector<const char*> argv3 = {"gbaram-view", "--hide", "walls", dir.c_str()};
	EXPECT_NE(
		errorOf<UsageError>([&] { c.initialize(4, argv3.data()); }).find("walls"),
		std::string::npos);
	ViewApp d;
	std::vector<const char*> argv4 = {"gbaram-view", "--screenshot", "x.jpg", dir.c_str()};
	errorOf<UsageError>([&] { d.initialize(4, argv4.data()); });
}

TEST(ViewApp, NoDisplayOneLineExitOne)
{
	TempDir tmp("view_nodisplay");
	saveHybridMap(tmp.path("map"), gbaram_test::smallHybridMap());
	const std::string bin = gbaram_test::programPath("apps/gbaram-view");
	if (!fs::exists(bin)) GTEST_SKIP() << "gbaram-view not built: " << bin;
	// env -u: the test's own environment stays as it is.
	const auto r = gbaram_test::runProgram(
		"/usr/bin/env", {"-u", "DISPLAY", "-u", "WAYLAND_DISPLAY", bin, tmp.path("map")},
		tmp.dir.string());
	EXPECT_EQ(r.code, 1);
	EXPECT_EQ(r.err.rfind("gbaram-view: no display (DISPLAY is not set", 0), 0u) << r.err;
	EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
	// A display name without a server behind it.
	const auto r2 = gbaram_test::runProgram(
		"/usr/bin/env", {"DISPLAY=:987", bin, tmp.path("map")}, tmp.dir.string());
	EXPECT_EQ(r2.code, 1);
	EXPECT_NE(r2.err.find("no X server for DISPLAY=:987"), std::string::npos) << r2.err;
}
