/* Tests of the paper's map update: eq. 1 values stored in an MRPT grid,
 * Table I transitions and Algorithm 1 (insertScanTableI). */
#include <gtest/gtest.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt_gbaram/metric/GridMapper.h>
#include "metric/GridValues.h"
#include "metric/MatchField.h"
#include <mrpt_gbaram/metric/ScanBeams.h>
#include "metric/TableIUpdate.h"

#include <cmath>
#include <limits>
#include <vector>

using mrpt::maps::COccupancyGridMap2D;
using mrpt::math::TPose2D;
using namespace mrpt_gbaram;

namespace
{
constexpr CellState kAll[] = {
	CellState::Empty, CellState::Unknown, CellState::Partial, CellState::Occupied};

/** MRPT stores log-odds in 8 bits: a stored probability reads back within
 * this of the value written. */
constexpr float kCellTol = 0.01f;

/** State of the cell holding world (x, y), read through MRPT's getCell(). */
CellState stateAt(const COccupancyGridMap2D& g, double x, double y)
{
	const int cx = g.x2idx(x), cy = g.y2idx(y);
	EXPECT_GE(cx, 0);
	EXPECT_GE(cy, 0);
	EXPECT_LT(cx, static_cast<int>(g.getSizeX()));
	EXPECT_LT(cy, static_cast<int>(g.getSizeY()));
	return nearestState(cellToPaper(g.getCell(cx, cy)));
}
CellState stateAtIdx(const COccupancyGridMap2D& g, int cx, int cy)
{
	return nearestState(cellToPaper(g.getCell(cx, cy)));
}

/** One beam of range d at angle a (robot frame), the sensor at the robot's
 * origin. */
ScanBeams oneBeam(double d, double a)
{
	ScanBeams b;
	b.x.push_back(static_cast<float>(d * std::cos(a)));
	b.y.push_back(static_cast<float>(d * std::sin(a)));
	b.range.push_back(static_cast<float>(d));
	b.angle.push_back(static_cast<float>(a));
	b.max_range = 30.0f;
	b.counts.total = b.counts.valid = 1;
	return b;
}

/** Number of cells of the grid that are not unknown. */
int knownCells(const COccupancyGridMap2D& g)
{
	int n = 0;
	for (unsigned y = 0; y < g.getSizeY(); y++)
		for (unsigned x = 0; x < g.getSizeX(); x++)
			if (stateAtIdx(g, static_cast<int>(x), static_cast<int>(y)) != CellState::Unknown) n++;
	return n;
}
}  // namespace

// ------------------------------------------------------------- Table I ----

TEST(TableI, BeforeEndpointTransitions)
{
	// j < L: unknown -> empty, occupied -> partial, the rest keep.
	EXPECT_EQ(tableITransition(CellState::Unknown, false), CellState::Empty);
	EXPECT_EQ(tableITransition(CellState::Occupied, false), CellState::Partial);
	EXPECT_EQ(tableITransition(CellState::Empty, false), CellState::Empty);
	EXPECT_EQ(tableITransition(CellState::Partial, false), CellState::Partial);
}

TEST(TableI, EndpointTransitions)
{
	// j = L: unknown -> occupied, empty -> partial, the rest keep.
	EXPECT_EQ(tableITransition(CellState::Unknown, true), CellState::Occupied);
	EXPECT_EQ(tableITransition(CellState::Empty, true), CellState::Partial);
	EXPECT_EQ(tableITransition(CellState::Occupied, true), CellState::Occupied);
	EXPECT_EQ(tableITransition(CellState::Partial, true), CellState::Partial);
}

// ------------------------------------------------------- cell values ----

TEST(GridValues, PaperValuesOfEq1)
{
	EXPECT_FLOAT_EQ(paperValue(CellState::Occupied), 1.0f);
	EXPECT_FLOAT_EQ(paperValue(CellState::Partial), 0.5f);
	EXPECT_FLOAT_EQ(paperValue(CellState::Unknown), 0.0f);
	EXPECT_FLOAT_EQ(paperValue(CellState::Empty), -1.0f);
}

