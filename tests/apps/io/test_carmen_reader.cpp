/* Tests of gbaram_apps::CarmenLogReader on crafted lines and on the Radish
 * logs. Expected values come from the text of the lines, never from the
 * reader. */

#include <TempDir.h>
#include <gbaram_apps/io/CarmenLogReader.h>
#include <gbaram_apps/io/ScanSource.h>
#include <gtest/gtest.h>
#include <mrpt/core/Clock.h>
#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/poses/CPose3D.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;
using gbaram_apps::CarmenLogReader;
using gbaram_apps::CarmenReaderOptions;
using gbaram_apps::ScanRecord;

namespace
{
using gbaram_test::TempDir;

/** Writes `text` gzip-compressed to tmp.dir / name and returns that path. */
std::string writeGz(const TempDir& tmp, const std::string& name, const std::string& text)
{
	const std::string p = tmp.path(name);
	mrpt::io::CFileGZOutputStream f(p);
	f.Write(text.data(), text.size());
	return p;
}

std::string intelPath()
{
	return gbaram_test::radishFile("intel.clf.gz");
}

// Robot at (1, 2, pi/2); laser mounted at (0.1, 0.05, 0.2) on it, so the
// laser pose in the odometry frame is (0.95, 2.1, pi/2 + 0.2).
// 5 beams from start_angle 0 by 0.25 rad: aperture 1.0, so MRPT's beam 0 at
// -0.5 must be rotated by +0.5 rad into the sensor pose.
const char* kRobotLaserLine =
	"ROBOTLASER1 0 0.0 1.0 0.25 10.0 0.02 0 5 1.5 2.5 3.5 4.5 9.5 0 "
	"0.95 2.1 1.770796326794897 1.0 2.0 1.570796326794897 0.3 0.1 0 0 0 "
	"1234567890.123456 myhost 1234567890.200000\n";
}  // namespace

TEST(CarmenReader, RobotLaser1Fields)
{
	TempDir tmp("carmen");
	const std::string file = tmp.write("a.clf", std::string("# comment\n") + kRobotLaserLine);
	CarmenLogReader r(file);
	EXPECT_EQ(r.sizeHint(), 1u);
	ScanRecord rec;
	ASSERT_TRUE(r.next(rec));
	const auto& s = *rec.scan;
	ASSERT_EQ(s.getScanSize(), 5u);
	EXPECT_EQ(s.sensorLabel, "LASER");
	EXPECT_FLOAT_EQ(s.maxRange, 10.0f);
	EXPECT_FLOAT_EQ(s.stdError, 0.02f);
	EXPECT_NEAR(s.aperture, 1.0, 1e-6);	 // (N-1) * resolution
	EXPECT_TRUE(s.rightToLeft);
	const double ranges[5] = {1.5, 2.5, 3.5, 4.5, 9.5};
	for (size_t i = 0; i < 5; ++i)
	{
		EXPECT_FLOAT_EQ(s.getScanRange(i), float(ranges[i])) << i;
		EXPECT_TRUE(s.getScanRangeValidity(i)) << i;
	}
	// Timestamp: exactly Clock::fromDouble(ipc_timestamp).
	EXPECT_EQ(s.timestamp, mrpt::Clock::fromDouble(1234567890.123456));
	EXPECT_NEAR(mrpt::Clock::toDouble(s.timestamp), 1234567890.123456, 1e-6);
	// Mounting pose (0.1, 0.05, 0.2) and the start-angle rotation of 0.5.
	EXPECT_NEAR(s.sensorPose.x(), 0.1, 1e-9);
	EXPECT_NEAR(s.sensorPose.y(), 0.05, 1e-9);
	EXPECT_NEAR(s.sensorPose.z(), 0.0, 1e-12);
	EXPECT_NEAR(s.sensorPose.yaw(), 0.2 + 0.5, 1e-6);
	// Beam i must point at start_angle + i*res in the laser frame, i.e. at
	// 0.2 + 0 + i*0.25 in the robot frame.
	for (size_t i = 0; i < 5; ++i)
		EXPECT_NEAR(s.sensorPose.yaw() + s.getScanAngle(i), 0.2 + 0.25 * double(i), 1e-6) << i;
	ASSERT_TRUE(rec.odometry.has_value());
	EXPECT_NEAR(rec.odometry->x(), 1.0, 1e-12);
	EXPECT_NEAR(rec.odometry->y(), 2.0, 1e-12);
	EXPECT_NEAR(rec.odometry->phi(), M_PI / 2, 1e-12);
	EXPECT_EQ(rec.where, file + ":2");
	EXPECT_FALSE(r.next(rec));
	EXPECT_EQ(r.stats().records_read, 1u);
	EXPECT_EQ(r.stats().skipped_records, 1u);  // the comment
	EXPECT_FALSE(r.stats().truncated);
	EXPECT_EQ(r.stats().invalid_ranges, 0u);
}

