/* Hostile numbers in CARMEN logs (issue 12, item 1): every number of a
 * record is checked before it reaches MRPT. A record with an unusable pose,
 * angle, resolution, maximum range or time is skipped with a warning
 * naming file:line and the field, and counted; ranges that are not finite
 * become invalid beams; no non-finite value comes out. */
#include <TempDir.h>
#include <gbaram_apps/io/CarmenLogReader.h>
#include <gtest/gtest.h>
#include <mrpt/core/Clock.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

using gbaram_apps::CarmenLogReader;
using gbaram_apps::ScanRecord;
using gbaram_test::TempDir;

namespace
{
/** A ROBOTLASER1 line of 3 readings at time `t`, with fields replaced by
 * name. */
std::string robotLaser(double t, const std::map<std::string, std::string>& with = {})
{
	const std::vector<std::pair<std::string, std::string>> fields = {
		{"type", "0"},
		{"start_angle", "-0.5"},
		{"field_of_view", "1.0"},
		{"angular_resolution", "0.5"},
		{"maximum_range", "20"},
		{"accuracy", "0.01"},
		{"remission_mode", "0"},
		{"num_readings", "3"},
		{"r0", "1"},
		{"r1", "2"},
		{"r2", "3"},
		{"num_remissions", "0"},
		{"laser_x", "0"},
		{"laser_y", "0"},
		{"laser_theta", "0"},
		{"robot_x", "0"},
		{"robot_y", "0"},
		{"robot_theta", "0"},
		{"tv", "0"},
		{"rv", "0"},
		{"fsd", "0"},
		{"ssd", "0"},
		{"turn_axis", "0"},
		{"ipc_timestamp", std::to_string(t)},
		{"host", "h"},
		{"logger_timestamp", std::to_string(t)}};
	std::string line = "ROBOTLASER1";
	for (const auto& [name, value] : fields)
		line += " " + (with.count(name) ? with.at(name) : value);
	return line + "\n";
}

std::string flaser(double t, const std::map<std::string, std::string>& with = {})
{
	const std::vector<std::pair<std::string, std::string>> fields = {
		{"n", "3"},
		{"r0", "1"},
		{"r1", "2"},
		{"r2", "3"},
		{"x", "0"},
		{"y", "0"},
		{"theta", "0"},
		{"odom_x", "0"},
		{"odom_y", "0"},
		{"odom_theta", "0"},
		{"ipc_timestamp", std::to_string(t)},
		{"host", "h"},
		{"logger_timestamp", std::to_string(t)}};
	std::string line = "FLASER";
	for (const auto& [name, value] : fields)
		line += " " + (with.count(name) ? with.at(name) : value);
	return line + "\n";
}

struct ReadResult
{
	std::vector<ScanRecord> scans;
	gbaram_apps::ScanSourceStats stats;
};

ReadResult readAll(const std::string& path)
{
	CarmenLogReader r(path);
	ReadResult out;
	ScanRecord rec;
	while (r.next(rec)) out.scans.push_back(rec);
	out.stats = r.stats();
	return out;
}

bool anyWarningHas(const ReadResult& r, const std::string& part)
{
	for (const auto& w : r.stats.warnings)
		if (w.find(part) != std::string::npos) return true;
	return false;
}

const std::vector<std::string> kHostile = {"nan", "inf", "-inf", "3.4e38", "4294967296", "1e39"};
}  // namespace