TEST(GridValues, PaperToMrptCellConvention)
{
	// MRPT holds P(free): occupied 0, partial 0.25, unknown 0.5, empty 1.
	EXPECT_FLOAT_EQ(paperToCell(1.0f), 0.0f);
	EXPECT_FLOAT_EQ(paperToCell(0.5f), 0.25f);
	EXPECT_FLOAT_EQ(paperToCell(0.0f), 0.5f);
	EXPECT_FLOAT_EQ(paperToCell(-1.0f), 1.0f);
	EXPECT_FLOAT_EQ(cellToPaper(0.0f), 1.0f);
	EXPECT_FLOAT_EQ(cellToPaper(0.25f), 0.5f);
	EXPECT_FLOAT_EQ(cellToPaper(0.5f), 0.0f);
	EXPECT_FLOAT_EQ(cellToPaper(1.0f), -1.0f);
	for (float v = -1.0f; v <= 1.0f; v += 0.125f)
		EXPECT_NEAR(cellToPaper(paperToCell(v)), v, 1e-6f) << v;
	for (float p = 0.0f; p <= 1.0f; p += 0.0625f)
		EXPECT_NEAR(paperToCell(cellToPaper(p)), p, 1e-6f) << p;
}

TEST(GridValues, NearestState)
{
	EXPECT_EQ(nearestState(0.97f), CellState::Occupied);
	EXPECT_EQ(nearestState(0.8f), CellState::Occupied);
	EXPECT_EQ(nearestState(0.6f), CellState::Partial);
	EXPECT_EQ(nearestState(0.3f), CellState::Partial);
	EXPECT_EQ(nearestState(0.1f), CellState::Unknown);
	EXPECT_EQ(nearestState(-0.4f), CellState::Unknown);
	EXPECT_EQ(nearestState(-0.6f), CellState::Empty);
	EXPECT_EQ(nearestState(-1.0f), CellState::Empty);
}

TEST(GridValues, RawCodesReadBackThroughGetCell)
{
	const auto& lut = RawCellTables::instance();
	COccupancyGridMap2D g(-1.0f, 1.0f, -1.0f, 1.0f, 0.1f);
	int cx = 2;
	for (CellState s : kAll)
	{
		g.getRow(3)[cx] = lut.code(s);
		const float expected = paperToCell(paperValue(s));
		EXPECT_NEAR(g.getCell(cx, 3), expected, kCellTol) << "state " << static_cast<int>(s);
		EXPECT_EQ(nearestState(cellToPaper(g.getCell(cx, 3))), s);
		EXPECT_EQ(lut.state(lut.code(s)), s);
		EXPECT_NEAR(lut.paper(lut.code(s)), paperValue(s), 2 * kCellTol);

		// And the other way: setCell(paperToCell(v)) stores the same code.
		g.setCell(cx + 1, 3, paperToCell(paperValue(s)));
		EXPECT_EQ(g.getRow(3)[cx + 1], lut.code(s));
		cx += 2;
	}
	// The four codes are distinct.
	EXPECT_NE(lut.code(CellState::Empty), lut.code(CellState::Unknown));
	EXPECT_NE(lut.code(CellState::Unknown), lut.code(CellState::Partial));
	EXPECT_NE(lut.code(CellState::Partial), lut.code(CellState::Occupied));
	// A fresh MRPT grid is unknown everywhere.
	EXPECT_EQ(lut.state(g.getRow(0)[0]), CellState::Unknown);
}

// ------------------------------------------------ paperCellIndex (ceil) ----

