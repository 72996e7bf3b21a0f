/* gbaram-slam --out-rawlog FILE, run as a user runs it: the rawlog read back
 * with MRPT's CRawlog must hold every processed scan with a GBARAM pose
 * beside it whose value is trajectory.txt's (the run's other output) and
 * whose covariance is positive definite; the input's format is kept; a
 * file that cannot be written is refused before the run. */
#include <Program.h>
#include <TempDir.h>
#include <TestData.h>
#include <gbaram_apps/io/RawlogOut.h>
#include <gtest/gtest.h>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/math/wrap2pi.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationRobotPose.h>
#include <mrpt/obs/CRawlog.h>
#include <mrpt/serialization/CArchive.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace fs = std::filesystem;
using gbaram_test::runProgram;
using gbaram_test::TempDir;
using mrpt::obs::CObservationRobotPose;

namespace
{
const char* kIni =
	"[GBARAM]\n"
	"seed = 2\n"
	"[SSGA]\n"
	"population = 40\n";

/** trajectory.txt: t x y theta per line. */
std::vector<std::array<double, 4>> readTrajectory(const std::string& path)
{
	std::istringstream in(gbaram_test::readFile(path));
	std::vector<std::array<double, 4>> rows;
	std::string line;
	while (std::getline(in, line))
	{
		std::array<double, 4> r{};
		std::istringstream l(line);
		if (l >> r[0] >> r[1] >> r[2] >> r[3]) rows.push_back(r);
	}
	return rows;
}

/** What a rawlog holds: every 2D scan, and the GBARAM pose found beside it. */
struct ReadBack
{
	bool framesFormat = false, observationsFormat = false;
	std::vector<mrpt::Clock::time_point> scanTimes;
	std::vector<CObservationRobotPose::Ptr> poses;	//!< per scan; null: none
	std::size_t odometry = 0, strayPoses = 0;
};

/** Files a scan, or a GBARAM pose under the latest scan (the writer puts it
 * after its scan, in the same frame or as the next observation). */
void takeObservation(ReadBack& rb, const mrpt::obs::CObservation::Ptr& o)
{
	if (auto scan = std::dynamic_pointer_cast<mrpt::obs::CObservation2DRangeScan>(o))
	{
		rb.scanTimes.push_back(scan->timestamp);
		rb.poses.push_back(nullptr);
		return;
	}
	if (std::dynamic_pointer_cast<mrpt::obs::CObservationOdometry>(o)) rb.odometry++;
	auto pose = std::dynamic_pointer_cast<CObservationRobotPose>(o);
	if (!pose || pose->sensorLabel != "GBARAM") return;
	if (rb.poses.empty() || rb.poses.back())
		rb.strayPoses++;
	else
		rb.poses.back() = pose;
}

/** Read with MRPT's CRawlog, entry by entry. (SENA begins with a sensory
 * frame before any action, which CRawlog::readActionObservationPair
 * skips; loadFromRawLogFile keeps it, as gbaram-slam reads it.) */
ReadBack readBack(const std::string& file)
{
	ReadBack rb;
	mrpt::obs::CRawlog log;
	EXPECT_TRUE(log.loadFromRawLogFile(file)) << file;
	for (std::size_t i = 0; i < log.size(); i++)
	{
		switch (log.getType(i))
		{
			case mrpt::obs::CRawlog::etSensoryFrame:
				rb.framesFormat = true;
				for (const auto& o : *log.getAsObservations(i)) takeObservation(rb, o);
				break;
			case mrpt::obs::CRawlog::etObservation:
				rb.observationsFormat = true;
				takeObservation(rb, log.getAsObservation(i));
				break;
			default: break;
		}
	}
	return rb;
}

void expectPositiveDefinite(const mrpt::math::CMatrixDouble66& cov)
{
	const Eigen::Matrix<double, 6, 6> m = cov.asEigen();
	EXPECT_NEAR((m - m.transpose()).norm(), 0.0, 1e-15);
	Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> es(m);
	EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
}

/** Every scan of `rb` has a pose equal to trajectory row i, at its time. */
void expectPosesAreTheTrajectory(const ReadBack& rb, const std::string& trajectoryFile)
{
	const auto rows = readTrajectory(trajectoryFile);
	ASSERT_FALSE(rows.empty());
	ASSERT_EQ(rb.scanTimes.size(), rows.size()) << "the file ends at the last processed scan";
	EXPECT_EQ(rb.strayPoses, 0u);
	for (std::size_t i = 0; i < rows.size(); i++)
	{
		const auto& p = rb.poses[i];
		ASSERT_TRUE(p) << "scan " << i << " has no GBARAM pose";
		EXPECT_EQ(p->timestamp, rb.scanTimes[i]) << i;
		EXPECT_NEAR(mrpt::Clock::toDouble(p->timestamp), rows[i][0], 1e-5) << i;
		EXPECT_NEAR(p->pose.mean.x(), rows[i][1], 1e-6) << i;
		EXPECT_NEAR(p->pose.mean.y(), rows[i][2], 1e-6) << i;
		EXPECT_NEAR(mrpt::math::wrapToPi(p->pose.mean.yaw() - rows[i][3]), 0.0, 1e-6) << i;
		EXPECT_EQ(p->pose.mean.z(), 0.0);
		expectPositiveDefinite(p->pose.cov);
	}
}

/** gbaram-slam with these arguments, the INI above first. */
gbaram_test::ProgramResult slam(const TempDir& tmp, std::vector<std::string> args)
{
	args.insert(args.begin(), {"--quiet", tmp.write("run.ini", kIni)});
	return runProgram(gbaram_test::programPath("apps/gbaram-slam"), args, tmp.dir.string());
}

bool haveRawlogEdit()
{
	return std::system("command -v rawlog-edit > /dev/null 2>&1") == 0;
}
}  // namespace

