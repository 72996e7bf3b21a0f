/* gbaram-slam-live (the real program) when the laser's TCP link closes
 * while MRPT's CHokuyoURG writes to it: the emulator resets the connection
 * halfway through a scan (cut), right after reading a command (hangup), or
 * at the end of its stream (close, reset). The driver's next write hits a
 * closed socket; with SIGPIPE at its default the program died there (exit
 * 141, no final map). It must report the link loss, reconnect, keep
 * mapping, and on SIGINT exit 0 with a complete map folder. */
#include <MapFiles.h>
#include <gbaram_apps/io/HybridMap.h>
#include <gbaram_apps/io/RawlogScanSource.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <TestData.h>
#include <signal.h>

#include <algorithm>
#include <filesystem>
#include <thread>

#include "LiveRig.h"

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using gbaram_scip::AtEnd;
using gbaram_scip::EmulatorOptions;
using gbaram_scip::Fault;
using gbaram_scip::ScipEmulator;

namespace
{
struct LinkCase
{
	const char* name;
	AtEnd at_end;
	bool inject;  //!< inject `fault` after 100 scans (else: the end of the list)
	Fault fault;
	double value;
	std::size_t resets;	 //!< resets (or closes) to wait for before SIGINT
};

void PrintTo(const LinkCase& c, std::ostream* os)
{
	*os << c.name;
}

struct TempDir
{
	fs::path dir = gbaram_test::makeTempDir("linkdrop");
	~TempDir()
	{
		std::error_code ec;
		fs::remove_all(dir, ec);
	}
};

std::size_t rawlogEntries(const fs::path& f)
{
	gbaram_apps::RawlogScanSource src(f.string());
	gbaram_apps::ScanRecord rec;
	std::size_t n = 0;
	while (src.next(rec)) n++;
	return n;
}
}  // namespace

class LiveLinkDrop : public ::testing::TestWithParam<LinkCase>
{
};

TEST_P(LiveLinkDrop, ReconnectsKeepsMappingAndWritesTheFinalMap)
{
	const LinkCase c = GetParam();
	const auto dev = gbaram_test::smallDevice(181);
	static const auto log = gbaram_test::corridorLog(dev, 60, 0.5, 10.0);
	EmulatorOptions o;
	o.device = dev;
	o.rate_hz = 40;
	o.at_end = c.at_end;
	auto scans = log.scans;
	if (!c.inject) scans.resize(150);  // a short stream: its end comes soon
	ScipEmulator emu(o, scans);
	emu.start();
	TempDir t;
	const std::string ini = (t.dir / "live.ini").string();
	gbaram_test::writeFile(
		ini,
		gbaram_test::liveIni(
			emu.port(), "save_period_s = 0\nreconnect_backoff_max_s = 1\nstop_timeout_s = 2\n"));
	const fs::path out = t.dir / "out", logFile = t.dir / "log.txt";
	const int pid = gbaram_test::spawn(
		{gbaram_test::binary("apps/gbaram-slam-live"), ini, "--out", out.string(), "--quiet"},
		logFile.string());
	ASSERT_GT(pid, 0);
	auto alive = [&] { return ::kill(pid, 0) == 0; };
	ASSERT_TRUE(gbaram_test::waitFor([&] { return emu.stats().scans_sent >= 100; }, 30s))
		<< gbaram_test::readFile(logFile.string());
	const std::size_t atFault = emu.stats().scans_sent;
	if (c.inject) emu.inject(c.fault, c.value);
	const bool faulted = gbaram_test::waitFor(
		[&] {
		const auto st = emu.stats();
		return st.resets + (c.at_end == AtEnd::Close ? st.connections - 1 : 0) >= c.resets;
		},
		30s);
	EXPECT_TRUE(faulted) << "the emulator never closed the link: resets " << emu.stats().resets;
	if (c.inject)  // mapping goes on after the reconnection
		EXPECT_TRUE(gbaram_test::waitFor(
			[&] { return emu.stats().scans_sent >= atFault + 80 || !alive(); }, 30s));
	else
		std::this_thread::sleep_for(1500ms);  // more reconnections onto a closing link
	::kill(pid, SIGINT);
	const int rc = gbaram_test::waitChild(pid, 30s);
	const std::string text = gbaram_test::readFile(logFile.string());
	ASSERT_EQ(rc, 0) << "141 = killed by SIGPIPE\n" << text;

	const auto map = gbaram_apps::loadHybridMap(out.string());	// throws if incomplete
	const std::size_t n = rawlogEntries(out / "session.rawlog");
	// Every received scan was mapped, but those between a gap of more than
	// [GBARAM] relocalize_after_gap_s and the re-localization after it.
	const auto json = nlohmann::json::parse(gbaram_test::readFile((out / "live.json").string()));
	const std::size_t unposed = json.at("gap_relocalization").at("unposed_scans");
	EXPECT_EQ(map.trajectory.size() + unposed, n) << "every received scan was mapped";
	EXPECT_LT(unposed, 40u) << "found again within 1 s of scans";
	EXPECT_GE(n, c.inject ? atFault + 60 : 140u) << "scans from after the reconnection";
	for (const char* f : {"summary.json", "live.json", "map.simplemap", "hybrid.png", "config.ini"})
		EXPECT_EQ(gbaram_test::mapFileProblem(out / f), "") << f;
	const std::string live = gbaram_test::readFile((out / "live.json").string());
	bool reported = false;
	for (const char* m : {"link down", "closed while the driver was writing", "lost; the driver"})
		reported = reported || live.find(m) != std::string::npos;
	EXPECT_TRUE(reported) << "the link loss is reported\n" << live;
}

INSTANTIATE_TEST_SUITE_P(
	Drops, LiveLinkDrop,
	::testing::Values(
		LinkCase{"cut_3s", AtEnd::Idle, true, Fault::Cut, 3.0, 1},
		LinkCase{"cut", AtEnd::Idle, true, Fault::Cut, 0.0, 1},
		LinkCase{"hangup", AtEnd::Idle, true, Fault::Hangup, 3, 3},
		LinkCase{"end_reset", AtEnd::Reset, false, Fault::Cut, 0, 3},
		LinkCase{"end_close", AtEnd::Close, false, Fault::Cut, 0, 3}),
	[](const auto& tpi) { return std::string(tpi.param.name); });

TEST(LiveOutputFolder, UnwritableFolderFailsBeforeTheSensorStarts)
{
	EmulatorOptions o;
	o.device = gbaram_test::smallDevice(181);
	ScipEmulator emu(o, gbaram_test::corridorLog(o.device, 2, 0.5, 10.0).scans);
	emu.start();
	TempDir t;
	const std::string ini = (t.dir / "live.ini").string(), file = (t.dir / "file").string();
	gbaram_test::writeFile(ini, gbaram_test::liveIni(emu.port()));
	gbaram_test::writeFile(file, "x");
	const std::string out = file + "/sub", log = (t.dir / "log.txt").string();
	const int pid = gbaram_test::spawn(
		{gbaram_test::binary("apps/gbaram-slam-live"), ini, "--out", out, "--quiet"}, log);
	EXPECT_EQ(gbaram_test::waitChild(pid, 30s), 1);
	const std::string text = gbaram_test::readFile(log);
	EXPECT_EQ(
		text.rfind("gbaram-slam-live: error: output folder '" + out + "': cannot create it: ", 0),
		0u)
		<< text;
	EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
	EXPECT_EQ(emu.stats().connections, 0u) << "the laser was never contacted";
}