TEST(CarmenReader, RobotLaser1SymmetricHasNoYawOffset)
{
	TempDir tmp("carmen");
	// Intel's header: -1.570796 3.141593 0.017551, here with 3 beams spread
	// the same way: start -0.017551, res 0.017551.
	const std::string file = tmp.write(
		"b.clf",
		"ROBOTLASER1 0 -0.017551 0.035102 0.017551 80.000 0.01 0 3 1 2 3 0 "
		"0 0 0 0 0 0 0 0 0 0 0 5.5 h 5.5\n");
	CarmenLogReader r(file);
	ScanRecord rec;
	ASSERT_TRUE(r.next(rec));
	EXPECT_NEAR(rec.scan->aperture, 0.035102, 1e-6);
	EXPECT_EQ(rec.scan->sensorPose.yaw(), 0.0);
	EXPECT_EQ(rec.scan->sensorPose.x(), 0.0);
}

TEST(CarmenReader, RobotLaser1ClockwiseResolution)
{
	TempDir tmp("carmen");
	// Negative resolution: beams go clockwise from +0.5.
	const std::string file = tmp.write(
		"c.clf",
		"ROBOTLASER1 0 0.5 1.0 -0.5 20 0.01 0 3 1 2 3 0 "
		"0 0 0 0 0 0 0 0 0 0 0 7.25 h 7.25\n");
	CarmenLogReader r(file);
	ScanRecord rec;
	ASSERT_TRUE(r.next(rec));
	EXPECT_FALSE(rec.scan->rightToLeft);
	for (size_t i = 0; i < 3; ++i)
		EXPECT_NEAR(
			rec.scan->sensorPose.yaw() + rec.scan->getScanAngle(i), 0.5 - 0.5 * double(i), 1e-6);
}

TEST(CarmenReader, RobotLaser1WithRemissions)
{
	TempDir tmp("carmen");
	const std::string file = tmp.write(
		"d.clf",
		"ROBOTLASER1 0 -0.5 1.0 0.5 20 0.01 1 3 1 2 3 3 0.1 0.2 0.3 "
		"0 0 0 0 0 0 0 0 0 0 0 8.5 h 8.5\n");
	CarmenLogReader r(file);
	ScanRecord rec;
	ASSERT_TRUE(r.next(rec));
	ASSERT_EQ(rec.scan->getScanSize(), 3u);
	EXPECT_FLOAT_EQ(rec.scan->getScanRange(2), 3.0f);
	EXPECT_EQ(rec.scan->timestamp, mrpt::Clock::fromDouble(8.5));
}

TEST(CarmenReader, FLaserFields)
{
	TempDir tmp("carmen");
	// 3 readings over 180 degrees: -90, 0, +90. The last is >= 80 m.
	const std::string file = tmp.write(
		"e.clf", "FLASER 3 1.25 2.5 81.9 5 6 0.1 4 5 0.3 100.25 host 100.5\n");
	CarmenLogReader r(file);
	ScanRecord rec;
	ASSERT_TRUE(r.next(rec));
	const auto& s = *rec.scan;
	EXPECT_EQ(s.sensorLabel, "FLASER");
	ASSERT_EQ(s.getScanSize(), 3u);
	EXPECT_NEAR(s.getScanAngle(0), -M_PI / 2, 1e-6);
	EXPECT_NEAR(s.getScanAngle(1), 0.0, 1e-6);
	EXPECT_NEAR(s.getScanAngle(2), M_PI / 2, 1e-6);
	EXPECT_FLOAT_EQ(s.maxRange, 80.0f);
	EXPECT_FLOAT_EQ(s.getScanRange(0), 1.25f);
	EXPECT_TRUE(s.getScanRangeValidity(1));
	EXPECT_FALSE(s.getScanRangeValidity(2));
	EXPECT_EQ(s.sensorPose, mrpt::poses::CPose3D());
	EXPECT_EQ(s.timestamp, mrpt::Clock::fromDouble(100.25));
	ASSERT_TRUE(rec.odometry.has_value());	// odom_x odom_y odom_theta
	EXPECT_NEAR(rec.odometry->x(), 4.0, 1e-12);
	EXPECT_NEAR(rec.odometry->y(), 5.0, 1e-12);
	EXPECT_NEAR(rec.odometry->phi(), 0.3, 1e-12);
	EXPECT_EQ(r.stats().invalid_ranges, 1u);

	// The FLASER max range is an option.
	CarmenReaderOptions o;
	o.flaserMaxRange = 2.0;
	CarmenLogReader r2(file, o);
	ASSERT_TRUE(r2.next(rec));
	EXPECT_FLOAT_EQ(rec.scan->maxRange, 2.0f);
	EXPECT_TRUE(rec.scan->getScanRangeValidity(0));
	EXPECT_FALSE(rec.scan->getScanRangeValidity(1));
	EXPECT_EQ(r2.stats().invalid_ranges, 2u);
}

