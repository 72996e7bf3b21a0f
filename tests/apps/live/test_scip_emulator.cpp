/* The SCIP 2.0 emulator (tools/scip-emulator): the byte rules (checksum,
 * 2/3/4-character encoding), the reply to each command, the scan messages,
 * the TCP server (loopback only, faults), and MRPT's own CHokuyoURG driver
 * reading it. Expected bytes are worked out by hand from the SCIP 2.0
 * rules, never taken from the emulator. */
#include <gbaram_scip/ScanFeed.h>
#include <gbaram_scip/ScipCodec.h>
#include <gbaram_scip/ScipEmulator.h>
#include <gbaram_scip/ScipResponder.h>
#include <gbaram_apps/live/RawlogRecorder.h>
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/hwdrivers/CHokuyoURG.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>

#include <TestData.h>

#include "LiveRig.h"

using namespace gbaram_scip;
using namespace std::chrono_literals;

namespace
{
std::vector<std::string> lines(const std::string& s)
{
	std::vector<std::string> out;
	std::size_t a = 0, b;
	while ((b = s.find('\n', a)) != std::string::npos)
	{
		out.push_back(s.substr(a, b - a));
		a = b + 1;
	}
	return out;
}

/** A raw TCP client for the server tests. */
struct Client
{
	int fd = -1;
	explicit Client(uint16_t port)
	{
		fd = ::socket(AF_INET, SOCK_STREAM, 0);
		sockaddr_in a{};
		a.sin_family = AF_INET;
		a.sin_port = htons(port);
		a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
		if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0)
		{
			::close(fd);
			fd = -1;
		}
	}
	~Client()
	{
		if (fd >= 0) ::close(fd);
	}
	void send(const std::string& s) const { ASSERT_EQ(::send(fd, s.data(), s.size(), 0), static_cast<ssize_t>(s.size())); }
	/** Reads for `t` (or until EOF); eof set when the peer closed. */
	std::string read(std::chrono::milliseconds t, bool* eof = nullptr) const
	{
		std::string out;
		const auto end = std::chrono::steady_clock::now() + t;
		while (std::chrono::steady_clock::now() < end)
		{
			pollfd p{fd, POLLIN, 0};
			if (::poll(&p, 1, 10) <= 0) continue;
			char buf[4096];
			const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
			if (n <= 0)
			{
				if (eof) *eof = true;
				break;
			}
			out.append(buf, static_cast<std::size_t>(n));
		}
		return out;
	}
};

ScipScan rampScan(const ScipDeviceInfo& d)
{
	ScipScan s;
	for (uint32_t i = 0; i < d.steps(); i++) s.ranges_mm.push_back(100 + 7 * i);
	s.timestamp_ms = 123456;
	return s;
}
}  // namespace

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
	EXPECT_EQ(encode(262143, 3), "ooo");	// 63 = 0x3F -> 'o'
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
	const char* expected[] = {"MODL:UTM-30LX", "DMIN:23", "DMAX:30000", "ARES:1440",
		"AMIN:0", "AMAX:1080", "AFRT:540", "SCAN:2400"};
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
	EXPECT_EQ(lines(r.handle("GD00000024", s))[1].substr(0, 2), "0A");  // too short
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
	EXPECT_EQ(v, (std::vector<uint32_t>{4235, 1, 1, 1, 1000}));	// 10 mm < DMIN, 35 m > DMAX: no echo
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
			s.aperture = static_cast<float>(M_PI);  // 181 beams over 180 deg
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

// ---------------------------------------------------------------- server
TEST(ScipEmulator, ListensOnLoopbackOnly)
{
	ScipEmulator emu(EmulatorOptions{}, {});
	emu.start();
	// /proc/net/tcp: local address of our listening socket (state 0A)
	std::ifstream f("/proc/net/tcp");
	std::string l;
	bool found = false;
	char port[8];
	std::snprintf(port, sizeof port, ":%04X", emu.port());
	while (std::getline(f, l))
	{
		std::istringstream in(l);
		std::string sl, local, remote, st;
		in >> sl >> local >> remote >> st;
		if (st == "0A" && local.size() > 8 && local.substr(8) == port)
		{
			found = true;
			EXPECT_EQ(local.substr(0, 8), "0100007F") << "listening on " << local;
		}
	}
	if (!found) GTEST_SKIP() << "/proc/net/tcp does not list the socket (no procfs?)";
}

