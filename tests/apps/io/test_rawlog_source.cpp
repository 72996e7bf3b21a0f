/* Tests of gbaram_apps::RawlogScanSource: the MRPT demo rawlogs
 * (action/sensory-frame format) and small observation-format rawlogs
 * written here. */

#include <TempDir.h>
#include <gbaram_apps/io/RawlogScanSource.h>
#include <gbaram_apps/io/ScanSource.h>
#include <gtest/gtest.h>
#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/io/CFileOutputStream.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CRawlog.h>
#include <mrpt/serialization/CArchive.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

namespace fs = std::filesystem;
using gbaram_apps::RawlogScanSource;
using gbaram_apps::ScanRecord;
using mrpt::obs::CObservation2DRangeScan;

namespace
{
const std::string kSena = gbaram_test::senaRawlog();
const std::string kSimul =
	"/usr/share/mrpt/datasets/graphslam-engine-demos/action_observations_map/"
	"simul.rawlog";

using gbaram_test::TempDir;

mrpt::obs::CObservationOdometry::Ptr odom(double x, double y, double phi)
{
	auto o = mrpt::obs::CObservationOdometry::Create();
	o->sensorLabel = "ODOMETRY";
	o->odometry = mrpt::poses::CPose2D(x, y, phi);
	return o;
}

CObservation2DRangeScan::Ptr scan(
	const std::string& label, const std::vector<float>& ranges, double t)
{
	auto s = CObservation2DRangeScan::Create();
	s->sensorLabel = label;
	s->maxRange = 10.0f;
	s->aperture = float(M_PI);
	s->timestamp = mrpt::Clock::fromDouble(t);
	s->resizeScan(ranges.size());
	for (size_t i = 0; i < ranges.size(); ++i)
	{
		s->setScanRange(i, ranges[i]);
		s->setScanRangeValidity(i, true);
	}
	return s;
}

/** Observation-format rawlog:
 *  #0 scan LIDAR (before any odometry)
 *  #1 odometry (1, 2, 0.5)
 *  #2 scan LIDAR with nan, inf, -1, 0, 10 (= maxRange), 5
 *  #3 scan OTHER
 *  #4 odometry (3, 4, -0.5)
 *  #5 scan LIDAR, beam 1 already marked invalid by the "driver" */
template <class STREAM>
void writeObservationRawlog(STREAM& f)
{
	const float nan = std::numeric_limits<float>::quiet_NaN();
	const float inf = std::numeric_limits<float>::infinity();
	auto a = mrpt::serialization::archiveFrom(f);
	a << *scan("LIDAR", {1, 2, 3}, 1.0);
	a << *odom(1, 2, 0.5);
	a << *scan("LIDAR", {nan, inf, -1, 0, 10, 5}, 2.0);
	a << *scan("OTHER", {1, 2, 3}, 2.5);
	a << *odom(3, 4, -0.5);
	auto last = scan("LIDAR", {1, 3, 2}, 3.0);
	last->setScanRangeValidity(1, false);
	a << *last;
}

}  // namespace

