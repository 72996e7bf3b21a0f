/* Tests of CSSGAMatcher, the SSGA behind MRPT's map-alignment interface,
 * used the way MRPT code uses CICP: through the base class. */
#include <ErrorOf.h>
#include <TestData.h>
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFile.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/core/bits_math.h>
#include <mrpt/maps/CMultiMetricMap.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/math/wrap2pi.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/poses/CPose3DPDFGaussian.h>
#include <mrpt/poses/CPosePDFGaussian.h>
#include <mrpt/slam/CMetricMapsAlignmentAlgorithm.h>
#include <mrpt_gbaram/CSSGAMatcher.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include "SimWorld.h"

using gbaram_test::makeRoomWorld;
using gbaram_test::simulateScanAt;
using mrpt::maps::COccupancyGridMap2D;
using mrpt::maps::CSimplePointsMap;
using mrpt::math::TPose2D;
using mrpt::poses::CPose2D;
using mrpt::poses::CPose3D;
using mrpt::poses::CPosePDFGaussian;
using mrpt::slam::CMetricMapsAlignmentAlgorithm;
using mrpt::slam::TMetricMapAlignmentResult;
using mrpt_gbaram::CSSGAMatcher;

namespace
{
/** The scan's points in the robot frame. */
CSimplePointsMap pointsOf(const mrpt::obs::CObservation2DRangeScan& scan)
{
	CSimplePointsMap pts;
	pts.insertObservation(scan);
	return pts;
}

const TPose2D kTruth(2.6, 2.3, 0.35);
const CPose2D kGuess(kTruth.x + 0.2, kTruth.y + 0.1, kTruth.phi + mrpt::DEG2RAD(5.0));

double angDiff(double a, double b)
{
	return std::abs(mrpt::math::wrapToPi(a - b));
}

void expectPositiveDefinite(const mrpt::math::CMatrixDouble33& cov)
{
	for (int i = 0; i < 3; i++) EXPECT_GT(cov(i, i), 0.0) << i;
	EXPECT_GT(cov.det(), 0.0);
	const Eigen::Matrix3d m = cov.asEigen();
	EXPECT_NEAR((m - m.transpose()).norm(), 0.0, 1e-12);  // symmetric
	Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(m);
	EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
}

/** A copy of the result (the returned pointer may be a temporary). */
CPosePDFGaussian asGaussian(const mrpt::poses::CPosePDF::Ptr& p)
{
	const auto* g = dynamic_cast<const CPosePDFGaussian*>(p.get());
	if (!g) throw std::runtime_error("Align did not return a CPosePDFGaussian");
	return *g;
}

/** Shared scene: the world, the scan at the truth and its points. The world
 * has 2 cm cells: simulated beams end on the near face of a wall cell while
 * the match field peaks at cell centres, a bias of up to half a cell. */
struct Scene
{
	COccupancyGridMap2D world = makeRoomWorld(0.02f);
	mrpt::obs::CObservation2DRangeScan::Ptr scan = simulateScanAt(world, kTruth, 1);
	CSimplePointsMap points = pointsOf(*scan);
};
}  // namespace

TEST(CSSGAMatcher, AlignsPointsToGridThroughBaseClass)
{
	Scene s;
	ASSERT_GT(s.points.size(), 300u);
	CSSGAMatcher matcher;
	matcher.options.seed = 1;
	CMetricMapsAlignmentAlgorithm* alg = &matcher;

	CSSGAMatcher::TReturnInfo info;
	const auto pdf = alg->Align(
		&s.world, &s.points, kGuess, std::ref(static_cast<TMetricMapAlignmentResult&>(info)));
	ASSERT_TRUE(pdf);
	const auto g = asGaussian(pdf);
	EXPECT_NEAR(g.mean.x(), kTruth.x, 0.02);
	EXPECT_NEAR(g.mean.y(), kTruth.y, 0.02);
	EXPECT_LT(angDiff(g.mean.phi(), kTruth.phi), mrpt::DEG2RAD(0.5));
	expectPositiveDefinite(g.cov);
	// The population's spread: well under the initial error (0.2 m, 5 deg).
	EXPECT_LT(std::sqrt(g.cov(0, 0)), 0.1);
	EXPECT_LT(std::sqrt(g.cov(2, 2)), mrpt::DEG2RAD(5.0));

	EXPECT_GT(info.goodness, 0.0);
	EXPECT_LE(info.goodness, 1.0);
	EXPECT_GT(info.goodness, 0.8);	// a clean simulated scan fits well
	EXPECT_NEAR(info.goodness * static_cast<double>(s.points.size()), info.fitness, 1e-6);
	EXPECT_GT(info.evaluations, 0u);
	EXPECT_GT(info.generations, 0u);
	EXPECT_GT(info.executionTime, 0.0);

	// A plain TMetricMapAlignmentResult works too (only the time is set).
	TMetricMapAlignmentResult plain;
	const auto pdf2 = alg->Align(&s.world, &s.points, kGuess, plain);
	EXPECT_GT(plain.executionTime, 0.0);
	// Same seed every call: the same answer.
	const auto g2 = asGaussian(pdf2);
	EXPECT_DOUBLE_EQ(g2.mean.x(), g.mean.x());
	EXPECT_DOUBLE_EQ(g2.mean.y(), g.mean.y());
	EXPECT_DOUBLE_EQ(g2.mean.phi(), g.mean.phi());
	// And without outInfo at all.
	const auto g3 = asGaussian(alg->Align(&s.world, &s.points, kGuess));
	EXPECT_DOUBLE_EQ(g3.mean.x(), g.mean.x());
}

