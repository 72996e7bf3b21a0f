// The shipped INI files say what the code's presets are, key for key, and
// carry no key the code does not know.
#include <TestData.h>
#include <gbaram_apps/SlamApp.h>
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

TEST(Config, DefaultsAreOdometryFree)
{
	EXPECT_FALSE(TGBARAMParams().builder.use_odometry);
	EXPECT_NE(dump(TGBARAMParams()), dump(TGBARAMParams::paperPreset()));
}
