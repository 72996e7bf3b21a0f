/* Tests of the fitness: eq. 6 on the paper's cell values, and the smoothed
 * match-field variant with its bilinear gradient. */
#include <gtest/gtest.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include "metric/Fitness.h"
#include <mrpt_gbaram/metric/GridMapper.h>
#include "metric/GridValues.h"
#include "metric/MatchField.h"
#include <mrpt_gbaram/metric/ScanBeams.h>

#include <cmath>
#include <random>
#include <utility>
#include <vector>

using mrpt::maps::COccupancyGridMap2D;
using mrpt::math::TPose2D;
using namespace mrpt_gbaram;

namespace
{
/** 8-bit log-odds storage: a stored paper value reads back within this. */
constexpr double kValTol = 0.02;

/** Beams with the given robot-frame endpoints (sensor at the origin). */
ScanBeams beamsAt(const std::vector<std::pair<double, double>>& pts)
{
	ScanBeams b;
	for (const auto& [x, y] : pts)
	{
		b.x.push_back(static_cast<float>(x));
		b.y.push_back(static_cast<float>(y));
		b.range.push_back(static_cast<float>(std::hypot(x, y)));
		b.angle.push_back(static_cast<float>(std::atan2(y, x)));
	}
	b.max_range = 30.0f;
	b.counts.total = b.counts.valid = pts.size();
	return b;
}

void setPaper(COccupancyGridMap2D& g, double x, double y, CellState s)
{
	g.setCell(g.x2idx(x), g.y2idx(y), paperToCell(paperValue(s)));
}
}  // namespace

// -------------------------------------------------------------- eq. 6 ----

TEST(FitnessPaper, SumOfCellValuesAtEndpoints)
{
	COccupancyGridMap2D g(-2.0f, 2.0f, -2.0f, 2.0f, 0.1f);
	// Cell centres at x.x5. Robot at (0.5, 0.3), heading 0.
	setPaper(g, 0.85, 0.35, CellState::Occupied);  // +1
	setPaper(g, 0.55, 0.95, CellState::Partial);  // +0.5
	setPaper(g, -0.25, 0.35, CellState::Empty);	 // -1
	// (0.55, -0.45) stays unknown: 0.
	const TPose2D pose(0.5, 0.3, 0.0);
	const auto b = beamsAt({{0.35, 0.05}, {0.05, 0.65}, {-0.75, 0.05}, {0.05, -0.75}});
	EXPECT_NEAR(fitnessPaper(g, b, pose), 1.0 + 0.5 - 1.0 + 0.0, 2 * kValTol);

	// Each term on its own.
	EXPECT_NEAR(fitnessPaper(g, beamsAt({{0.35, 0.05}}), pose), 1.0, kValTol);
	EXPECT_NEAR(fitnessPaper(g, beamsAt({{0.05, 0.65}}), pose), 0.5, kValTol);
	EXPECT_NEAR(fitnessPaper(g, beamsAt({{-0.75, 0.05}}), pose), -1.0, kValTol);
	EXPECT_NEAR(fitnessPaper(g, beamsAt({{0.05, -0.75}}), pose), 0.0, kValTol);
	// Two beams on the same occupied cell count twice.
	EXPECT_NEAR(fitnessPaper(g, beamsAt({{0.35, 0.05}, {0.33, 0.02}}), pose), 2.0, 2 * kValTol);
	// Shifting the pose by one cell moves every endpoint off its cell.
	EXPECT_NEAR(fitnessPaper(g, b, TPose2D(0.6, 0.3, 0.0)), 0.0, 2 * kValTol);
}

TEST(FitnessPaper, EndpointsOutsideTheGridContributeZero)
{
	COccupancyGridMap2D g(-2.0f, 2.0f, -2.0f, 2.0f, 0.1f);
	setPaper(g, 0.85, 0.35, CellState::Occupied);
	const TPose2D pose(0.5, 0.3, 0.0);
	const auto b = beamsAt({{0.35, 0.05}, {10.0, 0.0}, {0.0, -7.0}, {-3.0, 0.0}, {0.0, 1.75}});
	EXPECT_NEAR(fitnessPaper(g, b, pose), 1.0, kValTol);
	// All outside: exactly 0.
	EXPECT_DOUBLE_EQ(fitnessPaper(g, beamsAt({{10.0, 0.0}, {-9, -9}}), pose), 0.0);
	// An empty scan: 0.
	EXPECT_DOUBLE_EQ(fitnessPaper(g, ScanBeams(), pose), 0.0);
}