TEST(ScipEmulator, AnswersOverTcpAndStreamsAtItsRate)
{
	ScipDeviceInfo d = gbaram_test::smallDevice(25);
	EmulatorOptions o;
	o.device = d;
	o.rate_hz = 50;
	ScipEmulator emu(o, std::vector<std::vector<uint32_t>>(20, rampScan(d).ranges_mm));
	emu.start();
	Client c(emu.port());
	ASSERT_GE(c.fd, 0);
	c.send("VV\n");
	EXPECT_EQ(c.read(200ms).rfind("VV\n00P\nVEND:", 0), 0u);
	c.send("MD0000002401000\n");
	const auto t0 = std::chrono::steady_clock::now();
	const std::string got = c.read(500ms);
	const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
	std::size_t n = 0;
	for (std::size_t p = 0; (p = got.find("99b\n", p)) != std::string::npos; p++) n++;
	// 20 scans at 50 Hz take 0.4 s: all sent within the 0.5 s read
	EXPECT_EQ(n, 20u) << "in " << s << " s";
	EXPECT_TRUE(emu.stats().finished);
	EXPECT_EQ(emu.stats().command_log, (std::vector<std::string>{"VV", "MD0000002401000"}));
}

TEST(ScipEmulator, FaultsOnTheWire)
{
	ScipDeviceInfo d = gbaram_test::smallDevice(25);
	EmulatorOptions o;
	o.device = d;
	o.rate_hz = 100;
	o.loop = true;
	ScipEmulator emu(o, std::vector<std::vector<uint32_t>>(5, rampScan(d).ranges_mm));
	emu.start();
	Client c(emu.port());
	ASSERT_GE(c.fd, 0);
	c.send("MD0000002401000\n");
	c.read(100ms);
	const std::string good = "MD0000002401000\n99b\n";
	auto oneScan = [&] {
		const std::string s = c.read(60ms);
		const auto a = s.find(good);
		const auto b = s.find("\n\n", a);
		return (a == std::string::npos || b == std::string::npos) ? std::string() : s.substr(a, b + 2 - a);
	};
	const std::string normal = oneScan();
	ASSERT_FALSE(normal.empty());
	const auto nl = lines(normal);	// echo, status, time, 2 data lines, empty
	ASSERT_EQ(nl.size(), 6u);

	emu.inject(Fault::ShortScan, 1);
	auto sl = lines(oneScan());
	EXPECT_EQ(sl.size(), 5u) << "one data line fewer";

	emu.inject(Fault::ChecksumError, 1);
	auto cl = lines(oneScan());
	ASSERT_EQ(cl.size(), 6u);
	EXPECT_NE(cl[3].back(), checksum(cl[3].substr(0, cl[3].size() - 1)));
	EXPECT_EQ(cl[4], nl[4]);

	emu.inject(Fault::Garbage, 40);
	const std::string g = c.read(60ms);
	EXPECT_GT(g.size(), normal.size() * 6 / 10 + 40);  // the garbage is in the stream

	emu.inject(Fault::Stall, 0.3);
	std::this_thread::sleep_for(20ms);
	c.read(20ms);  // what was on its way
	EXPECT_TRUE(c.read(200ms).empty()) << "nothing during a stall";
	EXPECT_FALSE(c.read(300ms).empty()) << "scans again after it";

	emu.inject(Fault::Disconnect, 0.5);
	bool eof = false;
	c.read(200ms, &eof);
	EXPECT_TRUE(eof);
	Client refused(emu.port());
	EXPECT_LT(refused.fd, 0) << "connections refused while down";
	std::this_thread::sleep_for(400ms);
	EXPECT_TRUE(gbaram_test::waitFor([&] { return Client(emu.port()).fd >= 0; }, 2000ms))
		<< "listening again after the outage";
	EXPECT_EQ(emu.stats().faults_injected, 5u);
}

