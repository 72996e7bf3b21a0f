/* The SCIP 2.0 protocol of the emulator (tools/scip-emulator), without a
 * socket: the byte rules (checksum, 2/3/4-character encoding), the reply to
 * each command, the scan messages, and the scans it serves from a log.
 * Expected bytes are worked out by hand from the SCIP 2.0 rules, never
 * taken from the emulator. The TCP server: test_scip_emulator.cpp. */
#include <gbaram_scip/ScanFeed.h>
#include <gbaram_scip/ScipCodec.h>
#include <gbaram_scip/ScipResponder.h>
#include <gbaram_apps/live/RawlogRecorder.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <TestData.h>

#include "LiveRig.h"

using namespace gbaram_scip;
using gbaram_test::lines;
using gbaram_test::rampScan;

// ---------------------------------------------------------------- codec
TEST(ScipCodec, ChecksumOfKnownStrings)
{
	// '0'+'0' = 96 = 0x60; & 0x3F = 0x20; + 0x30 = 0x50 'P'
	EXPECT_EQ(checksum("00"), 'P');
	// '9'+'9' = 114 = 0x72 -> 0x32 + 0x30 = 0x62 'b'
	EXPECT_EQ(checksum("99"), 'b');
	// '0'+'2' = 98 = 0x62 -> 0x22 + 0x30 = 'R'
	EXPECT_EQ(checksum("02"), 'R');
	EXPECT_EQ(checksum(""), '0');
	EXPECT_EQ(line("00"), "00P\n");
}

TEST(ScipCodec, ThreeCharacterEncoding)
{
	// The SCIP 2.0 example: 5432 = 1*4096 + 20*64 + 56 -> '1' 'D' 'h'.
	EXPECT_EQ(encode(5432, 3), "1Dh");
	EXPECT_EQ(decode("1Dh"), 5432u);
	EXPECT_EQ(encode(0, 3), "000");
	EXPECT_EQ(encode(262143, 3), "ooo");  // 63 = 0x3F -> 'o'
	EXPECT_EQ(encode(1234, 2), "CB");  // the SCIP 2.0 example: 19*64 + 18 -> 0x43 0x42
	EXPECT_EQ(encode(16777215, 4), "oooo");
	for (uint32_t v : {1u, 20u, 999u, 30000u, 65533u, 262143u}) EXPECT_EQ(decode(encode(v, 3)), v);
	EXPECT_THROW(encode(262144, 3), std::out_of_range);
	EXPECT_THROW(encode(1, 5), std::invalid_argument);
	EXPECT_THROW(decode("0 0"), std::invalid_argument);
}

TEST(ScipCodec, DataBlockLinesOf64WithChecksums)
{
	const std::string enc(150, '1');
	const auto ls = lines(dataBlock(enc));
	ASSERT_EQ(ls.size(), 3u);  // 64 + 64 + 22
	EXPECT_EQ(ls[0].size(), 65u);
	EXPECT_EQ(ls[2].size(), 23u);
	for (const auto& l : ls) EXPECT_EQ(l.back(), checksum(l.substr(0, l.size() - 1)));
}

// ---------------------------------------------------------------- replies
TEST(ScipResponder, SimpleCommandsEchoStatusAndEmptyLine)
{
	ScipResponder r;
	const ScipScan now = rampScan(r.device());
	EXPECT_EQ(r.handle("SCIP2.0", now), "SCIP2.0\n00P\n\n");
	EXPECT_EQ(r.handle("BM", now), "BM\n00P\n\n");
	EXPECT_TRUE(r.laserOn());
	EXPECT_EQ(r.handle("BM", now), "BM\n02R\n\n");	// already on
	EXPECT_EQ(r.handle("QT", now), "QT\n00P\n\n");
	EXPECT_FALSE(r.laserOn());
	EXPECT_EQ(r.handle("HS0", now), "HS0\n00P\n\n");
	EXPECT_EQ(r.handle("SS115200", now), "SS115200\n00P\n\n");
	EXPECT_EQ(r.handle("CR05", now), "CR05\n00P\n\n");
	EXPECT_EQ(r.handle("RS", now), "RS\n00P\n\n");
	// '0'+'E' = 117 = 0x75 -> 0x35 + 0x30 = 'e' (urg_library also expects "0Ee")
	EXPECT_EQ(r.handle("XX", now), "XX\n0Ee\n\n");
	EXPECT_EQ(r.handle("ME0000108001000", now), "ME0000108001000\n0Ee\n\n");  // not modelled
}