TEST(FitnessPaper, RotationByPiMirrorsEndpoints)
{
	COccupancyGridMap2D g(-2.0f, 2.0f, -2.0f, 2.0f, 0.1f);
	setPaper(g, 0.55, 0.35, CellState::Empty);
	setPaper(g, -0.55, -0.35, CellState::Occupied);
	setPaper(g, 1.25, -0.65, CellState::Partial);
	setPaper(g, -1.25, 0.65, CellState::Empty);
	const auto b = beamsAt({{0.55, 0.35}, {1.25, -0.65}});
	EXPECT_NEAR(fitnessPaper(g, b, TPose2D(0, 0, 0)), -1.0 + 0.5, 2 * kValTol);
	EXPECT_NEAR(fitnessPaper(g, b, TPose2D(0, 0, M_PI)), 1.0 - 1.0, 2 * kValTol);
	EXPECT_NEAR(fitnessPaper(g, beamsAt({{0.55, 0.35}}), TPose2D(0, 0, M_PI)), 1.0, kValTol);
	EXPECT_NEAR(fitnessPaper(g, beamsAt({{0.55, 0.35}}), TPose2D(0, 0, -M_PI)), 1.0, kValTol);
	// +90 deg: (0.55, 0.35) -> (-0.35, 0.55), unknown.
	EXPECT_NEAR(fitnessPaper(g, beamsAt({{0.55, 0.35}}), TPose2D(0, 0, M_PI / 2)), 0.0, kValTol);
}

TEST(FitnessPaper, MaxRangeAndInvalidBeamsDoNotCount)
{
	COccupancyGridMap2D g(-2.0f, 2.0f, -2.0f, 2.0f, 0.1f);
	// Five beams over 180 deg from (0.05, 0.05), heading 0: -90, -45, 0,
	// +45, +90 deg.
	mrpt::obs::CObservation2DRangeScan scan;
	scan.aperture = static_cast<float>(M_PI);
	scan.maxRange = 1.0f;
	scan.resizeScan(5);
	scan.setScanRange(0, 0.5f);	 // -90 deg: occupied, +1
	scan.setScanRange(1, 0.7f);	 // -45 deg: unknown, 0
	scan.setScanRange(2, 1.0f);	 // 0 deg: max range, on an occupied cell
	scan.setScanRange(3, 0.8f);	 // +45 deg: flagged invalid, on an occupied cell
	scan.setScanRange(4, 0.5f);	 // +90 deg: occupied, +1
	for (int i = 0; i < 5; i++) scan.setScanRangeValidity(i, true);
	scan.setScanRangeValidity(3, false);
	setPaper(g, 0.05, -0.45, CellState::Occupied);
	setPaper(g, 1.05, 0.05, CellState::Occupied);
	setPaper(
		g, 0.05 + 0.8 * std::cos(M_PI / 4), 0.05 + 0.8 * std::sin(M_PI / 4), CellState::Occupied);
	setPaper(g, 0.05, 0.55, CellState::Occupied);

	const ScanBeams b = makeScanBeams(scan);
	EXPECT_EQ(b.counts.max_range, 1u);
	EXPECT_EQ(b.counts.invalid_flag, 1u);
	ASSERT_EQ(b.size(), 3u);
	EXPECT_NEAR(fitnessPaper(g, b, TPose2D(0.05, 0.05, 0.0)), 2.0, 2 * kValTol);

	// With a longer max range the 1 m beam is a real return and counts.
	scan.maxRange = 2.0f;
	const ScanBeams b2 = makeScanBeams(scan);
	ASSERT_EQ(b2.size(), 4u);
	EXPECT_NEAR(fitnessPaper(g, b2, TPose2D(0.05, 0.05, 0.0)), 3.0, 3 * kValTol);
}

TEST(FitnessPaper, GridMapperPaperModeMatches)
{
	TGridOptions o;
	o.fitness = FitnessMode::Paper;
	GridMapper m(o);
	COccupancyGridMap2D g(-2.0f, 2.0f, -2.0f, 2.0f, 0.1f);
	setPaper(g, 0.85, 0.35, CellState::Occupied);
	setPaper(g, 0.55, 0.95, CellState::Partial);
	setPaper(g, -0.25, 0.35, CellState::Empty);
	m.setGrid(g);
	const auto b = beamsAt({{0.35, 0.05}, {0.05, 0.65}, {-0.75, 0.05}, {0.05, -0.75}});
	EXPECT_NEAR(m.fitness(b, TPose2D(0.5, 0.3, 0.0)), 0.5, 2 * kValTol);
	EXPECT_DOUBLE_EQ(GridMapper::maxFitness(4), 4.0);
}

