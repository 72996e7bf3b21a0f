/* The SCIP 2.0 emulator (tools/scip-emulator) as a TCP server: loopback
 * only, its rate, the faults it injects on the wire, and MRPT's own
 * CHokuyoURG driver reading it. The protocol without a socket:
 * test_scip_protocol.cpp. */
#include <gbaram_scip/ScipCodec.h>
#include <gbaram_scip/ScipEmulator.h>
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/hwdrivers/CHokuyoURG.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>

#include "LiveRig.h"

using namespace gbaram_scip;
using namespace std::chrono_literals;
using gbaram_test::lines;
using gbaram_test::rampScan;

namespace
{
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
	void send(const std::string& s) const
	{
		ASSERT_EQ(::send(fd, s.data(), s.size(), 0), static_cast<ssize_t>(s.size()));
	}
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
}  // namespace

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

namespace
{
/** A started emulator of a small device (25 steps) that loops five ramp
 * scans at `rate_hz`: the set-up of the fault tests. */
std::unique_ptr<ScipEmulator> loopingEmulator(double rate_hz)
{
	EmulatorOptions o;
	o.device = gbaram_test::smallDevice(25);
	o.rate_hz = rate_hz;
	o.loop = true;
	auto emu = std::make_unique<ScipEmulator>(
		o, std::vector<std::vector<uint32_t>>(5, rampScan(o.device).ranges_mm));
	emu->start();
	return emu;
}

}  // namespace