TEST(RawlogSource, ObservationFormat)
{
	TempDir tmp("rawlog");
	const std::string file = tmp.path("obs.rawlog");
	{
		mrpt::io::CFileOutputStream f(file);
		writeObservationRawlog(f);
	}
	RawlogScanSource src(file);	 // empty label: the first scan fixes LIDAR
	ScanRecord r;
	ASSERT_TRUE(src.next(r));
	EXPECT_EQ(src.format(), RawlogScanSource::Format::Observations);
	ASSERT_TRUE(src.sensorLabel().has_value());
	EXPECT_EQ(*src.sensorLabel(), "LIDAR");
	EXPECT_FALSE(r.odometry.has_value());  // no odometry seen yet
	EXPECT_EQ(r.where, file + ":#0");

	ASSERT_TRUE(src.next(r));
	EXPECT_EQ(r.where, file + ":#2");
	ASSERT_TRUE(r.odometry.has_value());
	EXPECT_NEAR(r.odometry->x(), 1.0, 1e-12);
	EXPECT_NEAR(r.odometry->y(), 2.0, 1e-12);
	EXPECT_NEAR(r.odometry->phi(), 0.5, 1e-12);
	EXPECT_EQ(r.scan->timestamp, mrpt::Clock::fromDouble(2.0));
	ASSERT_EQ(r.scan->getScanSize(), 6u);
	for (size_t i = 0; i < 5; ++i) EXPECT_FALSE(r.scan->getScanRangeValidity(i)) << i;
	EXPECT_TRUE(r.scan->getScanRangeValidity(5));
	EXPECT_EQ(src.stats().invalid_ranges, 5u);

	ASSERT_TRUE(src.next(r));  // OTHER is skipped
	EXPECT_EQ(r.where, file + ":#5");
	ASSERT_TRUE(r.odometry.has_value());
	EXPECT_NEAR(r.odometry->x(), 3.0, 1e-12);
	EXPECT_NEAR(r.odometry->phi(), -0.5, 1e-12);
	EXPECT_FALSE(r.scan->getScanRangeValidity(1));
	EXPECT_EQ(src.stats().invalid_ranges, 6u);

	EXPECT_FALSE(src.next(r));
	EXPECT_EQ(src.stats().records_read, 3u);
	EXPECT_EQ(src.stats().skipped_records, 1u);
	EXPECT_FALSE(src.stats().truncated);
}

TEST(RawlogSource, LabelSelectsTheLaserAndGzWorks)
{
	TempDir tmp("rawlog");
	const std::string file = tmp.path("obs.rawlog.gz");
	{
		mrpt::io::CFileGZOutputStream f(file);
		writeObservationRawlog(f);
	}
	auto src = gbaram_apps::openScanSource(file, "OTHER");
	ScanRecord r;
	ASSERT_TRUE(src->next(r));
	EXPECT_EQ(r.scan->sensorLabel, "OTHER");
	EXPECT_EQ(r.where, file + ":#3");
	EXPECT_FALSE(src->next(r));
	EXPECT_EQ(src->stats().records_read, 1u);
	EXPECT_EQ(src->stats().skipped_records, 3u);  // three LIDAR scans
}

TEST(RawlogSource, TruncatedObservationRawlog)
{
	TempDir tmp("rawlog");
	const std::string full = tmp.path("full.rawlog");
	{
		mrpt::io::CFileOutputStream f(full);
		writeObservationRawlog(f);
	}
	// Cut in the middle of the last object (the last scan).
	const auto size = fs::file_size(full);
	const std::string cut = tmp.path("cut.rawlog");
	fs::copy_file(full, cut);
	fs::resize_file(cut, size - 20);
	RawlogScanSource src(cut);
	ScanRecord r;
	ASSERT_TRUE(src.next(r));
	ASSERT_TRUE(src.next(r));
	EXPECT_FALSE(src.next(r));
	EXPECT_TRUE(src.stats().truncated);
	ASSERT_EQ(src.stats().warnings.size(), 1u);
	EXPECT_NE(src.stats().warnings[0].find(cut + ":#5"), std::string::npos)
		<< src.stats().warnings[0];
}