TEST(CSSGAMatcher, AlignPDFUsesTheGuessMean)
{
	Scene s;
	CSSGAMatcher matcher;
	matcher.options.seed = 1;
	CMetricMapsAlignmentAlgorithm* alg = &matcher;
	CPosePDFGaussian guess;
	guess.mean = CPose2D(kTruth.x - 0.15, kTruth.y + 0.12, kTruth.phi - mrpt::DEG2RAD(4.0));
	const auto g = asGaussian(alg->AlignPDF(&s.world, &s.points, guess));
	EXPECT_NEAR(g.mean.x(), kTruth.x, 0.02);
	EXPECT_NEAR(g.mean.y(), kTruth.y, 0.02);
	EXPECT_LT(angDiff(g.mean.phi(), kTruth.phi), mrpt::DEG2RAD(0.5));
}

TEST(CSSGAMatcher, MultiMetricMapHoldingTheGrid)
{
	Scene s;
	mrpt::maps::CMultiMetricMap mm;
	mm.maps.push_back(COccupancyGridMap2D::Create(s.world));
	CSSGAMatcher matcher;
	matcher.options.seed = 1;
	CMetricMapsAlignmentAlgorithm* alg = &matcher;
	const auto g = asGaussian(alg->Align(&mm, &s.points, kGuess));
	EXPECT_NEAR(g.mean.x(), kTruth.x, 0.02);
	EXPECT_NEAR(g.mean.y(), kTruth.y, 0.02);
	EXPECT_LT(angDiff(g.mean.phi(), kTruth.phi), mrpt::DEG2RAD(0.5));
	expectPositiveDefinite(g.cov);
	// The same grid, so the same answer as with the grid itself.
	const auto gd = asGaussian(alg->Align(&s.world, &s.points, kGuess));
	EXPECT_DOUBLE_EQ(g.mean.x(), gd.mean.x());
	EXPECT_DOUBLE_EQ(g.mean.y(), gd.mean.y());
	EXPECT_DOUBLE_EQ(g.mean.phi(), gd.mean.phi());
}

TEST(CSSGAMatcher, PointsMapAsReference)
{
	const auto world = makeRoomWorld(0.02f);
	// The reference: a scan taken at A, its points in the world frame.
	const TPose2D A(3.2, 2.0, -0.4);
	const auto scanA = simulateScanAt(world, A, 5);
	CSimplePointsMap ref;
	ref.insertObservation(*scanA, CPose3D(mrpt::poses::CPose2D(A)));
	ASSERT_GT(ref.size(), 300u);
	// The scan to align, taken at B, in the robot frame.
	const TPose2D B(2.6, 2.5, 0.3);
	const auto scanB = simulateScanAt(world, B, 6);
	const CSimplePointsMap pts = pointsOf(*scanB);

	CSSGAMatcher matcher;
	matcher.options.seed = 1;
	CMetricMapsAlignmentAlgorithm* alg = &matcher;
	CSSGAMatcher::TReturnInfo info;
	const CPose2D guess(B.x + 0.2, B.y - 0.1, B.phi + mrpt::DEG2RAD(5.0));
	const auto g = asGaussian(
		alg->Align(&ref, &pts, guess, std::ref(static_cast<TMetricMapAlignmentResult&>(info))));
	EXPECT_NEAR(g.mean.x(), B.x, 0.03);
	EXPECT_NEAR(g.mean.y(), B.y, 0.03);
	EXPECT_LT(angDiff(g.mean.phi(), B.phi), mrpt::DEG2RAD(0.75));
	expectPositiveDefinite(g.cov);
	EXPECT_GT(info.goodness, 0.5);
	EXPECT_LE(info.goodness, 1.0);
}

