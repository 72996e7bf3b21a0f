// The shipped INI files say what the code's presets are, key for key, and
// carry no key the code does not know.
#include <SimWorld.h>
#include <TestData.h>
#include <gbaram_apps/run/SlamApp.h>
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFile.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>

using mrpt_gbaram::TGBARAMParams;

namespace
{
std::string dump(const TGBARAMParams& p)
{
	mrpt::config::CConfigFileMemory m;
	p.saveToConfigFile(m);
	return m.getContent();
}

TGBARAMParams load(const std::string& file)
{
	mrpt::config::CConfigFile f(file);
	TGBARAMParams p;
	p.loadFromConfigFile(f);
	return p;
}
}  // namespace

TEST(Config, DefaultIniEqualsBuiltInDefaults)
{
	const auto file = gbaram_test::configDir() + "/gbaram-slam.ini";
	ASSERT_TRUE(gbaram_test::fileExists(file)) << file;
	EXPECT_EQ(dump(load(file)), dump(TGBARAMParams()));
	mrpt::config::CConfigFile f(file);
	EXPECT_TRUE(gbaram_apps::warnUnknownKeys(f, file).empty());
}

TEST(Config, PaperIniEqualsPaperPreset)
{
	const auto file = gbaram_test::configDir() + "/paper.ini";
	ASSERT_TRUE(gbaram_test::fileExists(file)) << file;
	const auto p = load(file);
	EXPECT_EQ(dump(p), dump(TGBARAMParams::paperPreset()));
	// The paper's parameters (section III): mu = 1000, lambda = 500.
	EXPECT_EQ(p.ssga.population, 1000u);
	EXPECT_EQ(p.ssga.max_offspring, 500u);
	EXPECT_EQ(p.grid.grid_update, mrpt_gbaram::GridUpdateMode::TableI);
	EXPECT_EQ(p.grid.fitness, mrpt_gbaram::FitnessMode::Paper);
	EXPECT_FALSE(p.builder.use_odometry);
	mrpt::config::CConfigFile f(file);
	EXPECT_TRUE(gbaram_apps::warnUnknownKeys(f, file).empty());
}

TEST(Config, LoopsIniIsTheDefaultsWithLoopClosure)
{
	const auto file = gbaram_test::configDir() + "/gbaram-slam-loops.ini";
	ASSERT_TRUE(gbaram_test::fileExists(file)) << file;
	const auto p = load(file);
	EXPECT_TRUE(p.loop.enabled);
	EXPECT_DOUBLE_EQ(p.loop.min_conditioning, 0.3);
	TGBARAMParams expected;
	expected.loop.enabled = true;
	// With loop closure the last step's velocity (docs/ACCURACY.md, "5 by
	// default": with 5, one ACES seed slid 10 m and stayed off).
	EXPECT_EQ(p.builder.cv_velocity_median_steps, 1u);
	expected.builder.cv_velocity_median_steps = 1;
	EXPECT_EQ(dump(p), dump(expected));	 // nothing else differs
	EXPECT_FALSE(TGBARAMParams().loop.enabled);	 // and it is not the default
	mrpt::config::CConfigFile f(file);
	EXPECT_TRUE(gbaram_apps::warnUnknownKeys(f, file).empty());
}

TEST(Config, DefaultsAreOdometryFree)
{
	EXPECT_FALSE(TGBARAMParams().builder.use_odometry);
	EXPECT_NE(dump(TGBARAMParams()), dump(TGBARAMParams::paperPreset()));
}

// The dumps above print 6 decimals; this catches what they cannot (a
// default in radians that does not survive the INI's degrees exactly): the
// builder must give the same trajectory from the INI and from the code.
TEST(Config, DefaultIniGivesTheSameTrajectoryAsTheDefaults)
{
	const auto file = gbaram_test::configDir() + "/gbaram-slam.ini";
	ASSERT_TRUE(gbaram_test::fileExists(file)) << file;
	const auto world = gbaram_test::makeCorridorLoopWorld();
	const auto gt = gbaram_test::makeLoopTrajectory();
	gbaram_test::ScanSimOptions so;
	so.beams = 361;
	const auto scans = gbaram_test::simulateScans(world, gt, so);
	auto run = [&](const TGBARAMParams& p) {
		mrpt_gbaram::CMetricMapBuilderGBARAM b(p);
		for (std::size_t i = 0; i < 300 && i < scans.size(); i++) b.processScan(*scans[i]);
		return b.trajectory();
	};
	const auto a = run(TGBARAMParams());
	const auto b = run(load(file));
	ASSERT_EQ(a.size(), b.size());
	for (std::size_t i = 0; i < a.size(); i++)
	{
		ASSERT_EQ(a[i].pose.x, b[i].pose.x) << "scan " << i;
		ASSERT_EQ(a[i].pose.y, b[i].pose.y) << "scan " << i;
		ASSERT_EQ(a[i].pose.phi, b[i].pose.phi) << "scan " << i;
	}
}

TEST(Config, LoopClosureSubmapsCountInTheStartUpMemoryEstimate)
{
	// At 1 cm a loop candidate's submap, 2 x 50 m (max_insert_range) a
	// side, is 1e8 cells: over a 256 MiB budget, while the first grid
	// (10 m x 10 m, 1e6 cells) alone fits.
	TGBARAMParams p;
	p.grid.resolution = 0.01;
	p.builder.memory_limit_mb = 256;
	EXPECT_NO_THROW(p.validate());
	p.loop.enabled = true;
	try
	{
		p.validate();
		ADD_FAILURE() << "loop closing's submaps are not counted";
	}
	catch (const std::invalid_argument& e)
	{
		EXPECT_EQ(std::string(e.what()).rfind("[LOOP_CLOSURE] enabled: ", 0), 0u) << e.what();
	}
	// The shipped loop-closure configuration fits the default limit.
	const auto loops = load(gbaram_test::configDir() + "/gbaram-slam-loops.ini");
	EXPECT_NO_THROW(loops.validate());
	// A shorter beam reach makes a smaller submap.
	p.grid.max_insert_range = 5;
	EXPECT_NO_THROW(p.validate());
}