TEST(CarmenReader, OdomAndSkippedMessages)
{
	TempDir tmp("carmen");
	const std::string file = tmp.write(
		"f.clf",
		"PARAM robot_width 0.5 nohost 0\n"
		"ODOM 1.5 -2.5 0.75 0 0 0 10.0 h 10.0\n"
		"SYNC 1 h 2\n"
		"# a comment\n"
		"\n"
		"FLASER 2 1 2 0 0 0 0 0 0 11.0 h 11.0\n"
		"ODOM 2.5 -3.5 -0.5 0.1 0.2 0 12.0 h 12.0\n"
		"RAWLASER1 whatever follows\n"
		"FLASER 2 1 2 0 0 0 0 0 0 13.0 h 13.0\n");
	CarmenLogReader r(file);
	EXPECT_EQ(r.sizeHint(), 2u);
	ScanRecord rec;
	ASSERT_TRUE(r.next(rec));
	EXPECT_EQ(rec.where, file + ":6");
	ASSERT_TRUE(r.lastOdom().has_value());
	EXPECT_NEAR(r.lastOdom()->x(), 1.5, 1e-12);
	EXPECT_NEAR(r.lastOdom()->y(), -2.5, 1e-12);
	EXPECT_NEAR(r.lastOdom()->phi(), 0.75, 1e-12);
	ASSERT_TRUE(r.next(rec));
	EXPECT_EQ(rec.where, file + ":9");
	EXPECT_NEAR(r.lastOdom()->x(), 2.5, 1e-12);
	EXPECT_NEAR(r.lastOdom()->phi(), -0.5, 1e-12);
	EXPECT_FALSE(r.next(rec));
	EXPECT_EQ(r.odomMessages(), 2u);
	EXPECT_EQ(r.stats().records_read, 2u);
	// PARAM, SYNC, RAWLASER1 and the comment.
	EXPECT_EQ(r.stats().skipped_records, 4u);
	EXPECT_EQ(r.skippedByType().at("PARAM"), 1u);
	EXPECT_EQ(r.skippedByType().at("SYNC"), 1u);
	EXPECT_EQ(r.skippedByType().at("RAWLASER1"), 1u);
}

TEST(CarmenReader, LabelSelectsOneLaserMessage)
{
	TempDir tmp("carmen");
	const std::string text =
		"FLASER 2 1 2 0 0 0 0 0 0 11.0 h 11.0\n"
		"ROBOTLASER1 0 -0.5 1.0 1.0 20 0.01 0 2 1 2 0 "
		"0 0 0 0 0 0 0 0 0 0 0 11.0 h 11.0\n"
		"FLASER 2 1 2 0 0 0 0 0 0 12.0 h 12.0\n"
		"ROBOTLASER1 0 -0.5 1.0 1.0 20 0.01 0 2 1 2 0 "
		"0 0 0 0 0 0 0 0 0 0 0 12.0 h 12.0\n";
	const std::string file = tmp.write("g.clf", text);
	{
		CarmenLogReader r(file);  // first scan line fixes FLASER
		EXPECT_EQ(r.sizeHint(), 2u);
		ScanRecord rec;
		int n = 0;
		while (r.next(rec))
		{
			EXPECT_EQ(rec.scan->sensorLabel, "FLASER");
			++n;
		}
		EXPECT_EQ(n, 2);
		EXPECT_EQ(r.stats().skipped_records, 2u);
	}
	{
		CarmenReaderOptions o;
		o.sensorLabel = "LASER";
		CarmenLogReader r(file, o);
		EXPECT_EQ(r.sizeHint(), 2u);
		ScanRecord rec;
		ASSERT_TRUE(r.next(rec));
		EXPECT_EQ(rec.scan->sensorLabel, "LASER");
		EXPECT_EQ(rec.where, file + ":2");
	}
	CarmenReaderOptions bad;
	bad.sensorLabel = "LIDAR";
	EXPECT_THROW({ CarmenLogReader badReader(file, bad); }, std::runtime_error);
}