TEST(CSSGAMatcher, WrongMapTypesThrow)
{
	Scene s;
	CSSGAMatcher matcher;
	matcher.options.seed = 1;
	CMetricMapsAlignmentAlgorithm* alg = &matcher;
	// m2 must be a points map.
	try
	{
		alg->Align(&s.world, &s.world, kGuess);
		FAIL() << "a grid as m2 was accepted";
	}
	catch (const std::exception& e)
	{
		EXPECT_NE(std::string(e.what()).find("CPointsMap"), std::string::npos) << e.what();
	}
	EXPECT_ANY_THROW(alg->Align(&s.world, nullptr, kGuess));
	// m1: a multi-map without a grid or points is not a reference.
	mrpt::maps::CMultiMetricMap empty;
	try
	{
		alg->Align(&empty, &s.points, kGuess);
		FAIL() << "an empty CMultiMetricMap as m1 was accepted";
	}
	catch (const std::exception& e)
	{
		EXPECT_NE(std::string(e.what()).find("COccupancyGridMap2D"), std::string::npos) << e.what();
	}
	// An empty scan.
	CSimplePointsMap none;
	EXPECT_ANY_THROW(alg->Align(&s.world, &none, kGuess));
}

TEST(CSSGAMatcher, Align3DEstimatesXYYawAndKeepsTheRest)
{
	Scene s;
	CSSGAMatcher matcher;
	matcher.options.seed = 1;
	CMetricMapsAlignmentAlgorithm* alg = &matcher;
	const CPose3D guess3(kGuess.x(), kGuess.y(), 0.3, kGuess.phi(), 0.0, 0.0);
	const auto pdf = alg->Align3D(&s.world, &s.points, guess3);
	ASSERT_TRUE(pdf);
	const auto* g = dynamic_cast<const mrpt::poses::CPose3DPDFGaussian*>(pdf.get());
	ASSERT_NE(g, nullptr);
	EXPECT_NEAR(g->mean.x(), kTruth.x, 0.02);
	EXPECT_NEAR(g->mean.y(), kTruth.y, 0.02);
	EXPECT_LT(angDiff(g->mean.yaw(), kTruth.phi), mrpt::DEG2RAD(0.5));
	EXPECT_DOUBLE_EQ(g->mean.z(), 0.3);
	EXPECT_NEAR(g->mean.pitch(), 0.0, 1e-12);
	EXPECT_NEAR(g->mean.roll(), 0.0, 1e-12);
	// The (x, y, yaw) block of the covariance is the planar one.
	mrpt::math::CMatrixDouble33 c;
	const int idx[3] = {0, 1, 3};
	for (int a = 0; a < 3; a++)
		for (int b = 0; b < 3; b++) c(a, b) = g->cov(idx[a], idx[b]);
	expectPositiveDefinite(c);
	// Same as the planar alignment from the same guess.
	const auto g2 = asGaussian(alg->Align(&s.world, &s.points, kGuess));
	EXPECT_NEAR(g->mean.x(), g2.mean.x(), 1e-9);
	EXPECT_NEAR(g->mean.y(), g2.mean.y(), 1e-9);
	EXPECT_NEAR(c(0, 0), g2.cov(0, 0), 1e-15);
}

// ---- CSSGAMatcher::TOptions as an MRPT CLoadableOptions ----

namespace
{
std::string dumpOptions(const CSSGAMatcher::TOptions& o, const std::string& section)
{
	mrpt::config::CConfigFileMemory m;
	o.saveToConfigFile(m, section);
	return m.getContent();
}
}  // namespace