TEST(HostileCarmen, UnusablePosesAndTimesSkipTheRecordNamingFileLineField)
{
	TempDir tmp("hostile_clf");
	const std::vector<std::string> fields = {"laser_x",		"laser_y",		 "laser_theta",
											 "robot_x",		"robot_y",		 "robot_theta",
											 "start_angle", "maximum_range", "ipc_timestamp"};
	for (const auto& field : fields)
		for (const auto& value : kHostile)
		{
			// 4294967296 rad is no angle; as a coordinate it is 4e6 km; as a
			// time it is the year 2106, valid (then the next line goes back).
			if (field == "ipc_timestamp" && value == "4294967296") continue;
			SCOPED_TRACE(field + " = " + value);
			const std::string p = tmp.write(
				"log.clf", robotLaser(1.0) + robotLaser(2.0, {{field, value}}) + robotLaser(3.0));
			const ReadResult r = readAll(p);
			ASSERT_EQ(r.scans.size(), 2u);
			EXPECT_EQ(r.stats.skipped_records, 1u);
			EXPECT_TRUE(anyWarningHas(r, p + ":2: ROBOTLASER1: " + field + ": "))
				<< (r.stats.warnings.empty() ? "" : r.stats.warnings[0]);
			EXPECT_TRUE(anyWarningHas(r, "1 records skipped for unusable numbers"));
			EXPECT_EQ(r.scans[1].where, p + ":3");
		}
}

TEST(HostileCarmen, ResolutionAndFieldOfViewMustGiveAnAperture)
{
	TempDir tmp("hostile_clf");
	// A resolution that is not finite falls back on the field of view.
	auto r = readAll(tmp.write(
		"fov.clf", robotLaser(1, {{"angular_resolution", "nan"}, {"field_of_view", "1.0"}})));
	ASSERT_EQ(r.scans.size(), 1u);
	EXPECT_NEAR(r.scans[0].scan->aperture, 1.0, 1e-6);
	// Neither usable: skipped.
	for (const auto& [res, fov] : std::vector<std::pair<std::string, std::string>>{
			 {"nan", "nan"}, {"inf", "inf"}, {"0", "-1"}, {"5", "1"}, {"-4", "1"}})
	{
		SCOPED_TRACE(res + " / " + fov);
		const std::string p = tmp.write(
			"bad.clf",
			robotLaser(1) + robotLaser(2, {{"angular_resolution", res}, {"field_of_view", fov}}));
		r = readAll(p);
		EXPECT_EQ(r.scans.size(), 1u);
		EXPECT_TRUE(anyWarningHas(r, p + ":2: ROBOTLASER1: ")) << r.stats.warnings.size();
	}
}

TEST(HostileCarmen, RangesThatAreNotFiniteBecomeInvalidBeams)
{
	TempDir tmp("hostile_clf");
	const auto r = readAll(tmp.write(
		"r.clf",
		robotLaser(1, {{"r0", "nan"}, {"r1", "1e39"}, {"r2", "-3.4e38"}}) + robotLaser(2)));
	ASSERT_EQ(r.scans.size(), 2u);
	const auto& s = *r.scans[0].scan;
	for (std::size_t i = 0; i < 3; i++)
	{
		EXPECT_FALSE(s.getScanRangeValidity(i)) << i;
		EXPECT_TRUE(std::isfinite(s.getScanRange(i))) << i;
	}
	EXPECT_EQ(r.stats.invalid_ranges, 3u);
}

TEST(HostileCarmen, AnglesAreWrappedAndAbsurdBeamCountsSkipped)
{
	TempDir tmp("hostile_clf");
	// 7 rad is a valid, unwrapped angle: wrapped to 7 - 2 pi.
	auto r = readAll(
		tmp.write("w.clf", robotLaser(1, {{"robot_theta", "7"}, {"laser_theta", "7"}})));
	ASSERT_EQ(r.scans.size(), 1u);
	ASSERT_TRUE(r.scans[0].odometry);
	EXPECT_NEAR(r.scans[0].odometry->phi(), 7 - 2 * M_PI, 1e-9);
	// 20 000 readings: a structurally valid line, but over the beam bound.
	std::string ranges;
	for (int i = 0; i < 20000; i++) ranges += " 1";
	std::string big = robotLaser(
		2, {{"num_readings", "20000"}, {"r0", ranges.substr(1)}, {"r1", ""}, {"r2", ""}});
	// robotLaser put two empty fields: collapse their blanks.
	while (big.find("  ") != std::string::npos) big.replace(big.find("  "), 2, " ");
	const std::string p = tmp.write("big.clf", robotLaser(1) + big);
	r = readAll(p);
	EXPECT_EQ(r.scans.size(), 1u);
	EXPECT_TRUE(anyWarningHas(r, p + ":2: ROBOTLASER1: num_readings: 20000 readings"));
}