TEST(PaperCellIndex, CeilSemanticsOnBorders)
{
	// Exactly representable numbers: a point on a grid line belongs to the
	// cell BELOW it (ceil(alpha_Map * u) - 1), unlike MRPT's floor.
	EXPECT_EQ(paperCellIndex(0.5, 0.0, 0.25), 1);
	EXPECT_EQ(paperCellIndex(0.25, 0.0, 0.25), 0);
	EXPECT_EQ(paperCellIndex(0.0, 0.0, 0.25), -1);
	EXPECT_EQ(paperCellIndex(0.5000001, 0.0, 0.25), 2);
	EXPECT_EQ(paperCellIndex(0.4999999, 0.0, 0.25), 1);
	EXPECT_EQ(paperCellIndex(0.1, 0.0, 0.25), 0);
	EXPECT_EQ(paperCellIndex(-1.0, -2.0, 0.5), 1);
	EXPECT_EQ(paperCellIndex(-0.9, -2.0, 0.5), 2);
	EXPECT_EQ(paperCellIndex(-1.5, -2.0, 0.5), 0);
	EXPECT_EQ(paperCellIndex(-1.75, -2.0, 0.5), 0);

	// Away from borders it is MRPT's x2idx().
	COccupancyGridMap2D g(-1.0f, 1.0f, -1.0f, 1.0f, 0.25f);
	ASSERT_FLOAT_EQ(g.getXMin(), -1.0f);
	for (double u : {-0.9, -0.6, -0.1, 0.1, 0.3, 0.6, 0.9})
		EXPECT_EQ(paperCellIndex(u, g.getXMin(), g.getResolution()), g.x2idx(u)) << u;
	// On a border x2idx() gives the cell above.
	EXPECT_EQ(g.x2idx(0.5), 6);
	EXPECT_EQ(paperCellIndex(0.5, g.getXMin(), g.getResolution()), 5);
}

// ---------------------------------------------------------- Algorithm 1 ----

TEST(Algorithm1, SingleBeamIntoUnknownGrid)
{
	COccupancyGridMap2D g(-1.0f, 3.0f, -1.0f, 1.0f, 0.1f);
	const TPose2D pose(0.05, 0.05, 0.0);
	const auto b = oneBeam(1.0, 0.0);
	// alpha_res = 10 / m: L = 10 samples, at x = 0.15, 0.25, ..., 1.05.
	const std::size_t visited = insertScanTableI(g, b, pose, 10.0);
	EXPECT_EQ(visited, 10u);
	ASSERT_FLOAT_EQ(g.getXMin(), -1.0f);  // no growth needed

	for (int k = 1; k <= 9; k++) EXPECT_EQ(stateAt(g, 0.05 + 0.1 * k, 0.05), CellState::Empty) << k;
	EXPECT_EQ(stateAt(g, 1.05, 0.05), CellState::Occupied);
	// The robot's own cell (j = 0) and the cell past the endpoint: untouched.
	EXPECT_EQ(stateAt(g, 0.05, 0.05), CellState::Unknown);
	EXPECT_EQ(stateAt(g, 1.15, 0.05), CellState::Unknown);
	// Rows next to the beam: untouched.
	EXPECT_EQ(stateAt(g, 0.55, 0.15), CellState::Unknown);
	EXPECT_EQ(stateAt(g, 0.55, -0.05), CellState::Unknown);
	EXPECT_EQ(knownCells(g), 10);

	// The same beam again: every cell keeps its value (Table I).
	insertScanTableI(g, b, pose, 10.0);
	for (int k = 1; k <= 9; k++) EXPECT_EQ(stateAt(g, 0.05 + 0.1 * k, 0.05), CellState::Empty) << k;
	EXPECT_EQ(stateAt(g, 1.05, 0.05), CellState::Occupied);
	EXPECT_EQ(knownCells(g), 10);
}

