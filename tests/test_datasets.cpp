/* Dataset regressions: the builder with its DEFAULT parameters (what
 * gbaram-slam runs), odometry off unless stated, on real logs, scored
 * against ground truth:
 *  - SENA (MRPT's one-loop rawlog): the loop closes;
 *  - Intel, ACES, Freiburg 079 (Radish CARMEN logs): Kümmerle et al. 2009
 *    relation metric, mean translational error.
 * Each test skips (with the reason) when its file is missing. */
#include <gbaram_apps/RelationsFile.h>
#include <gbaram_apps/ScanSource.h>
#include <gtest/gtest.h>
#include <mrpt/core/Clock.h>
#include <mrpt/math/wrap2pi.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>
#include <mrpt_gbaram/RelationMetric.h>

#include <TestData.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

using mrpt_gbaram::CMetricMapBuilderGBARAM;
using mrpt_gbaram::TGBARAMParams;
using mrpt_gbaram::Trajectory;

namespace
{
// ---- Bounds. Set from the figures measured with the library in the
// working tree when this file was written (seed 1, default parameters, no
// odometry unless stated), times 1.5, so that a regression fails; the runs
// are deterministic (fixed seed), so the margin is for harmless changes.
// Tighten them when the method improves. Measured mean translational
// errors [m]: Intel 0.525, ACES 0.212, FR079 0.058, ACES with odometry
// 0.269 (an earlier state of the library that day: 1.635, 0.810, 0.275,
// 0.659). Published (DESIGN.md §6): Intel 0.220 (scan matching) .. 0.023
// (Cartographer), ACES 0.173 .. 0.038, FR079 0.258 .. 0.045.
constexpr double kIntelBoundM = 0.79;
constexpr double kAcesBoundM = 0.32;
constexpr double kFr079BoundM = 0.087;
constexpr double kAcesOdometryBoundM = 0.40;  // use_odometry = true
/** SENA ("one loop only") does NOT end where it started: its odometry
 * (76.4 m of path) puts the last pose 21.70 m and -106.7 deg from the
 * first, the scan matcher 18.97 m and -88.5 deg. So the test compares the
 * first-to-last distance with the odometry's: measured difference 2.73 m
 * (odometry drift included), bound x1.5. A weak check (the odometry is the
 * only reference): it catches a lost track, not a few percent of drift. */
constexpr double kSenaLoopBoundM = 4.1;

struct RunResult
{
	Trajectory traj;
	Trajectory odometry;  //!< the log's odometry at each scan, if it has it
	double seconds = 0;
	std::size_t scans = 0;
};

/** Runs the builder on every scan of `path`. */
RunResult runLog(const std::string& path, const TGBARAMParams& p)
{
	RunResult r;
	auto src = gbaram_apps::openScanSource(path, p.builder.sensor_label);
	CMetricMapBuilderGBARAM b(p);
	gbaram_apps::ScanRecord rec;
	const auto t0 = std::chrono::steady_clock::now();
	while (src->next(rec))
	{
		b.processScan(*rec.scan, rec.odometry);
		if (rec.odometry)
			r.odometry.push_back(
				{mrpt::Clock::toDouble(rec.scan->timestamp), rec.odometry->asTPose()});
		r.scans++;
	}
	r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
	r.traj = b.trajectory();
	return r;
}

/** Runs `log` with `p` and checks the relation metric against `bound`. */
void checkRelations(
	const std::string& log, const std::string& relations, const TGBARAMParams& p,
	double bound, const char* name)
{
	const std::string logPath = gbaram_test::radishFile(log);
	const std::string relPath = gbaram_test::radishFile(relations);
	if (!gbaram_test::fileExists(logPath)) GTEST_SKIP() << "dataset missing: " << logPath;
	if (!gbaram_test::fileExists(relPath)) GTEST_SKIP() << "relations missing: " << relPath;

	const auto rels = gbaram_apps::loadRelations(relPath);
	ASSERT_FALSE(rels.empty());
	const auto run = runLog(logPath, p);
	ASSERT_EQ(run.traj.size(), run.scans);
	const auto rep = mrpt_gbaram::evaluateRelations(run.traj, rels);
	std::printf(
		"[ dataset  ] %s: %zu scans in %.1f s; relations %zu, missing %zu; "
		"trans %.4f +- %.4f m (max %.3f), rot %.3f +- %.3f deg; bound %.4f\n",
		name, run.scans, run.seconds, rep.relations, rep.missing, rep.trans_m.mean,
		rep.trans_m.std, rep.trans_m.max, rep.rot_deg.mean, rep.rot_deg.std, bound);
	EXPECT_EQ(rep.missing, 0u);
	EXPECT_EQ(rep.relations, rels.size());
	EXPECT_LT(rep.trans_m.mean, bound) << name;
}
}  // namespace

TEST(Datasets, SenaLoopCloses)
{
	const std::string path = gbaram_test::senaRawlog();
	if (!gbaram_test::fileExists(path)) GTEST_SKIP() << "dataset missing: " << path;
	const auto run = runLog(path, TGBARAMParams{});
	ASSERT_GT(run.traj.size(), 100u);
	ASSERT_EQ(run.odometry.size(), run.traj.size()) << "SENA has odometry on every scan";
	const auto& a = run.traj.front().pose;
	const auto& b = run.traj.back().pose;
	const auto& oa = run.odometry.front().pose;
	const auto& ob = run.odometry.back().pose;
	double odoLen = 0;
	for (std::size_t i = 1; i < run.odometry.size(); i++)
		odoLen += std::hypot(
			run.odometry[i].pose.x - run.odometry[i - 1].pose.x,
			run.odometry[i].pose.y - run.odometry[i - 1].pose.y);
	const double dEst = std::hypot(b.x - a.x, b.y - a.y);
	const double dOdo = std::hypot(ob.x - oa.x, ob.y - oa.y);
	std::printf(
		"[ dataset  ] SENA: %zu scans in %.1f s; odometry path %.2f m, first-last %.3f m "
		"(dphi %.2f deg); estimate first-last %.3f m (dphi %.2f deg)\n",
		run.scans, run.seconds, odoLen, dOdo,
		mrpt::RAD2DEG(mrpt::math::wrapToPi(ob.phi - oa.phi)), dEst,
		mrpt::RAD2DEG(mrpt::math::wrapToPi(b.phi - a.phi)));
	EXPECT_LT(std::abs(dEst - dOdo), kSenaLoopBoundM);
}

TEST(Datasets, IntelRelations)
{
	checkRelations("intel.clf.gz", "intel.relations", TGBARAMParams{}, kIntelBoundM, "Intel");
}

TEST(Datasets, AcesRelations)
{
	checkRelations("aces.clf.gz", "aces.relations", TGBARAMParams{}, kAcesBoundM, "ACES");
}

TEST(Datasets, Fr079Relations)
{
	checkRelations("fr079.clf.gz", "fr079.relations", TGBARAMParams{}, kFr079BoundM, "FR079");
}

TEST(Datasets, AcesRelationsWithOdometry)
{
	TGBARAMParams p;
	p.builder.use_odometry = true;
	checkRelations("aces.clf.gz", "aces.relations", p, kAcesOdometryBoundM, "ACES+odometry");
}
