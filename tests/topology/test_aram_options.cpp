/* The Bayesian ARAM's options (defaults, validation, INI round trip) and the
 * input encoders of its channels (paper §II.B). Expected values are worked
 * out by hand in the comments. */
#include <AramOptions.h>
#include <ErrorOf.h>
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt_gbaram/topology/ARAMChannels.h>
#include <mrpt_gbaram/topology/BayesianARAM.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

using namespace mrpt_gbaram;
using gbaram_test::chan;
using gbaram_test::errorOf;

// ---------------------------------------------------------------------------
// Options
// ---------------------------------------------------------------------------
TEST(TARAMOptions, PaperDefaults)
{
	const TARAMOptions o = paperARAMOptions();
	ASSERT_EQ(o.channels.size(), 2u);
	EXPECT_EQ(o.channels[0].name, "pose");
	EXPECT_EQ(o.channels[0].alpha, 0.2);
	EXPECT_EQ(o.channels[1].name, "laser");
	EXPECT_EQ(o.channels[1].alpha, 0.8);
	for (const auto& c : o.channels)
	{
		EXPECT_EQ(c.s_max, 1.0);
		EXPECT_EQ(c.sigma2_init, 0.01);
	}
	EXPECT_EQ(o.channels[0].circular, (std::vector<bool>{false, false, true}));
	EXPECT_EQ(o.prior_init, 1.0);
	EXPECT_NO_THROW(o.validate());
}

TEST(TARAMOptions, ValidateNamesTheKey)
{
	TARAMOptions o = paperARAMOptions();
	o.channels[1].alpha = 0.7;	// sum 0.9
	EXPECT_NE(
		errorOf<std::invalid_argument>([&] { o.validate(); }).find("[ARAM] alpha:"),
		std::string::npos);
	EXPECT_THROW(BayesianARAM{o}, std::invalid_argument);

	o = paperARAMOptions();
	o.channels[1].sigma2_init = -0.01;
	EXPECT_NE(
		errorOf<std::invalid_argument>([&] { o.validate(); }).find("[ARAM] laser.sigma2_init:"),
		std::string::npos);

	o = paperARAMOptions();
	o.channels[0].circular = {false, true};
	EXPECT_NE(
		errorOf<std::invalid_argument>([&] { o.validate(); }).find("[ARAM] pose.circular:"),
		std::string::npos);

	o = paperARAMOptions();
	o.channels[0].s_max = 0;
	EXPECT_NE(
		errorOf<std::invalid_argument>([&] { o.validate(); }).find("[ARAM] pose.s_max:"),
		std::string::npos);
}

TEST(TARAMOptions, ConfigFileRoundTrip)
{
	TARAMOptions o = paperARAMOptions();
	o.channels[0].s_max = 1e-6;
	o.channels[1].dim = 64;
	o.channels[1].alpha = 0.5;
	o.channels[1].s_max = 1.234567890123e-40;
	o.channels.push_back(chan("camera", 16, 0.3, 1.0 / 3.0, 0.02));
	o.var_floor_ratio = 0.05;
	o.scan_max_range = 30;
	mrpt::config::CConfigFileMemory saved;
	o.saveToConfigFile(saved, "ARAM");
	const mrpt::config::CConfigFileMemory f(saved.getContent());  // as text

	TARAMOptions back;	// no channels, then the file
	back.loadFromConfigFile(f, "ARAM");
	EXPECT_EQ(back.channels, o.channels);
	EXPECT_EQ(back.var_floor_ratio, 0.05);
	EXPECT_EQ(back.scan_max_range, 30.0);

	// A bad value in the file is reported with its key.
	const mrpt::config::CConfigFileMemory g(std::string("[ARAM]\nlaser.alpha = 0.9\n"));
	TARAMOptions t = paperARAMOptions();
	EXPECT_NE(
		errorOf<std::invalid_argument>([&] {
			t.loadFromConfigFile(g, "ARAM");
		}).find("[ARAM] alpha:"),
		std::string::npos);
}