TEST(HostileCarmen, FlaserAndOdomPosesAreCheckedToo)
{
	TempDir tmp("hostile_clf");
	for (const std::string field :
		 {"x", "y", "theta", "odom_x", "odom_y", "odom_theta", "ipc_timestamp"})
	{
		SCOPED_TRACE(field);
		const std::string p = tmp.write(
			"f.clf", flaser(1) + flaser(2, {{field, "nan"}}) + flaser(3));
		const auto r = readAll(p);
		EXPECT_EQ(r.scans.size(), 2u);
		EXPECT_TRUE(anyWarningHas(r, p + ":2: FLASER: " + field + ": "));
	}
	const std::string p = tmp.write(
		"o.clf",
		robotLaser(1) + "ODOM 1e300 0 0 0 0 0 1.5 h 1.5\nODOM 0 0 inf 0 0 0 1.6 h 1.6\n" +
			robotLaser(2));
	CarmenLogReader reader(p);
	ScanRecord rec;
	while (reader.next(rec))
	{
	}
	EXPECT_EQ(reader.odomMessages(), 0u);
	EXPECT_FALSE(reader.lastOdom());
	EXPECT_EQ(reader.stats().skipped_records, 2u);
}

TEST(HostileCarmen, TimeGoingBackIsHeldOrSkipped)
{
	TempDir tmp("hostile_clf");
	// 5 ms back: the scan keeps the previous time (warned). 100 s back:
	// skipped. Negative and far-future times: skipped.
	const std::string p = tmp.write(
		"t.clf",
		robotLaser(10.0) + robotLaser(9.995) + robotLaser(-100.0) + robotLaser(1e12) +
			robotLaser(11.0) + robotLaser(-1));
	const auto r = readAll(p);
	ASSERT_EQ(r.scans.size(), 3u);
	std::vector<double> t;
	for (const auto& s : r.scans) t.push_back(mrpt::Clock::toDouble(s.scan->timestamp));
	EXPECT_NEAR(t[0], 10.0, 1e-6);
	EXPECT_NEAR(t[1], 10.0, 1e-6);
	EXPECT_NEAR(t[2], 11.0, 1e-6);
	EXPECT_TRUE(anyWarningHas(r, p + ":2: ipc_timestamp 9.995000 s is 0.005 s before"));
	EXPECT_TRUE(anyWarningHas(r, p + ":3: ROBOTLASER1: ipc_timestamp: "));
	EXPECT_TRUE(anyWarningHas(r, p + ":4: ROBOTLASER1: ipc_timestamp: "));
	EXPECT_TRUE(anyWarningHas(r, p + ":6: ROBOTLASER1: ipc_timestamp: "));
	// Back by more than a second from a valid time: skipped.
	const std::string q = tmp.write(
		"b.clf", robotLaser(100.0) + robotLaser(50.0) + robotLaser(101.0));
	const auto rb = readAll(q);
	EXPECT_EQ(rb.scans.size(), 2u);
	EXPECT_TRUE(anyWarningHas(rb, q + ":2: ipc_timestamp: 50.000000 s is 50.000 s before"));
}

TEST(HostileCarmen, ManySkipsNameTheFirstAndCountTheRest)
{
	TempDir tmp("hostile_clf");
	std::string log = robotLaser(0);
	for (int i = 1; i <= 100; i++) log += robotLaser(i, {{"robot_x", "nan"}});
	const auto r = readAll(tmp.write("many.clf", log));
	EXPECT_EQ(r.scans.size(), 1u);
	EXPECT_EQ(r.stats.skipped_records, 100u);
	EXPECT_LE(r.stats.warnings.size(), 25u);
	EXPECT_TRUE(anyWarningHas(r, "100 records skipped for unusable numbers"));
}
