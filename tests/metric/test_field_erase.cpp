// Transient cells leave the match field (issue #10): MatchField::unstamp()
// and GridMapper's [GRID] field_erase_below.
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt_gbaram/metric/GridMapper.h>
#include "metric/MatchField.h"
#include <mrpt_gbaram/metric/ScanBeams.h>

#include <cmath>
#include <stdexcept>
#include <string>

using mrpt::math::TPose2D;
using namespace mrpt_gbaram;

namespace
{
mrpt::maps::COccupancyGridMap2D smallGrid()
{
	return mrpt::maps::COccupancyGridMap2D(-2.0f, 2.0f, -2.0f, 2.0f, 0.05f);
}

/** Fields equal cell for cell (exactly: unstamp must give what stamping
 * the remaining cells alone gives). */
::testing::AssertionResult sameField(const MatchField& a, const MatchField& b)
{
	if (a.sizeX() != b.sizeX() || a.sizeY() != b.sizeY())
		return ::testing::AssertionFailure() << "sizes differ";
	for (int y = 0; y < a.sizeY(); y++)
		for (int x = 0; x < a.sizeX(); x++)
			if (a.at(x, y) != b.at(x, y))
				return ::testing::AssertionFailure()
					<< "cell (" << x << ", " << y << "): " << a.at(x, y) << " vs " << b.at(x, y);
	return ::testing::AssertionSuccess();
}

/** A 181-beam scan over 180 deg facing +x: range `centre` on the beams
 * within +-10 deg of the axis, `side` elsewhere. */
mrpt::obs::CObservation2DRangeScan fanScan(float centre, float side)
{
	mrpt::obs::CObservation2DRangeScan s;
	s.aperture = static_cast<float>(M_PI);
	s.maxRange = 10.0f;
	s.resizeScan(181);
	for (std::size_t i = 0; i < 181; i++)
	{
		const double a = s.getScanAngle(i);
		s.setScanRange(i, std::abs(a) < 10 * M_PI / 180 ? centre : side);
		s.setScanRangeValidity(i, true);
	}
	return s;
}

/** Field value at world (x, y). */
float fieldAt(const GridMapper& m, double x, double y)
{
	return m.field().at(m.grid().x2idx(x), m.grid().y2idx(y));
}

/** Inserts `n` copies of `scan` at the origin. */
void insertTimes(GridMapper& m, const mrpt::obs::CObservation2DRangeScan& scan, int n)
{
	const ScanBeams b = makeScanBeams(scan, static_cast<float>(m.options().min_range));
	for (int k = 0; k < n; k++) m.insert(scan, b, TPose2D(0, 0, 0));
}
}  // namespace

TEST(MatchFieldUnstamp, EqualsStampingTheRest)
{
	const auto g = smallGrid();
	MatchField all(0.15), rest(0.15);
	all.syncGeometry(g);
	rest.syncGeometry(g);
	// A wall (weight 1), a weaker cell, and the cell to remove between them,
	// all within each other's reach.
	for (int x = 30; x <= 50; x++)
	{
		all.stamp(x, 40);
		rest.stamp(x, 40);
	}
	all.stamp(44, 47, 0.6f);
	rest.stamp(44, 47, 0.6f);
	all.stamp(42, 44);
	EXPECT_FALSE(sameField(all, rest));	 // the cell to remove does count
	EXPECT_TRUE(all.stamped(42, 44));
	EXPECT_EQ(all.stampedCount(), rest.stampedCount() + 1);
	EXPECT_TRUE(all.unstamp(42, 44));
	EXPECT_FALSE(all.stamped(42, 44));
	EXPECT_TRUE(sameField(all, rest));
	EXPECT_EQ(all.stampedCount(), rest.stampedCount());
	// Nothing to remove: no change.
	EXPECT_FALSE(all.unstamp(42, 44));
	EXPECT_FALSE(all.unstamp(-1, 3));
	EXPECT_FALSE(all.unstamp(10, 10));
	EXPECT_TRUE(sameField(all, rest));
}