// ---------------------------------------------------------------- CHokuyoURG
TEST(ScipEmulator, MrptCHokuyoURGReadsItsScans)
{
	ScipDeviceInfo d = gbaram_test::smallDevice(181);
	EmulatorOptions o;
	o.device = d;
	o.rate_hz = 40;
	std::vector<std::vector<uint32_t>> scans;
	for (uint32_t k = 0; k < 200; k++)
	{
		std::vector<uint32_t> r;
		for (uint32_t i = 0; i < d.steps(); i++) r.push_back(i == 7 ? 1 : 1000 + 10 * i + k);
		scans.push_back(r);
	}
	ScipEmulator emu(o, scans);
	emu.start();
	mrpt::config::CConfigFileMemory ini;
	ini.write("L", "IP_DIR", "127.0.0.1");
	ini.write("L", "PORT_DIR", static_cast<int>(emu.port()));
	auto sensor = mrpt::hwdrivers::CGenericSensor::createSensorPtr("CHokuyoURG");
	ASSERT_TRUE(sensor);
	dynamic_cast<mrpt::system::COutputLogger&>(*sensor).logging_enable_console_output = false;
	sensor->loadConfig(ini, "L");
	sensor->initialize();
	std::vector<mrpt::obs::CObservation2DRangeScan::Ptr> got;
	gbaram_test::waitFor([&] {
		sensor->doProcess();
		for (auto& kv : sensor->getObservations())
			if (auto s = std::dynamic_pointer_cast<mrpt::obs::CObservation2DRangeScan>(kv.second)) got.push_back(s);
		return got.size() >= 20;
	}, 5000ms);
	ASSERT_GE(got.size(), 20u);
	const auto& log = emu.stats().command_log;
	// The driver's start-up sequence (MRPT 2.5 CHokuyoURG::turnOn over TCP)
	const std::vector<std::string> expected = {"QT", "QT", "SCIP2.0", "BM", "HS0", "PP", "VV", "MD0000018001000"};
	ASSERT_GE(log.size(), expected.size());
	EXPECT_EQ(std::vector<std::string>(log.begin(), log.begin() + 8), expected);
	const auto& s = *got[5];
	ASSERT_EQ(s.getScanSize(), d.steps());
	EXPECT_TRUE(s.rightToLeft);
	EXPECT_NEAR(s.aperture, d.driverAperture(), 1e-5);
	EXPECT_NEAR(s.maxRange, 30.0, 1e-5);
	EXPECT_FALSE(s.getScanRangeValidity(7));  // error code 1 -> invalid
	// scan k (0-based, in order) has ranges 1000 + 10 i + k mm
	for (std::size_t i : {0, 50, 180}) EXPECT_NEAR(s.getScanRange(i), (1000 + 10 * i + 5) * 0.001, 1e-6);
}

// A finding about MRPT 2.5's driver, kept as a test so that a change in
// MRPT shows up: CHokuyoURG does not verify the SCIP line checksums. A data
// byte corrupted on the wire (stale checksum) reaches the application as a
// wrong range, with no error.
TEST(ScipEmulator, MrptCHokuyoURGDoesNotCheckChecksums)
{
	ScipDeviceInfo d = gbaram_test::smallDevice(181);
	EmulatorOptions o;
	o.device = d;
	o.rate_hz = 40;
	ScipEmulator emu(o, std::vector<std::vector<uint32_t>>(400, std::vector<uint32_t>(d.steps(), 2000)));
	emu.start();
	mrpt::config::CConfigFileMemory ini;
	ini.write("L", "IP_DIR", "127.0.0.1");
	ini.write("L", "PORT_DIR", static_cast<int>(emu.port()));
	auto sensor = mrpt::hwdrivers::CGenericSensor::createSensorPtr("CHokuyoURG");
	dynamic_cast<mrpt::system::COutputLogger&>(*sensor).logging_enable_console_output = false;
	sensor->loadConfig(ini, "L");
	sensor->initialize();
	std::size_t n = 0, corrupted = 0;
	bool injected = false;
	gbaram_test::waitFor([&] {
		sensor->doProcess();
		for (auto& kv : sensor->getObservations())
			if (auto s = std::dynamic_pointer_cast<mrpt::obs::CObservation2DRangeScan>(kv.second))
			{
				n++;
				// the first data byte carries the top 6 bits of beam 0: +1 -> +4096 mm
				if (std::abs(s->getScanRange(0) - 6.096f) < 1e-4f) corrupted++;
			}
		if (n >= 10 && !injected)
		{
			emu.inject(Fault::ChecksumError, 1);
			injected = true;
		}
		return n >= 30;
	}, 5000ms);
	EXPECT_GE(n, 30u);
	EXPECT_EQ(corrupted, 1u) << "the corrupted scan was delivered as valid data";
}