TEST(RawlogOut, SensoryFrameRawlogGetsAPosePerScanInItsFrame)
{
	const std::string sena = gbaram_test::senaRawlog();
	if (!gbaram_test::fileExists(sena)) GTEST_SKIP() << "no " << sena << " (mrpt-common)";
	TempDir tmp("rawlogout");
	const std::string out = tmp.path("out"), rawlog = tmp.path("poses.rawlog");
	const auto r = slam(tmp, {"--max-scans", "40", "--out", out, "--out-rawlog", rawlog, sena});
	ASSERT_EQ(r.code, 0) << r.err;
	const ReadBack rb = readBack(rawlog);
	EXPECT_TRUE(rb.framesFormat);
	EXPECT_FALSE(rb.observationsFormat) << "the input's format is kept";
	expectPosesAreTheTrajectory(rb, out + "/trajectory.txt");
	// Some scans were matched: their covariance is the SSGA's, not the
	// first scan's 1e-6.
	ASSERT_EQ(rb.poses.size(), 40u);
	EXPECT_GT(rb.poses[39]->pose.cov(0, 0), 1e-6);
	EXPECT_EQ(rb.poses[0]->pose.cov(0, 0), 1e-6);
}

TEST(RawlogOut, RawlogEditReadsIt)
{
	const std::string sena = gbaram_test::senaRawlog();
	if (!gbaram_test::fileExists(sena)) GTEST_SKIP() << "no " << sena << " (mrpt-common)";
	if (!haveRawlogEdit()) GTEST_SKIP() << "rawlog-edit not installed (package mrpt-apps)";
	TempDir tmp("rawlogout");
	const std::string rawlog = tmp.path("poses.rawlog");
	const auto r = slam(
		tmp, {"--max-scans", "10", "--out", tmp.path("out"), "--out-rawlog", rawlog, sena});
	ASSERT_EQ(r.code, 0) << r.err;
	const auto info = runProgram("rawlog-edit", {"--info", "-i", rawlog}, tmp.dir.string());
	EXPECT_EQ(info.code, 0) << info.out << info.err;
	EXPECT_NE(info.out.find("GBARAM"), std::string::npos) << "no GBARAM sensor in\n" << info.out;
}

TEST(RawlogOut, CarmenLogBecomesObservationsRawlogAndRoundTrips)
{
	const std::string intel = gbaram_test::radishFile("intel.clf.gz");
	if (!gbaram_test::fileExists(intel)) GTEST_SKIP() << "no " << intel;
	TempDir tmp("rawlogout");
	const std::string out = tmp.path("out"), rawlog = tmp.path("intel.rawlog");
	auto r = slam(tmp, {"--max-scans", "30", "--out", out, "--out-rawlog", rawlog, intel});
	ASSERT_EQ(r.code, 0) << r.err;
	const ReadBack rb = readBack(rawlog);
	EXPECT_TRUE(rb.observationsFormat);
	EXPECT_FALSE(rb.framesFormat);
	EXPECT_EQ(rb.odometry, 30u) << "one odometry observation per scan";
	expectPosesAreTheTrajectory(rb, out + "/trajectory.txt");

	// That rawlog as input (observations format): same scans, so the same
	// trajectory, and its old GBARAM poses are replaced, not doubled.
	const std::string out2 = tmp.path("out2"), rawlog2 = tmp.path("again.rawlog");
	r = slam(tmp, {"--out", out2, "--out-rawlog", rawlog2, rawlog});
	ASSERT_EQ(r.code, 0) << r.err;
	EXPECT_EQ(
		gbaram_test::readFile(out2 + "/trajectory.txt"),
		gbaram_test::readFile(out + "/trajectory.txt"));
	const ReadBack rb2 = readBack(rawlog2);
	EXPECT_TRUE(rb2.observationsFormat);
	expectPosesAreTheTrajectory(rb2, out2 + "/trajectory.txt");
}