TEST(ScipResponder, PPReportsTheDeviceWithLineChecksums)
{
	ScipResponder r;  // UTM-30LX defaults
	const auto ls = lines(r.handle("PP", ScipScan{}));
	ASSERT_EQ(ls.size(), 11u);	// echo, status, 8 lines, empty
	EXPECT_EQ(ls[0], "PP");
	EXPECT_EQ(ls[1], "00P");
	const char* expected[] = {"MODL:UTM-30LX", "DMIN:23",	"DMAX:30000", "ARES:1440",
							  "AMIN:0",		   "AMAX:1080", "AFRT:540",	  "SCAN:2400"};
	for (int i = 0; i < 8; i++)
	{
		const std::string& l = ls[static_cast<std::size_t>(i + 2)];
		EXPECT_EQ(l.substr(0, l.size() - 2), expected[i]);
		EXPECT_EQ(l[l.size() - 2], ';');
		// SCIP 2.0: the sum covers the bytes before ';'
		EXPECT_EQ(l.back(), checksum(expected[i])) << l;
	}
	EXPECT_EQ(ls[10], "");
}

TEST(ScipResponder, VVAndIIReplies)
{
	ScipResponder r;
	auto vv = lines(r.handle("VV", ScipScan{}));
	ASSERT_EQ(vv.size(), 8u);
	EXPECT_EQ(vv[2].rfind("VEND:", 0), 0u);
	EXPECT_EQ(vv[5].substr(0, vv[5].size() - 1), "PROT:SCIP 2.0;");
	ScipScan now;
	now.timestamp_ms = 0x00ABCDEF;
	auto ii = lines(r.handle("II", now));
	ASSERT_EQ(ii.size(), 10u);
	EXPECT_EQ(ii[3].substr(0, ii[3].size() - 1), "LASR:OFF;");
	EXPECT_EQ(ii[7].substr(0, ii[7].size() - 1), "TIME:ABCDEF;");
}

TEST(ScipResponder, TimeModeTM0TM1TM2)
{
	ScipResponder r;
	ScipScan now;
	now.timestamp_ms = 5432;
	EXPECT_EQ(r.handle("TM1", now), "TM1\n01Q\n\n");  // not in time mode
	EXPECT_EQ(r.handle("TM0", now), "TM0\n00P\n\n");
	// time as 4 characters + checksum: 5432 -> "01Dh"
	EXPECT_EQ(r.handle("TM1", now), "TM1\n00P\n01Dh" + std::string(1, checksum("01Dh")) + "\n\n");
	EXPECT_EQ(r.handle("TM2", now), "TM2\n00P\n\n");
}

TEST(ScipResponder, GDReturnsOneScanInThreeCharacters)
{
	ScipDeviceInfo d = gbaram_test::smallDevice(25);
	ScipResponder r(d);
	const ScipScan s = rampScan(d);
	EXPECT_EQ(r.handle("GD0000002401", s), "GD0000002401\n10Q\n\n");  // laser off
	r.handle("BM", s);
	const auto ls = lines(r.handle("GD0000002401", s));
	ASSERT_EQ(ls.size(), 6u);  // echo, status, time, 75 chars = 64 + 11, empty
	EXPECT_EQ(ls[1], "00P");
	EXPECT_EQ(ls[2].substr(0, 4), encode(123456, 4));
	const std::string data = ls[3].substr(0, 64) + ls[4].substr(0, ls[4].size() - 1);
	ASSERT_EQ(data.size(), 75u);
	for (uint32_t i = 0; i < 25; i++) EXPECT_EQ(decode(data.substr(3 * i, 3)), 100 + 7 * i);
	// cluster of 2: the smaller of each pair; steps 10..13
	const auto c = lines(r.handle("GD0010001302", s));
	EXPECT_EQ(c[3].substr(0, 6), encode(170, 3) + encode(184, 3));
	// bad arguments
	EXPECT_EQ(lines(r.handle("GD0030002401", s))[1].substr(0, 2), "0B");  // start > AMAX
	EXPECT_EQ(lines(r.handle("GD0000003001", s))[1].substr(0, 2), "0C");  // end > AMAX
	EXPECT_EQ(lines(r.handle("GD00000024", s))[1].substr(0, 2), "0A");	// too short
}