TEST(Algorithm1, EndpointOnEmptyCellBecomesPartial)
{
	COccupancyGridMap2D g(-1.0f, 3.0f, -1.0f, 1.0f, 0.1f);
	const TPose2D pose(0.05, 0.05, 0.0);
	insertScanTableI(g, oneBeam(1.0, 0.0), pose, 10.0);
	ASSERT_EQ(stateAt(g, 0.55, 0.05), CellState::Empty);
	// A shorter beam ends on x = 0.55, a cell the first one emptied.
	insertScanTableI(g, oneBeam(0.5, 0.0), pose, 10.0);
	EXPECT_EQ(stateAt(g, 0.55, 0.05), CellState::Partial);
	for (int k = 1; k <= 4; k++) EXPECT_EQ(stateAt(g, 0.05 + 0.1 * k, 0.05), CellState::Empty) << k;
	for (int k = 6; k <= 9; k++) EXPECT_EQ(stateAt(g, 0.05 + 0.1 * k, 0.05), CellState::Empty) << k;
	EXPECT_EQ(stateAt(g, 1.05, 0.05), CellState::Occupied);
	// A partial cell keeps its value under both kinds of samples.
	insertScanTableI(g, oneBeam(0.5, 0.0), pose, 10.0);
	EXPECT_EQ(stateAt(g, 0.55, 0.05), CellState::Partial);
	insertScanTableI(g, oneBeam(1.0, 0.0), pose, 10.0);
	EXPECT_EQ(stateAt(g, 0.55, 0.05), CellState::Partial);
}

TEST(Algorithm1, BeamThroughOccupiedCellMakesItPartial)
{
	COccupancyGridMap2D g(-1.0f, 3.0f, -1.0f, 1.0f, 0.1f);
	const TPose2D pose(0.05, 0.05, 0.0);
	insertScanTableI(g, oneBeam(1.0, 0.0), pose, 10.0);
	ASSERT_EQ(stateAt(g, 1.05, 0.05), CellState::Occupied);
	// A longer beam passes x = 1.05 and ends at 1.55.
	insertScanTableI(g, oneBeam(1.5, 0.0), pose, 10.0);
	EXPECT_EQ(stateAt(g, 1.05, 0.05), CellState::Partial);
	for (int k = 11; k <= 14; k++)
		EXPECT_EQ(stateAt(g, 0.05 + 0.1 * k, 0.05), CellState::Empty) << k;
	EXPECT_EQ(stateAt(g, 1.55, 0.05), CellState::Occupied);
	EXPECT_EQ(knownCells(g), 15);
}

TEST(Algorithm1, BeamAlongMinusYFromRotatedPose)
{
	// Pose heading +90 deg, beam at -180 deg in the robot frame: the beam
	// runs along -y in the world.
	COccupancyGridMap2D g(-1.0f, 1.0f, -2.0f, 1.0f, 0.1f);
	const TPose2D pose(0.05, 0.05, M_PI / 2);
	insertScanTableI(g, oneBeam(1.0, -M_PI), pose, 10.0);
	for (int k = 1; k <= 9; k++) EXPECT_EQ(stateAt(g, 0.05, 0.05 - 0.1 * k), CellState::Empty) << k;
	EXPECT_EQ(stateAt(g, 0.05, -0.95), CellState::Occupied);
	EXPECT_EQ(knownCells(g), 10);
}

TEST(Algorithm1, CoarseAlphaResSkipsCells)
{
	COccupancyGridMap2D g(-1.0f, 3.0f, -1.0f, 1.0f, 0.1f);
	const TPose2D pose(0.05, 0.05, 0.0);
	// alpha_res = 2 / m, d = 2: L = 4 samples at x = 0.55, 1.05, 1.55, 2.05.
	const std::size_t visited = insertScanTableI(g, oneBeam(2.0, 0.0), pose, 2.0);
	EXPECT_EQ(visited, 4u);
	EXPECT_EQ(stateAt(g, 0.55, 0.05), CellState::Empty);
	EXPECT_EQ(stateAt(g, 1.05, 0.05), CellState::Empty);
	EXPECT_EQ(stateAt(g, 1.55, 0.05), CellState::Empty);
	EXPECT_EQ(stateAt(g, 2.05, 0.05), CellState::Occupied);
	for (double x : {0.15, 0.25, 0.45, 0.65, 0.95, 1.15, 1.45, 1.65, 1.95})
		EXPECT_EQ(stateAt(g, x, 0.05), CellState::Unknown) << x;
	EXPECT_EQ(knownCells(g), 4);
}