TEST(CarmenReader, GzAndPlainGiveTheSameScans)
{
	TempDir tmp("carmen");
	std::string text;
	for (int k = 0; k < 50; ++k)
		text += "ODOM 0 0 0 0 0 0 " + std::to_string(k) + ".5 h 0\n" + std::string(kRobotLaserLine);
	const std::string plain = tmp.write("h.clf", text);
	const std::string gz = writeGz(tmp, "h.clf.gz", text);
	ASSERT_LT(fs::file_size(gz), fs::file_size(plain));	 // really compressed
	auto a = gbaram_apps::openScanSource(plain);
	auto b = gbaram_apps::openScanSource(gz);
	EXPECT_EQ(a->sizeHint(), 50u);
	EXPECT_EQ(b->sizeHint(), 50u);
	ScanRecord ra, rb;
	int n = 0;
	while (a->next(ra))
	{
		ASSERT_TRUE(b->next(rb));
		ASSERT_EQ(ra.scan->getScanSize(), rb.scan->getScanSize());
		for (size_t i = 0; i < ra.scan->getScanSize(); ++i)
			EXPECT_EQ(ra.scan->getScanRange(i), rb.scan->getScanRange(i));
		EXPECT_EQ(ra.scan->timestamp, rb.scan->timestamp);
		++n;
	}
	EXPECT_FALSE(b->next(rb));
	EXPECT_EQ(n, 50);
}

TEST(CarmenReader, InvalidRangesAreMarkedAndCounted)
{
	TempDir tmp("carmen");
	// max range 10: nan, inf, -1, 0, 10 (= max), 12 are invalid; 5 is valid.
	const std::string file = tmp.write(
		"i.clf",
		"ROBOTLASER1 0 -1.5 3.0 0.5 10.0 0.01 0 7 nan inf -1 0 10.0 12 5 0 "
		"0 0 0 0 0 0 0 0 0 0 0 3.0 h 3.0\n"
		"ROBOTLASER1 0 -1.5 3.0 0.5 10.0 0.01 0 7 1 2 3 4 5 6 -inf 0 "
		"0 0 0 0 0 0 0 0 0 0 0 4.0 h 4.0\n");
	CarmenLogReader r(file);
	ScanRecord rec;
	ASSERT_TRUE(r.next(rec));
	const auto& s = *rec.scan;
	for (size_t i = 0; i < 6; ++i)
	{
		EXPECT_FALSE(s.getScanRangeValidity(i)) << i;
		EXPECT_TRUE(std::isfinite(s.getScanRange(i))) << i;
	}
	EXPECT_TRUE(s.getScanRangeValidity(6));
	EXPECT_FLOAT_EQ(s.getScanRange(6), 5.0f);
	EXPECT_EQ(r.stats().invalid_ranges, 6u);
	ASSERT_TRUE(r.next(rec));
	EXPECT_FALSE(rec.scan->getScanRangeValidity(6));
	EXPECT_EQ(r.stats().invalid_ranges, 7u);
}

TEST(CarmenReader, TruncatedLastLine)
{
	TempDir tmp("carmen");
	std::string text;
	for (int k = 0; k < 3; ++k) text += kRobotLaserLine;
	// Cut the third line in its ranges, with no newline.
	text.resize(text.size() - std::string(kRobotLaserLine).size() + 40);
	const std::string file = tmp.write("t.clf", text);
	CarmenLogReader r(file);
	ScanRecord rec;
	EXPECT_TRUE(r.next(rec));
	EXPECT_TRUE(r.next(rec));
	EXPECT_FALSE(r.next(rec));
	EXPECT_TRUE(r.stats().truncated);
	EXPECT_EQ(r.stats().records_read, 2u);
	ASSERT_EQ(r.stats().warnings.size(), 1u);
	EXPECT_NE(r.stats().warnings[0].find(file + ":3:"), std::string::npos) << r.stats().warnings[0];
}