// ---------------------------------------------------------- match field ----

namespace
{
/** A 4 x 4 m grid at 0.05 m and a field of sigma 0.1 m stamped at the cell
 * holding (1.025, 0.525). */
struct StampedField
{
	COccupancyGridMap2D grid{-2.0f, 2.0f, -2.0f, 2.0f, 0.05f};
	MatchField field{0.1};
	int cx = 0, cy = 0;
	double x = 1.025, y = 0.525;  // the stamped cell's centre
	StampedField()
	{
		field.syncGeometry(grid);
		cx = grid.x2idx(x);
		cy = grid.y2idx(y);
		field.stamp(cx, cy);
	}
};
double gauss(double d, double sigma)
{
	return std::exp(-d * d / (2 * sigma * sigma));
}
}  // namespace

TEST(MatchField, StampIsAGaussianOfTheCellDistance)
{
	StampedField s;
	ASSERT_NEAR(s.grid.idx2x(s.cx), s.x, 1e-5);
	EXPECT_EQ(s.field.stampedCount(), 1u);
	EXPECT_NEAR(s.field.at(s.cx, s.cy), 1.0, 1e-6);
	EXPECT_NEAR(s.field.at(s.cx + 2, s.cy + 1), gauss(std::hypot(0.10, 0.05), 0.1), 1e-5);
	EXPECT_NEAR(s.field.at(s.cx - 3, s.cy), gauss(0.15, 0.1), 1e-5);
	EXPECT_NEAR(s.field.at(s.cx, s.cy - 5), gauss(0.25, 0.1), 1e-5);  // 2.5 sigma
	EXPECT_FLOAT_EQ(s.field.at(s.cx + 7, s.cy), 0.0f);	// beyond 3 sigma
	EXPECT_FLOAT_EQ(s.field.at(s.cx + 5, s.cy + 5), 0.0f);	// 0.354 m
	EXPECT_FLOAT_EQ(s.field.at(-1, 0), 0.0f);  // outside
	// A second stamp at the same cell does nothing; a neighbour stamp takes
	// the max, not the sum.
	s.field.stamp(s.cx, s.cy);
	EXPECT_EQ(s.field.stampedCount(), 1u);
	s.field.stamp(s.cx + 2, s.cy);
	EXPECT_NEAR(s.field.at(s.cx + 1, s.cy), gauss(0.05, 0.1), 1e-5);
	EXPECT_NEAR(s.field.at(s.cx + 2, s.cy), 1.0, 1e-6);
}

TEST(FitnessField, NearestCellValueAtKnownOffsets)
{
	StampedField s;
	const TPose2D pose(0.4, 0.2, 0.0);
	// Endpoints (world) at the stamped centre, 2 cells +x 1 cell +y, and
	// anywhere inside the stamped cell.
	const double ex = s.x - pose.x, ey = s.y - pose.y;
	EXPECT_NEAR(fitnessField(s.field, beamsAt({{ex, ey}}), pose), 1.0, 1e-5);
	EXPECT_NEAR(fitnessField(s.field, beamsAt({{ex + 0.02, ey - 0.02}}), pose), 1.0, 1e-5);
	EXPECT_NEAR(
		fitnessField(s.field, beamsAt({{ex + 0.10, ey + 0.05}}), pose),
		gauss(std::hypot(0.10, 0.05), 0.1), 1e-5);
	// Sum of three beams, one of them far away (0).
	EXPECT_NEAR(
		fitnessField(s.field, beamsAt({{ex, ey}, {ex - 0.15, ey}, {ex + 1.0, ey}}), pose),
		1.0 + gauss(0.15, 0.1), 1e-5);
	// Outside the field: 0.
	EXPECT_DOUBLE_EQ(fitnessField(s.field, beamsAt({{9.0, 9.0}}), pose), 0.0);
	// A rotated pose: the robot at (1.025, 0.025) facing +y sees the stamp
	// 0.5 m straight ahead.
	EXPECT_NEAR(
		fitnessField(s.field, beamsAt({{0.5, 0.0}}), TPose2D(1.025, 0.025, M_PI / 2)), 1.0, 1e-5);
}