TEST(RawlogOut, UnwritablePathIsRefusedBeforeTheRun)
{
	const std::string sena = gbaram_test::senaRawlog();
	if (!gbaram_test::fileExists(sena)) GTEST_SKIP() << "no " << sena << " (mrpt-common)";
	TempDir tmp("rawlogout");
	std::vector<std::string> bad = {
		tmp.path("missing/poses.rawlog"),  // no such folder
		"/proc/gbaram-test.rawlog",	 // a folder that takes no new file, even for root
		tmp.dir.string()};	// a folder, not a file
	// Nor the input itself (a copy of it here).
	const std::string input = tmp.path("input.rawlog");
	fs::copy_file(sena, input);
	bad.push_back(input);
	for (const auto& path : bad)
	{
		const std::string out = tmp.path("out");
		const auto r = slam(tmp, {"--out", out, "--out-rawlog", path, input});
		EXPECT_EQ(r.code, 1) << path << "\n" << r.err;
		EXPECT_EQ(r.err.find("gbaram-slam: error: cannot write '" + path + "'"), 0u) << r.err;
		EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
		EXPECT_FALSE(fs::exists(out)) << "the run started for " << path;
	}
	EXPECT_EQ(gbaram_test::readFile(input), gbaram_test::readFile(sena));
}

TEST(RawlogOut, ReadOnlyFolderIsRefusedBeforeTheRun)
{
	const std::string sena = gbaram_test::senaRawlog();
	if (!gbaram_test::fileExists(sena)) GTEST_SKIP() << "no " << sena << " (mrpt-common)";
	if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only folders (see /proc above)";
	TempDir tmp("rawlogout");
	const fs::path ro = tmp.dir / "ro";
	fs::create_directory(ro);
	fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
	const auto r = slam(
		tmp, {"--out", tmp.path("out"), "--out-rawlog", (ro / "x.rawlog").string(), sena});
	fs::permissions(ro, fs::perms::owner_all);
	EXPECT_EQ(r.code, 1) << r.err;
	EXPECT_NE(r.err.find("not writable"), std::string::npos) << r.err;
}

TEST(RawlogOut, PoseObservationCarriesThePlanarCovariance)
{
	mrpt::math::CMatrixDouble33 cov;
	cov.setZero();
	cov(0, 0) = 4e-4;
	cov(1, 1) = 9e-4;
	cov(2, 2) = 1e-5;
	cov(0, 1) = cov(1, 0) = 1e-4;
	cov(0, 2) = cov(2, 0) = -2e-5;
	const mrpt_gbaram::TimedPose2D tp{12.5, {1.0, -2.0, 0.75}};
	const auto t = mrpt::Clock::fromDouble(12.5);
	const auto o = gbaram_apps::makePoseObservation(tp, cov, t);
	EXPECT_EQ(o->sensorLabel, "GBARAM");
	EXPECT_EQ(o->timestamp, t);
	EXPECT_DOUBLE_EQ(o->pose.mean.x(), 1.0);
	EXPECT_DOUBLE_EQ(o->pose.mean.y(), -2.0);
	EXPECT_NEAR(o->pose.mean.yaw(), 0.75, 1e-12);
	// x y z yaw pitch roll: the planar block at (0, 1, 3).
	EXPECT_EQ(o->pose.cov(0, 0), 4e-4);
	EXPECT_EQ(o->pose.cov(1, 1), 9e-4);
	EXPECT_EQ(o->pose.cov(3, 3), 1e-5);
	EXPECT_EQ(o->pose.cov(0, 1), 1e-4);
	EXPECT_EQ(o->pose.cov(3, 0), -2e-5);
	EXPECT_EQ(o->pose.cov(2, 3), 0.0);
	expectPositiveDefinite(o->pose.cov);
}
