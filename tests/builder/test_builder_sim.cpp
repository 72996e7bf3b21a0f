/* CMetricMapBuilderGBARAM on a world simulated here: the SimWorld corridor
 * loop (24 m x 16 m ring, 2 m wide corridors, ~70 m per loop), driven once
 * counter-clockwise at 0.5 m/s, scanned at 10 Hz by a 1081-beam / 270 deg
 * laser with Gaussian range noise, and NO odometry. Ground truth is the
 * simulated path, never the builder's own output (except where two runs are
 * compared with each other: determinism, input paths, odometry switch). */
#include <gtest/gtest.h>
#include <mrpt/img/CImage.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPosePDFGaussian.h>
#include <mrpt/math/wrap2pi.h>
#include <mrpt/system/datetime.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>
#include <mrpt_gbaram/eval/MapPicture.h>
#include <mrpt_gbaram/eval/RelationMetric.h>
#include <mrpt_gbaram/eval/TrajectoryError.h>

#include <Pixels.h>
#include <SimWorld.h>
#include <TestData.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

namespace fs = std::filesystem;
using mrpt::math::TPose2D;
using mrpt_gbaram::CMetricMapBuilderGBARAM;
using mrpt_gbaram::TGBARAMParams;
using mrpt_gbaram::Trajectory;