TEST(FitnessField, GridMapperFieldModeStampsOccupiedCells)
{
	TGridOptions o;
	o.fitness = FitnessMode::Field;
	o.field_sigma = 0.1;
	o.resolution = 0.05;
	GridMapper m(o);
	COccupancyGridMap2D g(-2.0f, 2.0f, -2.0f, 2.0f, 0.05f);
	setPaper(g, 1.025, 0.525, CellState::Occupied);
	setPaper(g, -1.025, -0.525, CellState::Empty);	// not stamped
	m.setGrid(g);
	EXPECT_EQ(m.field().stampedCount(), 1u);
	const auto b = beamsAt({{1.025, 0.525}, {1.125, 0.525}, {-1.025, -0.525}});
	EXPECT_NEAR(m.fitness(b, TPose2D(0, 0, 0)), 1.0 + gauss(0.1, 0.1), 1e-5);
}

TEST(MatchField, BilinearValueAndGradientPointToTheStamp)
{
	StampedField s;
	const double h = 0.05;	// resolution
	const double g1 = gauss(h, 0.1), g2 = gauss(h * std::sqrt(2.0), 0.1);
	double gx, gy;
	// Values (continuous): 1 at the stamped centre, the mean of the two
	// centre values halfway to the +x neighbour.
	EXPECT_NEAR(s.field.bilinear(s.x, s.y, gx, gy), 1.0, 1e-5);
	EXPECT_NEAR(s.field.bilinear(s.x + h / 2, s.y, gx, gy), 0.5 * (1 + g1), 1e-5);
	EXPECT_NEAR(s.field.bilinear(s.x, s.y - h / 2, gx, gy), 0.5 * (1 + g1), 1e-5);
	// A quarter cell diagonally: the bilinear mix of 4 centre values.
	const double expected = 0.75 * 0.75 * 1.0 + 0.25 * 0.75 * g1 + 0.75 * 0.25 * g1 +
		0.25 * 0.25 * g2;
	EXPECT_NEAR(s.field.bilinear(s.x + h / 4, s.y + h / 4, gx, gy), expected, 1e-5);
	EXPECT_LT(gx, 0.0);
	EXPECT_LT(gy, 0.0);

	// Gradients (off the centre lines, where they are defined): they point
	// back toward the stamp.
	s.field.bilinear(s.x + h / 2, s.y + 0.2 * h, gx, gy);
	EXPECT_NEAR(gx, (0.8 * (g1 - 1.0) + 0.2 * (g2 - g1)) / h, 1e-3);
	EXPECT_LT(gx, 0.0);
	EXPECT_LT(gy, 0.0);
	s.field.bilinear(s.x - 0.3 * h, s.y - 0.2 * h, gx, gy);
	EXPECT_GT(gx, 0.0);
	EXPECT_GT(gy, 0.0);
	s.field.bilinear(s.x + 0.4 * h, s.y - 2.4 * h, gx, gy);
	EXPECT_GT(gy, 0.0);
	EXPECT_LT(gx, 0.0);
	s.field.bilinear(s.x - 1.6 * h, s.y + 1.3 * h, gx, gy);
	EXPECT_GT(gx, 0.0);
	EXPECT_LT(gy, 0.0);
	// Far from every stamp: 0 and flat.
	EXPECT_FLOAT_EQ(s.field.bilinear(s.x - 1.0, s.y - 1.0, gx, gy), 0.0f);
	EXPECT_DOUBLE_EQ(gx, 0.0);
	EXPECT_DOUBLE_EQ(gy, 0.0);
}