TEST(RawlogSource, SenaActionSensoryFrames)
{
	if (!fs::exists(kSena)) GTEST_SKIP() << "missing " << kSena;
	// Reference: MRPT's own loader, odometry accumulated independently.
	mrpt::obs::CRawlog ref;
	ASSERT_TRUE(ref.loadFromRawLogFile(kSena));
	std::vector<mrpt::poses::CPose2D> refOdo;
	std::vector<CObservation2DRangeScan::Ptr> refScans;
	mrpt::poses::CPose2D pose;
	for (size_t i = 0; i < ref.size(); ++i)
	{
		if (ref.getType(i) == mrpt::obs::CRawlog::etActionCollection)
		{
			auto mv = ref.getAsAction(i)->getBestMovementEstimation();
			if (mv) pose = pose + mv->poseChange->getMeanVal();
		}
		else if (ref.getType(i) == mrpt::obs::CRawlog::etSensoryFrame)
		{
			for (const auto& o : *ref.getAsObservations(i))
				if (auto s = std::dynamic_pointer_cast<CObservation2DRangeScan>(o))
				{
					refScans.push_back(s);
					refOdo.push_back(pose);
				}
		}
	}
	ASSERT_GT(refScans.size(), 100u);

	RawlogScanSource src(kSena);
	ScanRecord r;
	size_t n = 0;
	size_t invalid = 0;
	while (src.next(r))
	{
		ASSERT_LT(n, refScans.size());
		const auto& e = *refScans[n];
		ASSERT_EQ(r.scan->getScanSize(), e.getScanSize());
		EXPECT_EQ(r.scan->timestamp, e.timestamp);
		for (size_t i = 0; i < e.getScanSize(); i += 37)
			EXPECT_EQ(r.scan->getScanRange(i), e.getScanRange(i));
		for (size_t i = 0; i < e.getScanSize(); ++i)
			if (!r.scan->getScanRangeValidity(i)) ++invalid;
		ASSERT_TRUE(r.odometry.has_value());
		EXPECT_NEAR(r.odometry->x(), refOdo[n].x(), 1e-9);
		EXPECT_NEAR(r.odometry->y(), refOdo[n].y(), 1e-9);
		EXPECT_NEAR(r.odometry->phi(), refOdo[n].phi(), 1e-9);
		++n;
	}
	EXPECT_EQ(n, refScans.size());
	EXPECT_EQ(src.format(), RawlogScanSource::Format::ActionsSensoryFrames);
	EXPECT_EQ(src.stats().invalid_ranges, invalid);
	EXPECT_FALSE(src.stats().truncated);
	// The robot moved: the last odometry is away from the origin.
	EXPECT_GT(std::hypot(refOdo.back().x(), refOdo.back().y()), 1.0);
}

TEST(RawlogSource, TruncatedSena)
{
	if (!fs::exists(kSena)) GTEST_SKIP() << "missing " << kSena;
	TempDir tmp("rawlog");
	const std::string cut = tmp.path("sena_cut.rawlog");
	{
		std::ifstream in(kSena, std::ios::binary);
		std::string head(60000, '\0');
		in.read(head.data(), std::streamsize(head.size()));
		ASSERT_TRUE(in.good());
		std::ofstream(cut, std::ios::binary) << head;
	}
	RawlogScanSource src(cut);
	ScanRecord r;
	size_t n = 0;
	while (src.next(r)) ++n;
	EXPECT_GT(n, 10u);
	EXPECT_LT(n, 225u);
	EXPECT_TRUE(src.stats().truncated);
	ASSERT_EQ(src.stats().warnings.size(), 1u);
	EXPECT_NE(src.stats().warnings[0].find(cut + ":#"), std::string::npos)
		<< src.stats().warnings[0];
	EXPECT_EQ(src.stats().warnings[0].find('\n'), std::string::npos);
}

TEST(RawlogSource, SimulWithLabel)
{
	if (!fs::exists(kSimul)) GTEST_SKIP() << "missing " << kSimul;
	auto src = gbaram_apps::openScanSource(kSimul, "LASER_SIM");
	ScanRecord r;
	size_t n = 0;
	while (src->next(r))
	{
		ASSERT_EQ(r.scan->sensorLabel, "LASER_SIM");
		++n;
	}
	EXPECT_EQ(n, 1733u);  // one scan per sensory frame in this file
	EXPECT_FALSE(src->stats().truncated);

	auto wrong = gbaram_apps::openScanSource(kSimul, "NO_SUCH_LASER");
	try
	{
		wrong->next(r);
		FAIL() << "expected an exception";
	}
	catch (const std::runtime_error& e)
	{
		EXPECT_EQ(std::string(e.what()), kSimul + ": no 2D laser scans (label 'NO_SUCH_LASER')");
	}
}