// ---------------------------------------------------------------------------
// Channel encoders
// ---------------------------------------------------------------------------
TEST(ARAMChannels, EncodePoseWrapsHeading)
{
	const auto v = encodePose({1.0, -2.0, 1.5 * M_PI});
	ASSERT_EQ(v.size(), 3u);
	EXPECT_EQ(v[0], 1.0);
	EXPECT_EQ(v[1], -2.0);
	EXPECT_NEAR(v[2], -0.5 * M_PI, 1e-12);
	EXPECT_NEAR(encodePose({0, 0, -M_PI})[2], M_PI, 1e-12);	 // (-pi, pi]
	const auto s = poseChannelSpec();
	EXPECT_EQ(s.dim, 3u);
	EXPECT_EQ(s.circular, (std::vector<bool>{false, false, true}));
	EXPECT_EQ(laserChannelSpec(24).dim, 24u);
}

TEST(ARAMChannels, EncodeScanMinPoolsAndNormalizes)
{
	// 9 beams over 180 deg, right to left: beam i at -90 + 22.5 i deg, i.e.
	// at fraction i/8 of the aperture; with 3 sectors: beams 0-2 -> sector
	// 0 (fractions 0, .125, .25), 3-5 -> sector 1, 6-8 -> sector 2.
	mrpt::obs::CObservation2DRangeScan scan;
	scan.aperture = float(M_PI);
	scan.rightToLeft = true;
	scan.maxRange = 10.0f;
	const float r[9] = {2, 1, 3, 5, 0.5f, 6, 4, 4, 4};
	const bool valid[9] = {true, true, true, true, false, true, false, false, false};
	scan.resizeScan(9);
	for (std::size_t i = 0; i < 9; i++)
	{
		scan.setScanRange(i, r[i]);
		scan.setScanRangeValidity(i, valid[i]);
	}
	// sector 0: min(2, 1, 3) / 10 = 0.1
	// sector 1: min(5, 6) / 10 = 0.5 (the invalid 0.5 is ignored)
	// sector 2: no valid beam -> 1
	auto v = encodeScan(scan, 3, 10.0);
	ASSERT_EQ(v.size(), 3u);
	EXPECT_NEAR(v[0], 0.1, 1e-6);
	EXPECT_NEAR(v[1], 0.5, 1e-6);
	EXPECT_EQ(v[2], 1.0);

	// max_range 0: the scan's own maxRange (10) is used, same result;
	// max_range 4: 5 and 6 -> clamped to 1, 1 -> 0.25.
	EXPECT_EQ(encodeScan(scan, 3, 0.0), v);
	v = encodeScan(scan, 3, 4.0);
	EXPECT_NEAR(v[0], 0.25, 1e-6);
	EXPECT_EQ(v[1], 1.0);

	// Scanning left to right: beam i is at +90 - 22.5 i deg, so the same
	// ranges land in reversed sectors.
	scan.rightToLeft = false;
	v = encodeScan(scan, 3, 10.0);
	EXPECT_EQ(v[0], 1.0);
	EXPECT_NEAR(v[1], 0.5, 1e-6);
	EXPECT_NEAR(v[2], 0.1, 1e-6);

	// A zero range counts as invalid even with the flag on.
	scan.rightToLeft = true;
	scan.setScanRange(1, 0.0f);
	EXPECT_NEAR(encodeScan(scan, 3, 10.0)[0], 0.2, 1e-6);
	EXPECT_THROW(encodeScan(scan, 0, 10.0), std::invalid_argument);
}

TEST(ARAMChannels, PaperChannels)
{
	const auto ch = paperChannels(16);
	ASSERT_EQ(ch.size(), 2u);
	EXPECT_EQ(ch[0].name, "pose");
	EXPECT_EQ(ch[0].alpha, 0.2);
	EXPECT_EQ(ch[1].name, "laser");
	EXPECT_EQ(ch[1].dim, 16u);
	EXPECT_EQ(ch[1].alpha, 0.8);
	EXPECT_EQ(ch[1].s_max, 1.0);
	EXPECT_EQ(ch[1].sigma2_init, 0.01);
}