TEST(Algorithm1, SampleCountIsCeilOfAlphaResTimesRange)
{
	COccupancyGridMap2D g(-1.0f, 3.0f, -1.0f, 1.0f, 0.1f);
	const TPose2D pose(0.05, 0.05, 0.0);
	// alpha_res = 2 / m, d = 2.1: L = ceil(4.2) = 5 samples, at
	// x = 0.05 + j * 0.42: 0.47, 0.89, 1.31, 1.73, endpoint 2.15.
	const std::size_t visited = insertScanTableI(g, oneBeam(2.1, 0.0), pose, 2.0);
	EXPECT_EQ(visited, 5u);
	for (double x : {0.47, 0.89, 1.31, 1.73}) EXPECT_EQ(stateAt(g, x, 0.05), CellState::Empty) << x;
	EXPECT_EQ(stateAt(g, 2.15, 0.05), CellState::Occupied);
	// With floor(4.2) = 4 the samples would be at 0.575, 1.1, 1.625.
	EXPECT_EQ(stateAt(g, 0.55, 0.05), CellState::Unknown);
	EXPECT_EQ(stateAt(g, 1.65, 0.05), CellState::Unknown);
	EXPECT_EQ(knownCells(g), 5);
}

TEST(Algorithm1, FineAlphaResKeepsEndpointOccupied)
{
	// Many samples per cell: samples before the endpoint that fall into the
	// endpoint's own cell must not turn it partial in the same beam.
	COccupancyGridMap2D g(-1.0f, 3.0f, -1.0f, 1.0f, 0.1f);
	const TPose2D pose(0.05, 0.05, 0.0);
	insertScanTableI(g, oneBeam(1.0, 0.0), pose, 47.0);
	EXPECT_EQ(stateAt(g, 1.05, 0.05), CellState::Occupied);
	for (int k = 1; k <= 9; k++) EXPECT_EQ(stateAt(g, 0.05 + 0.1 * k, 0.05), CellState::Empty) << k;
	// The sample j=1 lies at 0.05 + 1/47 m: still the robot's cell.
	EXPECT_EQ(stateAt(g, 0.05, 0.05), CellState::Empty);
	EXPECT_EQ(knownCells(g), 11);
}

TEST(Algorithm1, EndpointOnGridLineUsesCeil)
{
	// res 0.25, origin -1 (exact binary numbers). From (0, 0) a beam of 1 m
	// along +x with alpha_res = 4: samples at x = 0.25, 0.5, 0.75, endpoint
	// at 1.0, all on grid lines: ceil puts each into the cell below it.
	COccupancyGridMap2D g(-1.0f, 2.0f, -1.0f, 1.0f, 0.25f);
	ASSERT_FLOAT_EQ(g.getXMin(), -1.0f);
	ASSERT_FLOAT_EQ(g.getYMin(), -1.0f);
	insertScanTableI(g, oneBeam(1.0, 0.0), TPose2D(0, 0, 0), 4.0);
	// Grid growth could move the origin: use world coordinates of centres.
	const int row = g.y2idx(-0.125);  // y = 0 -> ceil(4) - 1 = cell [-0.25, 0]
	EXPECT_EQ(stateAtIdx(g, g.x2idx(0.125), row), CellState::Empty);  // [0, .25]
	EXPECT_EQ(stateAtIdx(g, g.x2idx(0.375), row), CellState::Empty);
	EXPECT_EQ(stateAtIdx(g, g.x2idx(0.625), row), CellState::Empty);
	EXPECT_EQ(stateAtIdx(g, g.x2idx(0.875), row), CellState::Occupied);	 // [.75, 1]
	EXPECT_EQ(stateAtIdx(g, g.x2idx(1.125), row), CellState::Unknown);	// floor's cell
	EXPECT_EQ(stateAtIdx(g, g.x2idx(-0.125), row), CellState::Unknown);
	EXPECT_EQ(knownCells(g), 4);
}

