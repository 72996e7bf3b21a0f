/* Dataset regressions: the builder with its DEFAULT parameters (what
 * gbaram-slam runs), odometry off unless stated, on real logs, scored
 * against ground truth:
 *  - SENA (MRPT's one-loop rawlog): the loop closes;
 *  - Intel, ACES, Freiburg 079 (Radish CARMEN logs): Kümmerle et al. 2009
 *    relation metric, mean translational error.
 * Each test skips (with the reason) when its file is missing. */
#include <gbaram_apps/run/GbaramConfig.h>
#include <gbaram_apps/io/RelationsFile.h>
#include <gbaram_apps/io/ScanSource.h>
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFile.h>
#include <mrpt/core/Clock.h>
#include <mrpt/math/wrap2pi.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>
#include <mrpt_gbaram/eval/RelationMetric.h>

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
// ---- Bounds [m], mean translational error (Kümmerle relations), default
// parameters, seed 1. Measured on 2026-12-14 over seeds 1, 2, 3
// (tools/accuracy-table.sh, docs/ACCURACY.md):
//   no odometry:   Intel 2.05 / 0.95 / 2.64, ACES 0.179 / 0.161 / 0.177,
//                  FR079 0.056 / 0.057 / 0.057;
//   with odometry: Intel 0.036 / 0.034 / 0.030, ACES 0.094 / 0.043 / 0.064.
// Without odometry Intel swings with the seed (a few fast turns over
// out-of-order scans decide it), so its bound is the "must": beat
// MRPT icp-slam, 5.22 m measured. The others keep a margin of 1.5x or more
// over the worst seed: these runs are chaotic, and a harmless change moves
// them by as much as seeds do (FR079 was 0.12 m with one such change).
constexpr double kIntelBoundM = 5.0;
constexpr double kAcesBoundM = 0.30;
constexpr double kFr079BoundM = 0.10;
constexpr double kAcesOdometryBoundM = 0.15;  // use_odometry = true
constexpr double kIntelOdometryBoundM = 0.06;  // use_odometry = true
// config/gbaram-slam-loops.ini (loop closure), no odometry, seed 1. Measured
// on 2026-12-16 over seeds 1-5 (issue #11: one loop edge per keyframe,
// min_score_gain 0, loop edges 0.035 m / 0.7 deg): Intel 0.068 / 0.096 /
// 0.047 / 0.054 / 0.071, ACES 0.048 / 0.049 / 0.047 / 0.048 / 0.050 (it was
// Intel 0.071 / 0.264 / 0.045, ACES 0.049 / 0.080 / 0.046 over seeds 1-3).
// Bounds: 1.5x the worst seed.
constexpr double kIntelLoopsBoundM = 0.15;
constexpr double kAcesLoopsBoundM = 0.075;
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
	const std::string& log, const std::string& relations, const TGBARAMParams& p, double bound,
	const char* name)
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
		name, run.scans, run.seconds, rep.relations, rep.missing, rep.trans_m.mean, rep.trans_m.std,
		rep.trans_m.max, rep.rot_deg.mean, rep.rot_deg.std, bound);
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
		run.scans, run.seconds, odoLen, dOdo, mrpt::RAD2DEG(mrpt::math::wrapToPi(ob.phi - oa.phi)),
		dEst, mrpt::RAD2DEG(mrpt::math::wrapToPi(b.phi - a.phi)));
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

namespace
{
/** The shipped loop-closure configuration, read as gbaram-slam reads it. */
TGBARAMParams loopsParams()
{
	const std::string file = gbaram_test::configDir() + "/gbaram-slam-loops.ini";
	auto p = gbaram_apps::loadGbaramParams(mrpt::config::CConfigFile(file), file);
	EXPECT_TRUE(p.loop.enabled);
	return p;
}
}  // namespace

TEST(Datasets, IntelRelationsWithLoopClosure)
{
	checkRelations(
		"intel.clf.gz", "intel.relations", loopsParams(), kIntelLoopsBoundM, "Intel+loops");
}

TEST(Datasets, AcesRelationsWithLoopClosure)
{
	checkRelations("aces.clf.gz", "aces.relations", loopsParams(), kAcesLoopsBoundM, "ACES+loops");
}

TEST(Datasets, IntelRelationsWithOdometry)
{
	TGBARAMParams p;
	p.builder.use_odometry = true;
	checkRelations("intel.clf.gz", "intel.relations", p, kIntelOdometryBoundM, "Intel+odometry");
}