TEST(MatchFieldUnstamp, AtTheGridBorder)
{
	const auto g = smallGrid();
	MatchField f(0.15), empty(0.15);
	f.syncGeometry(g);
	empty.syncGeometry(g);
	f.stamp(0, 0);
	f.stamp(f.sizeX() - 1, f.sizeY() - 1);
	EXPECT_TRUE(f.unstamp(0, 0));
	EXPECT_TRUE(f.unstamp(f.sizeX() - 1, f.sizeY() - 1));
	EXPECT_TRUE(sameField(f, empty));
	EXPECT_EQ(f.stampedCount(), 0u);
}

// Something stands 1.5 m ahead for a few scans, then leaves: the wall at
// 3 m behind it is seen through where it stood.
TEST(FieldErase, SeenThroughCellLeavesTheField)
{
	TGridOptions o;	 // Bayes, field
	o.field_erase_below = 0;
	GridMapper m(o);
	insertTimes(m, fanScan(1.5f, 3.0f), 5);
	ASSERT_GT(fieldAt(m, 1.5, 0.0), 0.9f) << "the object stamped the field";
	const std::size_t stampedWithObject = m.field().stampedCount();
	EXPECT_EQ(m.fieldErased(), 0u);
	// MRPT adds one hit per beam but clears a cell once per scan: the many
	// hits of 5 scans take more looks through to undo.
	insertTimes(m, fanScan(3.0f, 3.0f), 20);
	EXPECT_GT(m.fieldErased(), 0u);
	EXPECT_LT(fieldAt(m, 1.5, 0.0), 0.05f) << "the object's cells left the field";
	EXPECT_GT(fieldAt(m, 3.0, 0.0), 0.9f) << "the wall behind it is in the field";
	EXPECT_GT(fieldAt(m, 3.0 * std::cos(0.5), 3.0 * std::sin(0.5)), 0.9f);
	EXPECT_LT(m.field().stampedCount(), stampedWithObject + 40);
}

TEST(FieldErase, OffKeepsTheTrail)
{
	TGridOptions o;
	ASSERT_EQ(o.field_erase_below, -1.0);  // the default: never erase, stamps are permanent
	GridMapper m(o);
	insertTimes(m, fanScan(1.5f, 3.0f), 5);
	insertTimes(m, fanScan(3.0f, 3.0f), 8);
	EXPECT_EQ(m.fieldErased(), 0u);
	EXPECT_GT(fieldAt(m, 1.5, 0.0), 0.9f);
}

TEST(FieldErase, OneLookThroughIsNotEnough)
{
	// Hit 5 times, seen through once: still more hit than free.
	TGridOptions o;
	o.field_erase_below = 0;
	GridMapper m(o);
	insertTimes(m, fanScan(1.5f, 3.0f), 5);
	insertTimes(m, fanScan(3.0f, 3.0f), 1);
	EXPECT_GT(fieldAt(m, 1.5, 0.0), 0.9f);
}

TEST(FieldErase, OptionIsValidated)
{
	auto load = [](const std::string& v) {
		mrpt::config::CConfigFileMemory c;
		c.write("GRID", "field_erase_below", v);
		TGridOptions o;
		o.loadFromConfigFile(c, "GRID");
		return o;
	};
	EXPECT_DOUBLE_EQ(load("-1").field_erase_below, -1.0);
	EXPECT_DOUBLE_EQ(load("0.3").field_erase_below, 0.3);
	for (const char* bad : {"-1.5", "0.6", "0.9", "nan", "x"})
	{
		try
		{
			load(bad);
			ADD_FAILURE() << bad << " accepted";
		}
		catch (const std::exception& e)
		{
			const std::string msg = e.what();
			EXPECT_NE(msg.find("field_erase_below"), std::string::npos) << msg;
			EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
		}
	}
	// Saved and read back.
	TGridOptions o;
	o.field_erase_below = -0.25;
	mrpt::config::CConfigFileMemory c;
	o.saveToConfigFile(c, "GRID");
	TGridOptions back;	// read back as a file is (the parser trims the padding)
	back.loadFromConfigFile(mrpt::config::CConfigFileMemory(c.getContent()), "GRID");
	EXPECT_DOUBLE_EQ(back.field_erase_below, -0.25);
}