TEST(Algorithm1, SensorOffsetMovesBeamOrigin)
{
	// Sensor mounted 0.2 m ahead of the robot: the beam starts there.
	mrpt::obs::CObservation2DRangeScan scan;
	scan.aperture = static_cast<float>(M_PI);
	scan.maxRange = 10.0f;
	scan.sensorPose = mrpt::poses::CPose3D(0.2, 0, 0, 0, 0, 0);
	scan.resizeScan(3);
	scan.setScanRange(0, 0.0f);	 // dropped (non-positive)
	scan.setScanRange(1, 1.0f);	 // angle 0
	scan.setScanRange(2, 10.0f);  // dropped (max range)
	for (int i = 0; i < 3; i++) scan.setScanRangeValidity(i, true);
	const ScanBeams b = makeScanBeams(scan);
	ASSERT_EQ(b.size(), 1u);
	EXPECT_NEAR(b.x[0], 1.2f, 1e-6f);
	EXPECT_NEAR(b.y[0], 0.0f, 1e-6f);

	COccupancyGridMap2D g(-1.0f, 3.0f, -1.0f, 1.0f, 0.1f);
	insertScanTableI(g, b, TPose2D(0.05, 0.05, 0.0), 10.0);
	EXPECT_EQ(stateAt(g, 1.25, 0.05), CellState::Occupied);
	for (int k = 1; k <= 9; k++) EXPECT_EQ(stateAt(g, 0.25 + 0.1 * k, 0.05), CellState::Empty) << k;
	EXPECT_EQ(stateAt(g, 0.25, 0.05), CellState::Unknown);
	EXPECT_EQ(stateAt(g, 0.15, 0.05), CellState::Unknown);
	EXPECT_EQ(knownCells(g), 10);
}

TEST(Algorithm1, GridGrowsToHoldFarScan)
{
	COccupancyGridMap2D g(-1.0f, 1.0f, -1.0f, 1.0f, 0.1f);
	const auto& lut = RawCellTables::instance();
	// A marker set before the growth, at world (-0.55, -0.45).
	g.getRow(g.y2idx(-0.45))[g.x2idx(-0.55)] = lut.code(CellState::Occupied);

	// A beam to world (6.05, 4.05) from (0.05, 0.05): far outside the grid.
	const double dx = 6.0, dy = 4.0;
	const auto b = oneBeam(std::hypot(dx, dy), std::atan2(dy, dx));
	insertScanTableI(g, b, TPose2D(0.05, 0.05, 0.0), 10.0);

	EXPECT_GE(g.getXMax(), 6.05f);
	EXPECT_GE(g.getYMax(), 4.05f);
	EXPECT_LE(g.getXMin(), -1.0f + 1e-4f);
	EXPECT_LE(g.getYMin(), -1.0f + 1e-4f);
	EXPECT_EQ(stateAt(g, 6.05, 4.05), CellState::Occupied);
	EXPECT_EQ(stateAt(g, 3.05, 2.05), CellState::Empty);  // mid-beam
	// The old content stayed at the same world place; new cells unknown.
	EXPECT_EQ(stateAt(g, -0.55, -0.45), CellState::Occupied);
	EXPECT_EQ(stateAt(g, 5.55, 0.55), CellState::Unknown);
	EXPECT_EQ(stateAt(g, 0.55, 3.55), CellState::Unknown);
}