TEST(ScipResponder, MDStreamsScansWithStatus99AndCountdown)
{
	ScipDeviceInfo d = gbaram_test::smallDevice(25);
	ScipResponder r(d);
	const ScipScan s = rampScan(d);
	EXPECT_EQ(r.handle("MD0000002401002", s), "MD0000002401002\n00P\n\n");
	ASSERT_TRUE(r.streaming());
	auto m1 = lines(r.nextScanMessage(s));
	EXPECT_EQ(m1[0], "MD0000002401001");  // remaining count in the echo
	EXPECT_EQ(m1[1], "99b");
	EXPECT_EQ(m1.back(), "");
	auto m2 = lines(r.nextScanMessage(s));
	EXPECT_EQ(m2[0], "MD0000002401000");
	EXPECT_FALSE(r.streaming());  // 2 scans asked, 2 sent
	// 00 = forever, echo unchanged; QT ends it
	r.handle("MD0000002401000", s);
	EXPECT_EQ(lines(r.nextScanMessage(s))[0], "MD0000002401000");
	EXPECT_TRUE(r.streaming());
	r.handle("QT", s);
	EXPECT_FALSE(r.streaming());
	// MS: 2 characters a range
	r.handle("MS0000002401000", s);
	auto ms = lines(r.nextScanMessage(s));
	EXPECT_EQ(ms[3].size(), 50u + 1u);
	EXPECT_EQ(decode(ms[3].substr(0, 2)), 100u);
	// scan interval 1: every other scan is skipped
	r.handle("MD0000002401100", s);
	EXPECT_FALSE(r.nextScanMessage(s).empty());
	EXPECT_TRUE(r.nextScanMessage(s).empty());
	EXPECT_FALSE(r.nextScanMessage(s).empty());
}

TEST(ScanFeed, RangesForTheDriverAndErrorCodes)
{
	ScipDeviceInfo d = gbaram_test::smallDevice(5);
	mrpt::obs::CObservation2DRangeScan s;
	s.resizeScan(5);
	s.rightToLeft = false;	// reversed for the right-to-left Hokuyo
	s.maxRange = 30;
	const float r[5] = {1.0f, 2.0f, 0.01f, 35.0f, 4.2346f};
	for (int i = 0; i < 5; i++)
	{
		s.setScanRange(static_cast<std::size_t>(i), r[i]);
		s.setScanRangeValidity(static_cast<std::size_t>(i), true);
	}
	s.setScanRangeValidity(1, false);
	const auto v = toScipRanges(s, d);
	EXPECT_EQ(
		v, (std::vector<uint32_t>{4235, 1, 1, 1, 1000}));  // 10 mm < DMIN, 35 m > DMAX: no echo
	mrpt::obs::CObservation2DRangeScan big;
	big.resizeScan(6);
	EXPECT_THROW(toScipRanges(big, d), std::invalid_argument);
}

TEST(ScanFeed, ServesTheScansOfARawlog)
{
	const auto dir = gbaram_test::makeTempDir("scipfeed");
	const std::string file = (dir / "three.rawlog").string();
	{
		gbaram_apps::RawlogRecorder rec(file);
		for (int k = 0; k < 3; k++)
		{
			mrpt::obs::CObservation2DRangeScan s;
			s.aperture = static_cast<float>(M_PI);	// 181 beams over 180 deg
			s.maxRange = 20;
			s.rightToLeft = true;
			s.resizeScan(181);
			for (std::size_t i = 0; i < 181; i++)
			{
				s.setScanRange(i, 1.0f + 0.01f * static_cast<float>(i) + static_cast<float>(k));
				s.setScanRangeValidity(i, true);
			}
			rec.append(s);
		}
	}
	ScipDeviceInfo d;
	const auto scans = scansFromLog(file, d);
	ASSERT_EQ(scans.size(), 3u);
	EXPECT_EQ(d.steps(), 181u);
	EXPECT_EQ(d.ares, 362u);  // 181 * 2 pi / pi
	EXPECT_EQ(d.dmax_mm, 20000u);
	EXPECT_EQ(scans[2][10], 3100u);	 // 1 + 0.1 + 2 m
	std::filesystem::remove_all(dir);
}