namespace
{
using ScanList = std::vector<mrpt::obs::CObservation2DRangeScan::Ptr>;

/** The simulated data, made once for the whole file. */
struct SimData
{
	mrpt::maps::COccupancyGridMap2D world;
	Trajectory gt;
	ScanList scans;
};

const SimData& sim()
{
	static const SimData d = [] {
		SimData s;
		s.world = gbaram_test::makeCorridorLoopWorld();
		gbaram_test::TrajectoryOptions to;	// 1 loop, v = 0.5 m/s, 10 Hz
		s.gt = gbaram_test::makeLoopTrajectory(to);
		gbaram_test::ScanSimOptions so;	 // 1081 beams over 270 deg
		so.rangeNoiseStd = 0.015;  // in the 0.01-0.02 m range of real lasers
		so.seed = 7;
		s.scans = gbaram_test::simulateScans(s.world, s.gt, so);
		return s;
	}();
	return d;
}

TGBARAMParams params(uint64_t seed = 1)
{
	TGBARAMParams p;  // the defaults: what gbaram-slam runs
	p.builder.seed = seed;
	return p;
}

/** Runs the builder on scans [0, n) through processScan(). */
std::unique_ptr<CMetricMapBuilderGBARAM> runScans(const TGBARAMParams& p, std::size_t n = 0)
{
	const auto& s = sim().scans;
	if (n == 0 || n > s.size()) n = s.size();
	auto b = std::make_unique<CMetricMapBuilderGBARAM>(p);
	for (std::size_t i = 0; i < n; i++) b->processScan(*s[i]);
	return b;
}

/** The truth expressed in the frame the builder starts in (its first pose
 * is the origin, and the first scan is taken at gt[0]). */
TPose2D gtInBuilderFrame(std::size_t i)
{
	return mrpt_gbaram::relativePose(sim().gt[0].pose, sim().gt[i].pose);
}

/** Bitwise equality of two trajectories (times and poses). */
::testing::AssertionResult sameTrajectory(const Trajectory& a, const Trajectory& b)
{
	if (a.size() != b.size())
		return ::testing::AssertionFailure() << "sizes differ: " << a.size() << " vs " << b.size();
	for (std::size_t i = 0; i < a.size(); i++)
		if (a[i].t != b[i].t || a[i].pose.x != b[i].pose.x || a[i].pose.y != b[i].pose.y ||
			a[i].pose.phi != b[i].pose.phi)
			return ::testing::AssertionFailure()
				<< "pose " << i << " differs: " << a[i].pose.asString() << " vs "
				<< b[i].pose.asString();
	return ::testing::AssertionSuccess();
}

/** The run every accuracy test looks at (default params, seed 1). */
const CMetricMapBuilderGBARAM& baseline()
{
	static const auto b = [] {
		const auto t0 = std::chrono::steady_clock::now();
		auto r = runScans(params(1));
		std::printf(
			"[ sim      ] %zu scans in %.1f s\n", sim().scans.size(),
			std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
		return r;
	}();
	return *b;
}
}  // namespace

// ---- Bounds. The loop is 70 m long, driven with no odometry, in a world
// with exact geometry (range noise 0.015 m). Measured with the default
// parameters (2026-12-14): ATE rmse 0.105 m (seed 1) and 0.223 m (seed
// 12345); loop closure 0.021 m / 0.12 deg; re-localization 0.052 m.
// Bounds: about 1.5x the worse seed for the ATE, and the loop/relocalization
// bounds keep a margin of several times the measured value. Before the
// MRPT beam-spacing fix (GridMapper.cpp, mrptInsertionCopy) this test
// measured ATE 0.46 m and a 1.22 m / 8.8 deg loop error, and failed.
/** ATE rmse over the whole loop [m]. */
constexpr double kAteRmseBoundM = 0.35;
/** Final pose vs start pose (relative to the truth's own gap) [m], [deg]. */
constexpr double kLoopCloseBoundM = 0.25;
constexpr double kLoopCloseBoundDeg = 1.0;
/** Re-localization of one scan against a prior map [m], [deg]. */
constexpr double kRelocBoundM = 0.10;
constexpr double kRelocBoundDeg = 1.0;

TEST(BuilderSim, ProcessScanAccuracy)
{
	const auto& b = baseline();
	const auto& tr = b.trajectory();
	ASSERT_EQ(tr.size(), sim().gt.size());
	const auto ate = mrpt_gbaram::absoluteTrajectoryError(tr, sim().gt);
	std::printf(
		"[ sim      ] ATE rmse %.4f m, mean %.4f, max %.4f (loop %.1f m); bound %.3f\n", ate.rmse_m,
		ate.mean_m, ate.max_m, gbaram_test::loopLength(), kAteRmseBoundM);
	EXPECT_EQ(ate.missing, 0u);
	EXPECT_EQ(ate.matched, tr.size());
	EXPECT_LT(ate.rmse_m, kAteRmseBoundM);
	EXPECT_EQ(b.scansSkipped(), 0u);
}

TEST(BuilderSim, LoopCloses)
{
	const auto& tr = baseline().trajectory();
	// The truth ends at most v/hz = 5 cm short of the start; compare the
	// estimated first-to-last motion with the true one.
	const auto fin = mrpt_gbaram::relativePose(tr.front().pose, tr.back().pose);
	const auto fgt = gtInBuilderFrame(sim().gt.size() - 1);
	ASSERT_LT(std::hypot(fgt.x, fgt.y), 0.051);
	const double dxy = std::hypot(fin.x - fgt.x, fin.y - fgt.y);
	const double dphi = mrpt::RAD2DEG(std::abs(mrpt::math::wrapToPi(fin.phi - fgt.phi)));
	std::printf(
		"[ sim      ] loop closure error %.4f m, %.3f deg; bounds %.3f m, %.2f deg\n", dxy, dphi,
		kLoopCloseBoundM, kLoopCloseBoundDeg);
	EXPECT_LT(dxy, kLoopCloseBoundM);
	EXPECT_LT(dphi, kLoopCloseBoundDeg);
}

TEST(BuilderSim, InputPathsGiveSameTrajectory)
{
	const auto& s = sim().scans;
	// Observation-only input.
	CMetricMapBuilderGBARAM obs(params(1));
	for (const auto& scan : s) obs.processObservation(scan);
	EXPECT_TRUE(sameTrajectory(obs.trajectory(), baseline().trajectory()));
	// Action/sensory-frame pairs with empty actions.
	CMetricMapBuilderGBARAM af(params(1));
	for (const auto& scan : s)
	{
		mrpt::obs::CActionCollection acts;
		mrpt::obs::CSensoryFrame sf;
		sf.insert(scan);
		af.processActionObservation(acts, sf);
	}
	EXPECT_TRUE(sameTrajectory(af.trajectory(), baseline().trajectory()));
}

TEST(BuilderSim, SameSeedSameTrajectory)
{
	const auto again = runScans(params(1));
	EXPECT_TRUE(sameTrajectory(again->trajectory(), baseline().trajectory()));
	// The same builder re-initialized gives the same again.
	auto b = runScans(params(1), 200);
	b->initialize();
	EXPECT_TRUE(b->trajectory().empty());
	for (const auto& scan : sim().scans) b->processScan(*scan);
	EXPECT_TRUE(sameTrajectory(b->trajectory(), baseline().trajectory()));
}

TEST(BuilderSim, OtherSeedStillAccurate)
{
	const auto b = runScans(params(12345));
	const auto& tr = b->trajectory();
	// The seed matters (otherwise this test would check nothing) ...
	EXPECT_FALSE(sameTrajectory(tr, baseline().trajectory()));
	// ... and the result is as good.
	const auto ate = mrpt_gbaram::absoluteTrajectoryError(tr, sim().gt);
	std::printf("[ sim      ] seed 12345: ATE rmse %.4f m, max %.4f\n", ate.rmse_m, ate.max_m);
	EXPECT_LT(ate.rmse_m, kAteRmseBoundM);
}

TEST(BuilderSim, RelocalizesAgainstInitialMap)
{
	mrpt::maps::CSimpleMap sm;
	baseline().getCurrentlyBuiltMap(sm);
	ASSERT_GT(sm.size(), 5u);
	// A scan from early in the loop (5 m in, where the first run's map is
	// still within ~2 cm of the truth), started 6 cm and 1.5 deg off.
	const std::size_t k = 100;
	const TPose2D truth = gtInBuilderFrame(k);
	mrpt::poses::CPosePDFGaussian x0(
		mrpt::poses::CPose2D(truth.x + 0.04, truth.y - 0.045, truth.phi + mrpt::DEG2RAD(1.5)));
	CMetricMapBuilderGBARAM b(params(3));
	b.initialize(sm, &x0);
	EXPECT_EQ(b.getCurrentlyBuiltMapSize(), sm.size());
	const auto out = b.processScan(*sim().scans[k]);
	EXPECT_TRUE(out.used);
	const auto p = b.currentPose();
	const double err = std::hypot(p.x - truth.x, p.y - truth.y);
	const double errPhi = mrpt::RAD2DEG(std::abs(mrpt::math::wrapToPi(p.phi - truth.phi)));
	std::printf(
		"[ sim      ] relocalized scan %zu: error %.4f m, %.3f deg (start 0.060 m, 1.5 deg)\n", k,
		err, errPhi);
	EXPECT_LT(err, kRelocBoundM);
	EXPECT_LT(errPhi, kRelocBoundDeg);
	ASSERT_EQ(b.trajectory().size(), 1u);
}

TEST(BuilderSim, KeyframesAlongTheLoop)
{
	mrpt::maps::CSimpleMap sm;
	baseline().getCurrentlyBuiltMap(sm);
	const auto& gt = sim().gt;
	const double loop = gbaram_test::loopLength();
	// One keyframe every keyframe_lin_distance of travel, or every
	// keyframe_ang_distance of turn (four 90 deg corners), whichever first.
	const auto& bo = params().builder;
	const double expected = loop / bo.keyframe_lin_distance + 2 * M_PI / bo.keyframe_ang_distance;
	std::printf("[ sim      ] %zu keyframes (about %.0f expected)\n", sm.size(), expected);
	EXPECT_GT(sm.size(), static_cast<std::size_t>(0.6 * expected));
	EXPECT_LT(sm.size(), static_cast<std::size_t>(1.3 * expected));
	const auto ate = mrpt_gbaram::absoluteTrajectoryError(baseline().trajectory(), gt);
	double lastT = -1;
	std::size_t lastIdx = 0;
	for (std::size_t i = 0; i < sm.size(); i++)
	{
		const auto [pdf, sf] = sm.get(i);
		ASSERT_TRUE(pdf && sf);
		auto scan = sf->getObservationByClass<mrpt::obs::CObservation2DRangeScan>();
		ASSERT_TRUE(scan);
		const double t = mrpt::Clock::toDouble(scan->timestamp);
		EXPECT_GT(t, lastT) << "keyframe " << i;
		lastT = t;
		// Where the truth was at that time: the keyframe's index along the
		// loop increases, and its pose is near the truth.
		const auto idx = mrpt_gbaram::nearestInTime(gt, t, 0.01);
		ASSERT_TRUE(idx.has_value());
		if (i > 0)
		{
			EXPECT_GT(*idx, lastIdx);
		}
		lastIdx = *idx;
		const auto aligned = mrpt_gbaram::composePose(
			ate.alignment, mrpt::poses::CPose2D(pdf->getMeanVal()).asTPose());
		EXPECT_LT(
			std::hypot(aligned.x - gt[*idx].pose.x, aligned.y - gt[*idx].pose.y), ate.max_m + 1e-3)
			<< "keyframe " << i;
	}
	EXPECT_GT(lastIdx, gt.size() * 9 / 10) << "keyframes stop before the end of the loop";
}

TEST(BuilderSim, GridHasWallsAndFreeCorridor)
{
	const auto* mm = baseline().getCurrentlyBuiltMetricMap();
	ASSERT_NE(mm, nullptr);
	const auto g = mm->mapByClass<mrpt::maps::COccupancyGridMap2D>();
	ASSERT_TRUE(g);
	const auto& w = sim().world;
	// The right-hand corridor (world x = 23, y = 4-10), seen up close by its
	// own pass only. (The end of the loop looks down the bottom one from
	// 10-14 m, up to 1-3 deg off at some seeds, and MRPT's ray update frees
	// its wall cells; LoopCloses bounds that drift.) World -> map frame: the
	// inverse of the best rigid alignment of the stretch's poses with the
	// truth; a global one would spread the drift of the whole loop.
	const auto& tr = baseline().trajectory();
	const auto& gt = sim().gt;
	Trajectory stretch;
	for (std::size_t i = 0; i < gt.size() && i < tr.size(); i++)
		if (gt[i].pose.x > 22.5 && gt[i].pose.y > 3.0 && gt[i].pose.y < 11.0)
			stretch.push_back(tr[i]);
	ASSERT_GT(stretch.size(), 100u);
	const auto ate = mrpt_gbaram::absoluteTrajectoryError(stretch, gt);
	const auto toMap = [&](double x, double y) {
		return mrpt_gbaram::relativePose(ate.alignment, TPose2D(x, y, 0));
	};
	// In the TRUE world, the first wall cell each side of the centre line;
	// the built map there, with slack for the drift and for MRPT's
	// laserScanSimulator (ranges in whole cell steps overshoot the wall).
	int walls = 0, wallsSeen = 0;
	for (double y = 4.25; y <= 10.0; y += 0.25)
	{
		const auto c = toMap(23.0, y);
		EXPECT_GT(g->getCell(g->x2idx(c.x), g->y2idx(c.y)), 0.5f)
			<< "centre line at world y=" << y << " not free";
		for (double dir : {-1.0, 1.0})
		{
			double x = 23.0;
			while (w.getCell(w.x2idx(x), w.y2idx(y)) > 0.5f) x += dir * 0.01;
			if (std::abs(x - 23.0) > 1.05) continue;  // a doorway or alcove
			walls++;
			float m = 1;
			const auto q = toMap(x, y);
			const int cx = g->x2idx(q.x), cy = g->y2idx(q.y);
			for (int dx = -4; dx <= 4; dx++)  // +-4 cells (0.2 m)
				for (int dy = -4; dy <= 4; dy++) m = std::min(m, g->getCell(cx + dx, cy + dy));
			if (m < 0.5f)
				wallsSeen++;
			else
				std::printf(
					"[ sim      ] wall at world (%.2f, %.2f) not occupied in the map (%.2f)\n", x,
					y, m);
		}
	}
	ASSERT_GT(walls, 30);
	EXPECT_GE(wallsSeen, walls * 9 / 10) << wallsSeen << " of " << walls << " wall cells occupied";
}

TEST(BuilderSim, SavesTheTrajectoryPicture)
{
	const fs::path dir = gbaram_test::makeTempDir("buildersim");
	const std::string file = (dir / "estimate.png").string();
	auto b = runScans(params(1), 200);
	ASSERT_NO_THROW(b->saveCurrentEstimationToImage(file));
	ASSERT_TRUE(fs::is_regular_file(file));
	mrpt::img::CImage img;
	ASSERT_TRUE(img.loadFromFile(file));
	// trajectory.png's picture: cropped and scaled like it, start and end
	// marked at the first and last poses.
	const auto pic = mrpt_gbaram::trajectoryPicture(b->grid(), b->trajectory());
	EXPECT_EQ(img.getWidth(), pic.image().getWidth());
	EXPECT_EQ(img.getHeight(), pic.image().getHeight());
	EXPECT_LE(std::max(img.getWidth(), img.getHeight()), 2000u);
	const auto& m = pic.mapper();
	const auto& first = b->trajectory().front().pose;
	const auto& last = b->trajectory().back().pose;
	EXPECT_TRUE(gbaram_test::sameColor(
		gbaram_test::colorAt(img, m.px(first.x), m.py(first.y)), mrpt_gbaram::MapPicture::kStart));
	EXPECT_TRUE(gbaram_test::sameColor(
		gbaram_test::colorAt(img, m.px(last.x), m.py(last.y)), mrpt_gbaram::MapPicture::kEnd));
	std::error_code ec;
	fs::remove_all(dir, ec);
}

TEST(BuilderSim, OdometryIgnoredUnlessEnabled)
{
	// Odometry with a heading drift of 2 deg per metre.
	const auto& gt = sim().gt;
	const std::size_t n = 300;
	std::vector<mrpt::poses::CPose2D> odo(n);
	for (std::size_t k = 1; k < n; k++)
	{
		const auto inc = mrpt_gbaram::relativePose(gt[k - 1].pose, gt[k].pose);
		odo[k] = odo[k - 1] +
			mrpt::poses::CPose2D(
					 inc.x, inc.y, inc.phi + mrpt::DEG2RAD(2.0) * std::hypot(inc.x, inc.y));
	}
	auto run = [&](bool useOdo) {
		auto p = params(1);
		p.builder.use_odometry = useOdo;
		CMetricMapBuilderGBARAM b(p);
		for (std::size_t k = 0; k < n; k++) b.processScan(*sim().scans[k], odo[k]);
		return b.trajectory();
	};
	const auto none = runScans(params(1), n);
	EXPECT_TRUE(sameTrajectory(run(false), none->trajectory()));
	// With it enabled the odometry does reach the prior (else the line above
	// would prove nothing).
	EXPECT_FALSE(sameTrajectory(run(true), none->trajectory()));
}

TEST(BuilderSim, PaperPresetRuns)
{
	const auto p = TGBARAMParams::paperPreset();
	EXPECT_EQ(p.ssga.population, 1000u);
	EXPECT_EQ(p.ssga.max_offspring, 500u);
	std::unique_ptr<CMetricMapBuilderGBARAM> b;
	ASSERT_NO_THROW(b = runScans(p, 100));
	EXPECT_EQ(b->trajectory().size(), 100u);
	EXPECT_EQ(b->scansProcessed(), 100u);
}
