/* session.rawlog when the disk fills (RLIMIT_FSIZE, FileSizeLimit.h: the
 * kernel fails the writes past a size, as ENOSPC does): the recorder stops
 * at the first failed write, the file reads back up to its last complete
 * entry, and gbaram-slam-live (the real program) warns once, keeps mapping
 * and writes its final map. */
#include <FileSizeLimit.h>
#include <MapFiles.h>
#include <gbaram_apps/io/HybridMap.h>
#include <gbaram_apps/io/RawlogScanSource.h>
#include <gbaram_apps/live/RawlogRecorder.h>
#include <gtest/gtest.h>

#include <TestData.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <filesystem>

#include "LiveRig.h"

namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace
{
struct TempDir
{
	fs::path dir = gbaram_test::makeTempDir("recorder");
	~TempDir()
	{
		std::error_code ec;
		fs::remove_all(dir, ec);
	}
};

mrpt::obs::CObservation2DRangeScan scan(int k)
{
	mrpt::obs::CObservation2DRangeScan s;
	s.aperture = static_cast<float>(M_PI);
	s.maxRange = 20;
	s.resizeScan(181);
	for (std::size_t i = 0; i < 181; i++)
	{
		s.setScanRange(i, 1.0f + 0.01f * static_cast<float>(i + k));
		s.setScanRangeValidity(i, true);
	}
	return s;
}

/** The scans in `f`, and whether it ended inside an entry; `ours`: the
 * scans of scan(0), scan(1)... in order. */
std::size_t readBack(const fs::path& f, bool& truncated, bool ours)
{
	gbaram_apps::RawlogScanSource src(f.string());
	gbaram_apps::ScanRecord rec;
	std::size_t n = 0;
	while (src.next(rec))
	{
		const float expected = 1.0f + 0.01f * static_cast<float>(n);
		if (ours)
		{
			EXPECT_NEAR(rec.scan->getScanRange(0), expected, 1e-6) << "entry " << n;
		}
		n++;
	}
	truncated = src.stats().truncated;
	return n;
}
}  // namespace

TEST(RawlogRecorder, StopsAtTheFirstFailedWriteAndEndsOnACompleteEntry)
{
	TempDir t;
	const fs::path f = t.dir / "session.rawlog";
	std::size_t ok = 0;
	bool stoppedOnce = false;
	{
		gbaram_apps::RawlogRecorder rec(f.string(), 0.0);  // sync at every entry
		const std::size_t one = [&] {
			gbaram_apps::RawlogRecorder probe((t.dir / "one").string());
			probe.append(scan(0));
			return static_cast<std::size_t>(fs::file_size(t.dir / "one"));
		}();
		gbaram_test::FileSizeLimit full(10 * one + one / 2);  // room for 10.5 entries
		for (int k = 0; k < 20; k++)
		{
			const bool r = rec.append(scan(k));
			if (r) ok++;
			if (!r && !stoppedOnce)
			{
				stoppedOnce = true;
				EXPECT_EQ(
					rec.error().rfind(f.string() + ": write failed after 10 entries: ", 0), 0u)
					<< rec.error();
			}
			EXPECT_EQ(r, k < 10) << k;
		}
		EXPECT_TRUE(rec.stopped());
		EXPECT_EQ(rec.count(), 10u);
		rec.sync();	 // nothing more
		EXPECT_EQ(fs::file_size(f), 10 * one) << "cut back to the last complete entry";
	}
	EXPECT_EQ(ok, 10u);
	bool truncated = true;
	EXPECT_EQ(readBack(f, truncated, true), 10u);
	EXPECT_FALSE(truncated) << "the partial 11th entry was removed";
}

TEST(RawlogRecorder, LiveProgramWarnsOnceKeepsMappingAndWritesTheMap)
{
	const auto dev = gbaram_test::smallDevice(181);
	// 600 scans over a short stretch: a small map, a long rawlog.
	const auto log = gbaram_test::corridorLog(dev, 60, 0.25, 10.0);
	gbaram_scip::EmulatorOptions o;
	o.device = dev;
	o.rate_hz = 60;
	gbaram_scip::ScipEmulator emu(o, log.scans);
	emu.start();
	TempDir t;
	const std::string ini = (t.dir / "live.ini").string();
	gbaram_test::writeFile(ini, gbaram_test::liveIni(emu.port(), "save_period_s = 0\n"));
	const fs::path out = t.dir / "out", logFile = t.dir / "log.txt";
	// No file may grow past 450 kB: the map files fit (the largest,
	// map.pgm, is ~340 kB), the rawlog (~1.1 kB a scan) fills up after ~400
	// of the 600 scans.
	pid_t pid;
	{
		gbaram_test::FileSizeLimit full(450000);  // inherited by the child
		pid = gbaram_test::spawn(
			{gbaram_test::binary("apps/gbaram-slam-live"), ini, "--out", out.string(), "--quiet"},
			logFile.string());
	}
	ASSERT_GT(pid, 0);
	EXPECT_TRUE(gbaram_test::waitFor([&] { return emu.stats().finished; }, 60s));
	std::this_thread::sleep_for(500ms);
	::kill(pid, SIGINT);
	const int rc = gbaram_test::waitChild(pid, 30s);
	const std::string text = gbaram_test::readFile(logFile.string());
	ASSERT_EQ(rc, 0) << text;
	std::size_t warnings = 0;
	for (auto p = text.find("recording stopped"); p != std::string::npos;
		 p = text.find("recording stopped", p + 1))
		warnings++;
	EXPECT_EQ(warnings, 1u) << text;
	EXPECT_NE(
		text.find((out / "session.rawlog").string() + ": write failed after "), std::string::npos)
		<< text;
	bool truncated = true;
	const std::size_t recorded = readBack(out / "session.rawlog", truncated, false);
	EXPECT_FALSE(truncated);
	EXPECT_GE(recorded, 50u);
	const auto map = gbaram_apps::loadHybridMap(out.string());
	EXPECT_GE(map.trajectory.size(), recorded + 100) << "mapping went on after the recording";
	EXPECT_EQ(gbaram_test::mapFileProblem(out / "summary.json"), "");
	EXPECT_NE(
		gbaram_test::readFile((out / "live.json").string()).find("recording stopped"),
		std::string::npos);
}