TEST(CarmenReader, TruncatedGzFile)
{
	const std::string intel = intelPath();
	if (!fs::exists(intel)) GTEST_SKIP() << "missing " << intel;
	TempDir tmp("carmen");
	// The first 40000 compressed bytes of Intel: a stream cut mid-line.
	std::string head(40000, '\0');
	{
		std::ifstream in(intel, std::ios::binary);
		in.read(head.data(), std::streamsize(head.size()));
		ASSERT_TRUE(in.good());
	}
	const std::string file = tmp.write("cut.clf.gz", head);
	CarmenLogReader r(file);
	ScanRecord rec;
	std::size_t n = 0;
	while (r.next(rec))
	{
		ASSERT_EQ(rec.scan->getScanSize(), 180u);
		++n;
	}
	EXPECT_GT(n, 10u);
	EXPECT_LT(n, 13631u);
	EXPECT_TRUE(r.stats().truncated);
	ASSERT_FALSE(r.stats().warnings.empty());
	EXPECT_NE(r.stats().warnings.back().find(file + ":"), std::string::npos);
}

TEST(CarmenReader, IntelWholeLog)
{
	const std::string intel = intelPath();
	if (!fs::exists(intel)) GTEST_SKIP() << "missing " << intel;
	CarmenLogReader r(intel);
	EXPECT_EQ(r.sizeHint(), 13631u);
	ScanRecord rec;
	ASSERT_TRUE(r.next(rec));
	// From the file: the first ROBOTLASER1 line is line 4 (2 comments, one
	// ODOM), 180 readings starting "1.070 1.070", ending "1.050", ipc
	// timestamp 976052857.337530, max range 80.
	EXPECT_EQ(rec.where, intel + ":4");
	ASSERT_EQ(rec.scan->getScanSize(), 180u);
	EXPECT_FLOAT_EQ(rec.scan->getScanRange(0), 1.07f);
	EXPECT_FLOAT_EQ(rec.scan->getScanRange(1), 1.07f);
	EXPECT_FLOAT_EQ(rec.scan->getScanRange(179), 1.05f);
	EXPECT_FLOAT_EQ(rec.scan->maxRange, 80.0f);
	EXPECT_EQ(rec.scan->timestamp, mrpt::Clock::fromDouble(976052857.337530));
	EXPECT_NEAR(rec.scan->sensorPose.norm(), 0.0, 1e-9);
	EXPECT_NEAR(rec.scan->sensorPose.yaw(), 0.0, 1e-9);
	EXPECT_NEAR(rec.scan->getScanAngle(0), -1.570796, 1e-4);
	EXPECT_NEAR(rec.scan->getScanAngle(179), 1.570796, 1e-4);
	std::size_t n = 1;
	auto prev = rec.scan->timestamp;
	bool ordered = true;
	while (r.next(rec))
	{
		ordered = ordered && rec.scan->timestamp >= prev;
		prev = rec.scan->timestamp;
		++n;
	}
	EXPECT_TRUE(ordered);
	EXPECT_EQ(n, 13631u);
	EXPECT_EQ(prev, mrpt::Clock::fromDouble(976055548.633890));	 // last line
	EXPECT_FALSE(r.stats().truncated);
	EXPECT_EQ(r.odomMessages(), 26915u);
	EXPECT_GT(r.stats().invalid_ranges, 0u);  // 81.83 readings (>= 80)
}

TEST(CarmenReader, Fr079LaserOffset)
{
	const std::string fr079 = gbaram_test::radishFile("fr079.clf.gz");
	if (!fs::exists(fr079)) GTEST_SKIP() << "missing " << fr079;
	CarmenReaderOptions o;
	o.precount = false;
	CarmenLogReader r(fr079, o);
	EXPECT_EQ(r.sizeHint(), 0u);
	ScanRecord rec;
	ASSERT_TRUE(r.next(rec));
	// README: laser at x=0.04 on the robot; 360 readings; ts 1211.520329.
	ASSERT_EQ(rec.scan->getScanSize(), 360u);
	EXPECT_NEAR(rec.scan->sensorPose.x(), 0.04, 1e-4);
	EXPECT_NEAR(rec.scan->sensorPose.y(), 0.0, 1e-4);
	EXPECT_EQ(rec.scan->timestamp, mrpt::Clock::fromDouble(1211.520329));
	ASSERT_TRUE(rec.odometry.has_value());
	EXPECT_NEAR(rec.odometry->x(), -3.034287, 1e-9);
	EXPECT_NEAR(rec.odometry->y(), 8.291214, 1e-9);
}