TEST(CSSGAMatcherOptions, SaveThenLoadGivesTheSameOptions)
{
	CSSGAMatcher::TOptions o;
	o.ssga.population = 77;
	o.ssga.max_offspring = 900;
	o.ssga.alpha_phi = mrpt::DEG2RAD(4.0);
	o.matcher.refine = true;
	o.matcher.recovery_score = 0.25;
	o.grid.field_sigma = 0.3;
	o.grid.resolution = 0.1;
	o.seed = 42;
	mrpt::config::CConfigFileMemory saved;
	o.saveToConfigFile(saved, "MY_SSGA");
	// Read back as a file is (the padded names are trimmed by the parser).
	const mrpt::config::CConfigFileMemory ini(saved.getContent());

	CSSGAMatcher::TOptions back;
	back.loadFromConfigFile(ini, "MY_SSGA");
	EXPECT_EQ(back.ssga.population, 77u);
	EXPECT_EQ(back.ssga.max_offspring, 900u);
	EXPECT_NEAR(back.ssga.alpha_phi, mrpt::DEG2RAD(4.0), 1e-12);
	EXPECT_TRUE(back.matcher.refine);
	EXPECT_DOUBLE_EQ(back.matcher.recovery_score, 0.25);
	EXPECT_DOUBLE_EQ(back.grid.field_sigma, 0.3);
	EXPECT_DOUBLE_EQ(back.grid.resolution, 0.1);
	EXPECT_EQ(back.seed, 42u);
	EXPECT_EQ(dumpOptions(back, "S"), dumpOptions(o, "S"));
	// Through the base class, as MRPT code loads any options struct.
	CSSGAMatcher m;
	mrpt::config::CLoadableOptions& base = m.options;
	base.loadFromConfigFile(ini, "MY_SSGA");
	EXPECT_EQ(m.options.ssga.population, 77u);
	EXPECT_EQ(m.options.seed, 42u);
}

TEST(CSSGAMatcherOptions, MissingKeysKeepTheirValues)
{
	mrpt::config::CConfigFileMemory ini;
	ini.setContent("[SSGA]\npopulation = 50\n");
	CSSGAMatcher::TOptions o;
	o.seed = 9;
	o.matcher.refine = true;
	o.loadFromConfigFile(ini, "SSGA");
	EXPECT_EQ(o.ssga.population, 50u);
	EXPECT_EQ(o.seed, 9u);
	EXPECT_TRUE(o.matcher.refine);
	EXPECT_EQ(o.ssga.max_offspring, mrpt_gbaram::TSSGAOptions().max_offspring);
}

TEST(CSSGAMatcherOptions, BadValueIsRefusedNamingSectionAndKey)
{
	struct Case
	{
		const char* text;
		const char* key;
	};
	for (const Case& c :
		 {Case{"population = 1", "population"}, Case{"field_sigma = -0.1", "field_sigma"},
		  Case{"recovery_spread_xy = 0", "recovery_spread_xy"},
		  Case{"grid_update = sideways", "grid_update"}})
	{
		mrpt::config::CConfigFileMemory ini;
		ini.setContent(std::string("[ALIGN]\n") + c.text + "\n");
		CSSGAMatcher::TOptions o;
		const std::string what = gbaram_test::errorOf<std::invalid_argument>(
			[&] { o.loadFromConfigFile(ini, "ALIGN"); });
		EXPECT_EQ(what.rfind(std::string("[ALIGN] ") + c.key + ":", 0), 0u) << what;
	}
	CSSGAMatcher::TOptions o;
	o.ssga.crossover_best_prob = 2;
	const std::string what = gbaram_test::errorOf<std::invalid_argument>([&] { o.validate("X"); });
	EXPECT_EQ(what.rfind("[X] crossover_best_prob:", 0), 0u) << what;
}

TEST(CSSGAMatcherOptions, ReadsTheShippedIniSsgaSection)
{
	const std::string file = gbaram_test::configDir() + "/gbaram-slam.ini";
	ASSERT_TRUE(gbaram_test::fileExists(file)) << file;
	mrpt::config::CConfigFile ini(file);
	CSSGAMatcher::TOptions o;
	o.ssga.population = 3;	// overwritten by the file
	o.loadFromConfigFile(ini, "SSGA");
	// What the file's [SSGA] says (and what gbaram-slam reads from it).
	mrpt_gbaram::TSSGAOptions expected;
	expected.loadFromConfigFile(ini, "SSGA");
	EXPECT_EQ(o.ssga.population, expected.population);
	EXPECT_EQ(o.ssga.population, 120u);
	EXPECT_EQ(o.ssga.max_offspring, 2000u);
	EXPECT_NEAR(o.ssga.init_sigma_phi, mrpt::DEG2RAD(4.5), 1e-12);
	// The [MATCHER] and [GRID] keys are not in [SSGA]: defaults stay.
	EXPECT_EQ(o.matcher.recovery_score, mrpt_gbaram::TMatcherOptions().recovery_score);
	EXPECT_EQ(o.grid.field_sigma, mrpt_gbaram::TGridOptions().field_sigma);
}