TEST(ScipEmulator, FaultsOnTheWire)
{
	const auto running = loopingEmulator(100);
	ScipEmulator& emu = *running;
	Client c(emu.port());
	ASSERT_GE(c.fd, 0);
	c.send("MD0000002401000\n");
	c.read(100ms);
	const std::string good = "MD0000002401000\n99b\n";
	auto oneScan = [&] {
		const std::string s = c.read(60ms);
		const auto a = s.find(good);
		const auto b = s.find("\n\n", a);
		return (a == std::string::npos || b == std::string::npos) ? std::string()
																  : s.substr(a, b + 2 - a);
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

namespace
{
/** A send with MSG_NOSIGNAL: -1 and errno when the link is closed. */
ssize_t trySend(int fd, const std::string& s)
{
	return ::send(fd, s.data(), s.size(), MSG_NOSIGNAL);
}

bool linkClosedErrno()
{
	return errno == EPIPE || errno == ECONNRESET;
}
}  // namespace

TEST(ScipEmulator, ClosesTheLinkInTheMiddleOfAWrite)
{
	EXPECT_EQ(parseFault("cut"), Fault::Cut);
	EXPECT_EQ(parseFault("hangup"), Fault::Hangup);
	EXPECT_EQ(parseAtEnd("reset"), AtEnd::Reset);
	EXPECT_THROW(parseAtEnd("later"), std::invalid_argument);
	const auto running = loopingEmulator(50);
	ScipEmulator& emu = *running;
	{
		// Cut: half a scan, then a reset; the client's next write fails.
		Client c(emu.port());
		ASSERT_GE(c.fd, 0);
		c.send("MD0000002401000\n");
		c.read(100ms);
		emu.inject(Fault::Cut, 0);
		bool eof = false;
		const std::string tail = c.read(300ms, &eof);
		EXPECT_TRUE(eof);
		EXPECT_NE(tail.substr(tail.size() < 2 ? 0 : tail.size() - 2), "\n\n") << "a scan cut";
		EXPECT_EQ(trySend(c.fd, "QT\n"), -1);
		EXPECT_TRUE(linkClosedErrno()) << std::strerror(errno);
		EXPECT_EQ(emu.stats().resets, 1u);
	}
	{
		// Hangup: this connection closes; the next one answers a command,
		// then resets before the client's next command.
		Client c(emu.port());
		ASSERT_GE(c.fd, 0);
		c.read(50ms);
		emu.inject(Fault::Hangup, 1);
		bool eof = false;
		c.read(300ms, &eof);
		EXPECT_TRUE(eof);
		Client again(emu.port());
		ASSERT_GE(again.fd, 0);
		again.send("QT\n");
		EXPECT_EQ(again.read(300ms, &eof), "QT\n00P\n\n") << "answered first";
		const bool failed = trySend(again.fd, "VV\n") < 0 || trySend(again.fd, "VV\n") < 0;
		EXPECT_TRUE(failed) << "the next command hits a reset link";
		EXPECT_TRUE(linkClosedErrno()) << std::strerror(errno);
		EXPECT_EQ(emu.stats().resets, 2u);
	}
}

TEST(ScipEmulator, AtTheEndOfItsListResetsEveryLink)
{
	ScipDeviceInfo d = gbaram_test::smallDevice(25);
	EmulatorOptions o;
	o.device = d;
	o.rate_hz = 100;
	o.at_end = AtEnd::Reset;
	ScipEmulator emu(o, std::vector<std::vector<uint32_t>>(3, rampScan(d).ranges_mm));
	emu.start();
	Client c(emu.port());
	ASSERT_GE(c.fd, 0);
	c.send("MD0000002401000\n");
	bool eof = false;
	c.read(500ms, &eof);
	EXPECT_TRUE(eof) << "reset after the last scan";
	EXPECT_TRUE(emu.stats().finished);
	EXPECT_EQ(emu.stats().scans_sent, 3u);
	for (int k = 0; k < 2; k++)
	{
		Client later(emu.port());
		ASSERT_GE(later.fd, 0);
		later.send("VV\n");
		bool closed = false;
		EXPECT_NE(later.read(300ms, &closed).find("VV\n00P\n"), std::string::npos);
		EXPECT_TRUE(closed);
		const bool failed = trySend(later.fd, "VV\n") < 0 || trySend(later.fd, "VV\n") < 0;
		EXPECT_TRUE(failed) << "connection " << k;
	}
	EXPECT_EQ(emu.stats().resets, 3u);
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
	gbaram_test::waitFor(
		[&] {
		sensor->doProcess();
		for (auto& kv : sensor->getObservations())
			if (auto s = std::dynamic_pointer_cast<mrpt::obs::CObservation2DRangeScan>(kv.second))
				got.push_back(s);
		return got.size() >= 20;
		},
		5000ms);
	ASSERT_GE(got.size(), 20u);
	const auto& log = emu.stats().command_log;
	// The driver's start-up sequence (MRPT 2.5 CHokuyoURG::turnOn over TCP)
	const std::vector<std::string> expected = {"QT",  "QT", "SCIP2.0", "BM",
											   "HS0", "PP", "VV",	   "MD0000018001000"};
	ASSERT_GE(log.size(), expected.size());
	EXPECT_EQ(std::vector<std::string>(log.begin(), log.begin() + 8), expected);
	const auto& s = *got[5];
	ASSERT_EQ(s.getScanSize(), d.steps());
	EXPECT_TRUE(s.rightToLeft);
	EXPECT_NEAR(s.aperture, d.driverAperture(), 1e-5);
	EXPECT_NEAR(s.maxRange, 30.0, 1e-5);
	EXPECT_FALSE(s.getScanRangeValidity(7));  // error code 1 -> invalid
	// scan k (0-based, in order) has ranges 1000 + 10 i + k mm
	for (std::size_t i : {0, 50, 180})
		EXPECT_NEAR(s.getScanRange(i), (1000 + 10 * i + 5) * 0.001, 1e-6);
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
	ScipEmulator emu(
		o, std::vector<std::vector<uint32_t>>(400, std::vector<uint32_t>(d.steps(), 2000)));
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
	gbaram_test::waitFor(
		[&] {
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
		},
		5000ms);
	EXPECT_GE(n, 30u);
	EXPECT_EQ(corrupted, 1u) << "the corrupted scan was delivered as valid data";
}