TEST(FitnessField, PoseGradientMatchesFiniteDifferences)
{
	StampedField s;
	s.field.stamp(s.cx - 4, s.cy + 3);
	s.field.stamp(s.cx + 1, s.cy - 5);
	// Beams a little off the stamps, pose off the origin and turned.
	const TPose2D pose(0.3, -0.2, 0.4);
	auto toRobot = [&](double wx, double wy) {
		const double dx = wx - pose.x, dy = wy - pose.y;
		const double c = std::cos(pose.phi), sn = std::sin(pose.phi);
		return std::make_pair(c * dx + sn * dy, -sn * dx + c * dy);
	};
	const auto b = beamsAt(
		{toRobot(s.x + 0.031, s.y - 0.012), toRobot(s.x - 0.2 + 0.011, s.y + 0.15 + 0.017),
		 toRobot(s.x + 0.05 - 0.013, s.y - 0.25 - 0.021)});
	double grad[3];
	const double f0 = fitnessFieldWithGradient(s.field, b, pose, grad);
	EXPECT_GT(f0, 1.5);
	const double e = 1e-5;
	double dummy[3];
	const double num[3] = {
		(fitnessFieldWithGradient(s.field, b, TPose2D(pose.x + e, pose.y, pose.phi), dummy) -
		 fitnessFieldWithGradient(s.field, b, TPose2D(pose.x - e, pose.y, pose.phi), dummy)) /
			(2 * e),
		(fitnessFieldWithGradient(s.field, b, TPose2D(pose.x, pose.y + e, pose.phi), dummy) -
		 fitnessFieldWithGradient(s.field, b, TPose2D(pose.x, pose.y - e, pose.phi), dummy)) /
			(2 * e),
		(fitnessFieldWithGradient(s.field, b, TPose2D(pose.x, pose.y, pose.phi + e), dummy) -
		 fitnessFieldWithGradient(s.field, b, TPose2D(pose.x, pose.y, pose.phi - e), dummy)) /
			(2 * e)};
	for (int k = 0; k < 3; k++)
	{
		EXPECT_NEAR(grad[k], num[k], 1e-2 * std::max(1.0, std::abs(num[k]))) << k;
		EXPECT_GT(std::abs(grad[k]), 0.05) << k;  // not a flat spot
	}
}

TEST(FitnessField, GradientOfOneBeamPullsPoseTowardStamp)
{
	StampedField s;
	// Robot at (0.025, 0.535) facing +x; the beam lands at (1.055, 0.535):
	// past the stamp (+x) and a little above it (+y).
	const TPose2D pose(0.025, 0.535, 0.0);
	double grad[3];
	fitnessFieldWithGradient(s.field, beamsAt({{1.03, 0.0}}), pose, grad);
	EXPECT_LT(grad[0], 0.0);  // moving back (-x) increases fitness
	EXPECT_LT(grad[1], 0.0);  // moving down (-y) too
	// Endpoint (1.035, 0.495): right of the stamp seen from the robot, so
	// turning left (+phi) helps.
	fitnessFieldWithGradient(s.field, beamsAt({{1.01, -0.04}}), pose, grad);
	EXPECT_GT(grad[1], 0.0);
	EXPECT_GT(grad[2], 0.0);
	// Turned the other way round: endpoint left of the stamp.
	fitnessFieldWithGradient(s.field, beamsAt({{1.01, 0.03}}), TPose2D(0.025, 0.505, 0.0), grad);
	EXPECT_LT(grad[2], 0.0);
}

TEST(FitnessField, VectorPathIsBitForBitTheScalarLoop)
{
	// A 20 x 20 m field with 400 random stamps, scans of 1 .. 1081 beams
	// (all remainders of 8), poses that put endpoints on and off the field.
	COccupancyGridMap2D g(-10.0f, 10.0f, -10.0f, 10.0f, 0.05f);
	MatchField field(0.1);
	field.syncGeometry(g);
	std::mt19937 rng(7);
	std::uniform_int_distribution<int> cell(0, field.sizeX() - 1);
	for (int k = 0; k < 400; k++) field.stamp(cell(rng), cell(rng));
	std::uniform_real_distribution<double> U(-1, 1);
	int nonZero = 0;
	for (std::size_t n : {1u, 7u, 8u, 9u, 15u, 180u, 361u, 1081u})
	{
		std::vector<std::pair<double, double>> pts;
		for (std::size_t i = 0; i < n; i++)
		{
			const double a = M_PI * (static_cast<double>(i) / static_cast<double>(n) - 0.5),
						 r = 0.5 + 9.5 * (U(rng) + 1) / 2;
			pts.push_back({r * std::cos(a), r * std::sin(a)});
		}
		const auto b = beamsAt(pts);
		for (int k = 0; k < 50; k++)
		{
			const TPose2D p(8 * U(rng), 8 * U(rng), M_PI * U(rng));
			const double v = fitnessField(field, b, p);
			EXPECT_EQ(v, fitnessFieldScalar(field, b, p)) << n << " beams, pose " << p.asString();
			nonZero += v > 0;
		}
	}
	EXPECT_GT(nonZero, 100);  // the poses do hit stamps
}