TEST(ScanBeams, InvalidBeamsAreCountedAndNotInserted)
{
	mrpt::obs::CObservation2DRangeScan scan;
	scan.aperture = static_cast<float>(M_PI);
	scan.maxRange = 5.0f;
	scan.rightToLeft = true;
	scan.resizeScan(9);	 // angles -90, -67.5, ..., +90 deg; index 4 = 0 deg
	const float nan = std::numeric_limits<float>::quiet_NaN();
	const float inf = std::numeric_limits<float>::infinity();
	const float r[9] = {nan, inf, 0.0f, -0.5f, 1.0f, 5.0f, 7.0f, 1.0f, 2.0f};
	for (int i = 0; i < 9; i++)
	{
		scan.setScanRange(i, r[i]);
		scan.setScanRangeValidity(i, true);
	}
	scan.setScanRangeValidity(7, false);  // flagged invalid by the driver
	ASSERT_NEAR(scan.getScanAngle(4), 0.0, 1e-6);

	const ScanBeams b = makeScanBeams(scan);
	EXPECT_EQ(b.counts.total, 9u);
	EXPECT_EQ(b.counts.valid, 2u);
	EXPECT_EQ(b.counts.non_finite, 2u);
	EXPECT_EQ(b.counts.non_positive, 2u);
	EXPECT_EQ(b.counts.max_range, 2u);
	EXPECT_EQ(b.counts.invalid_flag, 1u);
	ASSERT_EQ(b.size(), 2u);
	EXPECT_NEAR(b.x[0], 1.0f, 1e-6f);  // beam 4: (1, 0)
	EXPECT_NEAR(b.y[0], 0.0f, 1e-6f);
	EXPECT_NEAR(b.x[1], 2.0 * std::cos(M_PI / 2), 1e-5);  // beam 8: (0, 2)
	EXPECT_NEAR(b.y[1], 2.0f, 1e-5f);

	COccupancyGridMap2D g(-3.0f, 3.0f, -3.0f, 3.0f, 0.1f);
	const std::size_t visited = insertScanTableI(g, b, TPose2D(0.05, 0.05, 0), 10.0);
	EXPECT_EQ(visited, 10u + 20u);
	EXPECT_EQ(knownCells(g), 30);
	EXPECT_EQ(stateAt(g, 1.05, 0.05), CellState::Occupied);
	EXPECT_EQ(stateAt(g, 0.05, 2.05), CellState::Occupied);
	// Where the max-range beam (0 - 22.5 deg... index 5: +22.5 deg) would
	// have gone, nothing changed.
	EXPECT_EQ(
		stateAt(g, 0.05 + 2.0 * std::cos(M_PI / 8), 0.05 + 2.0 * std::sin(M_PI / 8)),
		CellState::Unknown);

	// min_range drops short beams too.
	const ScanBeams b2 = makeScanBeams(scan, 1.5f);
	EXPECT_EQ(b2.counts.valid, 1u);
	ASSERT_EQ(b2.size(), 1u);
	EXPECT_NEAR(b2.y[0], 2.0f, 1e-5f);
}

TEST(ScanBeams, EmptyBeamsInsertNothing)
{
	COccupancyGridMap2D g(-1.0f, 1.0f, -1.0f, 1.0f, 0.1f);
	ScanBeams none;
	EXPECT_EQ(insertScanTableI(g, none, TPose2D(0, 0, 0), 10.0), 0u);
	EXPECT_EQ(knownCells(g), 0);
}

TEST(GridMapper, TableIModeRunsAlgorithm1WithOneSamplePerCell)
{
	TGridOptions o;
	o.grid_update = GridUpdateMode::TableI;
	o.resolution = 0.1;
	o.alpha_res = 0;  // one sample per cell: 1 / resolution
	GridMapper m(o);

	mrpt::obs::CObservation2DRangeScan scan;
	scan.aperture = static_cast<float>(M_PI);
	scan.maxRange = 5.0f;
	scan.resizeScan(3);	 // -90, 0, +90 deg
	scan.setScanRange(0, std::numeric_limits<float>::quiet_NaN());
	scan.setScanRange(1, 1.0f);
	scan.setScanRange(2, 5.0f);	 // max range
	for (int i = 0; i < 3; i++) scan.setScanRangeValidity(i, true);
	const ScanBeams b = makeScanBeams(scan, static_cast<float>(o.min_range));
	ASSERT_EQ(b.size(), 1u);
	m.insert(scan, b, TPose2D(0.05, 0.05, 0.0));

	const auto& g = m.grid();
	for (int k = 1; k <= 9; k++) EXPECT_EQ(stateAt(g, 0.05 + 0.1 * k, 0.05), CellState::Empty) << k;
	EXPECT_EQ(stateAt(g, 1.05, 0.05), CellState::Occupied);
	EXPECT_EQ(knownCells(g), 10);
	EXPECT_EQ(m.insertedScans(), 1u);
	// The new occupied cell stamped the match field, once.
	EXPECT_EQ(m.field().stampedCount(), 1u);
	EXPECT_NEAR(m.field().at(g.x2idx(1.05), g.y2idx(0.05)), 1.0f, 1e-6f);
}
