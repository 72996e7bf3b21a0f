/* Bad input for the scan sources: missing, garbage, empty of scans,
 * malformed. Every error must be one line naming the file (and the line). */

#include <gbaram_apps/io/CarmenLogReader.h>
#include <gbaram_apps/io/RawlogScanSource.h>
#include <gbaram_apps/io/ScanSource.h>
#include <gtest/gtest.h>
#include <mrpt/io/CFileOutputStream.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/serialization/CArchive.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;
using gbaram_apps::ScanRecord;

namespace
{
struct TempDir
{
	fs::path dir;
	TempDir()
	{
		const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
		dir = fs::temp_directory_path() /
			("gbaram_bad_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
		fs::remove_all(dir);
		fs::create_directories(dir);
	}
	~TempDir()
	{
		std::error_code ec;
		fs::remove_all(dir, ec);
	}
	std::string write(const std::string& name, const std::string& text) const
	{
		const std::string p = (dir / name).string();
		std::ofstream(p, std::ios::binary) << text;
		return p;
	}
};

/** Runs f, which must throw std::runtime_error; returns its message. */
std::string errorOf(const std::function<void()>& f)
{
	try
	{
		f();
	}
	catch (const std::runtime_error& e)
	{
		return e.what();
	}
	ADD_FAILURE() << "no std::runtime_error thrown";
	return {};
}

/** Opens the file and reads it to the end. */
void readAll(const std::string& path)
{
	auto src = gbaram_apps::openScanSource(path);
	ScanRecord r;
	while (src->next(r))
	{
	}
}

std::string randomBytes(std::size_t n)
{
	std::mt19937 rng(1234);
	std::string s(n, '\0');
	for (auto& c : s) c = static_cast<char>(rng() & 0xff);
	return s;
}

const char* kScanLine =
	"ROBOTLASER1 0 -0.5 1.0 0.5 20 0.01 0 3 1 2 3 0 "
	"0 0 0 0 0 0 0 0 0 0 0 8.5 h 8.5\n";
}  // namespace

TEST(BadInput, MissingFile)
{
	TempDir tmp;
	for (const std::string name : {"nope.clf", "nope.rawlog", "nope.dat"})
	{
		const std::string p = (tmp.dir / name).string();
		EXPECT_EQ(errorOf([&] { readAll(p); }), "cannot open '" + p + "': no such file");
	}
	const std::string p = (tmp.dir / "x").string();
	EXPECT_EQ(
		errorOf([&] { gbaram_apps::CarmenLogReader r(p); }),
		"cannot open '" + p + "': no such file");
	EXPECT_EQ(
		errorOf([&] { gbaram_apps::RawlogScanSource r(p); }),
		"cannot open '" + p + "': no such file");
	// A folder is not a file either.
	EXPECT_EQ(
		errorOf([&] { readAll(tmp.dir.string()); }),
		"cannot open '" + tmp.dir.string() + "': no such file");
}

TEST(BadInput, GarbageIsNotALog)
{
	TempDir tmp;
	const std::string bytes = randomBytes(100000);
	for (const std::string name : {"g.bin", "g.clf", "g.rawlog", "g.clf.gz"})
	{
		const std::string p = tmp.write(name, bytes);
		const std::string msg = errorOf([&] { readAll(p); });
		EXPECT_EQ(msg.rfind(p + ": not a CARMEN log or rawlog", 0), 0u) << msg;
		EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
	}
	// Text that is not CARMEN.
	for (const std::string name : {"t.txt", "t.clf", "t.rawlog"})
	{
		const std::string p = tmp.write(name, "hello world\nthis is text\n");
		const std::string msg = errorOf([&] { readAll(p); });
		EXPECT_EQ(msg.rfind(p + ": not a CARMEN log or rawlog", 0), 0u) << msg;
		EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
	}
}

TEST(BadInput, ContentSniffingWithoutExtension)
{
	TempDir tmp;
	const std::string p = tmp.write("log.txt", std::string("# hi\n") + kScanLine);
	auto src = gbaram_apps::openScanSource(p);
	EXPECT_NE(src->describe().find("CARMEN"), std::string::npos);
	ScanRecord r;
	EXPECT_TRUE(src->next(r));
	EXPECT_EQ(
		errorOf([&] { readAll(tmp.write("empty", "")); }),
		(tmp.dir / "empty").string() + ": empty file");
}

TEST(BadInput, CarmenLogWithoutScans)
{
	TempDir tmp;
	const std::string p = tmp.write(
		"odom_only.clf",
		"# no lasers here\nODOM 0 0 0 0 0 0 1.0 h 1.0\n"
		"ODOM 0.1 0 0 0 0 0 2.0 h 2.0\n");
	EXPECT_EQ(errorOf([&] { readAll(p); }), p + ": no laser scans found");
	const std::string e = tmp.write("empty.clf", "");
	EXPECT_EQ(errorOf([&] { readAll(e); }), e + ": no laser scans found");
}

TEST(BadInput, RawlogWithoutScans)
{
	TempDir tmp;
	const std::string p = (tmp.dir / "odo.rawlog").string();
	{
		mrpt::io::CFileOutputStream f(p);
		auto a = mrpt::serialization::archiveFrom(f);
		for (int i = 0; i < 3; ++i)
		{
			auto o = mrpt::obs::CObservationOdometry::Create();
			o->odometry = mrpt::poses::CPose2D(i, 0, 0);
			a << *o;
		}
	}
	EXPECT_EQ(errorOf([&] { readAll(p); }), p + ": no 2D laser scans (label '')");
	const std::string ro = "/usr/share/mrpt/datasets/RO-SLAM_demo.rawlog";
	if (fs::exists(ro))	 // beacon ranges only
	{
		EXPECT_EQ(errorOf([&] { readAll(ro); }), ro + ": no 2D laser scans (label '')");
	}
}

TEST(BadInput, MalformedMiddleLineNamesFileAndLine)
{
	TempDir tmp;
	// Line 3: a range that is not a number.
	std::string bad = kScanLine;
	bad.replace(bad.find(" 1 2 3 "), 7, " 1 x 3 ");
	const std::string p1 = tmp.write("nan.clf", std::string("# c\n") + kScanLine + bad + kScanLine);
	EXPECT_EQ(
		errorOf([&] { readAll(p1); }),
		p1 + ":3: ROBOTLASER1: field 10 (range 1) is not a number: 'x'");

	// Line 2: a missing field (wrong count).
	std::string shortLine = kScanLine;
	shortLine.replace(shortLine.find(" 8.5 h"), 4, "");
	const std::string p2 = tmp.write("short.clf", kScanLine + shortLine + kScanLine);
	const std::string m2 = errorOf([&] { readAll(p2); });
	EXPECT_EQ(m2.rfind(p2 + ":2: ROBOTLASER1: expected 27 fields", 0), 0u) << m2;

	// A malformed ODOM in the middle.
	const std::string p3 = tmp.write(
		"odom.clf", std::string(kScanLine) + "ODOM 0 0 zz 0 0 0 1 h 1\n" + kScanLine);
	EXPECT_EQ(
		errorOf([&] { readAll(p3); }), p3 + ":2: ODOM: field 3 (theta) is not a number: 'zz'");

	// Not a message at all, in the middle.
	const std::string p4 = tmp.write("junk.clf", std::string(kScanLine) + "12 34 56\n" + kScanLine);
	EXPECT_EQ(errorOf([&] { readAll(p4); }), p4 + ":2: not a CARMEN message: '12'");

	// The same malformed line as the LAST line is a truncated file.
	const std::string p5 = tmp.write("last.clf", kScanLine + bad);
	auto src = gbaram_apps::openScanSource(p5);
	ScanRecord r;
	EXPECT_TRUE(src->next(r));
	EXPECT_FALSE(src->next(r));
	EXPECT_TRUE(src->stats().truncated);
	ASSERT_EQ(src->stats().warnings.size(), 1u);
	EXPECT_NE(src->stats().warnings[0].find(p5 + ":2:"), std::string::npos);
}
