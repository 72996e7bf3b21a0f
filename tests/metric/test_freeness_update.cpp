// [GRID] freeness_certainty: MRPT's maxFreenessUpdateCertainty, how far one
// ray moves a cell it crosses towards free. A wall seen many times and then
// looked across by a pass that drifted keeps more of its occupancy when the
// free update is weaker.
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt_gbaram/metric/GridMapper.h>
#include <mrpt_gbaram/metric/ScanBeams.h>

#include <cmath>
#include <stdexcept>

using mrpt::math::TPose2D;
using namespace mrpt_gbaram;

namespace
{
/** 61 beams over 60 deg facing +x, all of range `r`. */
mrpt::obs::CObservation2DRangeScan wallScan(float r)
{
	mrpt::obs::CObservation2DRangeScan s;
	s.aperture = static_cast<float>(M_PI / 3);
	s.maxRange = 10.0f;
	s.resizeScan(61);
	for (std::size_t i = 0; i < 61; i++)
	{
		s.setScanRange(i, r);
		s.setScanRangeValidity(i, true);
	}
	return s;
}

/** MRPT's free probability of the cell at (2, 0) after a wall 2 m ahead is
 * seen 5 times from the origin, then `drifted` times (15: 1.5 m of driving
 * at one insertion per 0.1 m) from a pose that drifted 0.3 m forward: those
 * rays end 0.3 m beyond the wall and cross its cell. */
float wallAfterDriftedPass(double freeness, int drifted = 15)
{
	TGridOptions o;	 // Bayes
	o.freeness_certainty = freeness;
	GridMapper m(o);
	const auto scan = wallScan(2.0f);
	const ScanBeams b = makeScanBeams(scan, static_cast<float>(o.min_range));
	for (int k = 0; k < 5; k++) m.insert(scan, b, TPose2D(0, 0, 0));
	for (int k = 0; k < drifted; k++) m.insert(scan, b, TPose2D(0.3, 0, 0));
	return m.grid().getCell(m.grid().x2idx(2.0), m.grid().y2idx(0.0));
}
}  // namespace

TEST(FreenessCertainty, ReachesMrptsInsertionOptions)
{
	TGridOptions o;
	EXPECT_EQ(GridMapper(o).grid().insertionOptions.maxFreenessUpdateCertainty, 0.0f);
	o.freeness_certainty = 0.6;
	EXPECT_FLOAT_EQ(GridMapper(o).grid().insertionOptions.maxFreenessUpdateCertainty, 0.6f);
}

TEST(FreenessCertainty, AWeakerFreeUpdateKeepsTheWall)
{
	const float asOccupancy = wallAfterDriftedPass(0.0), weak = wallAfterDriftedPass(0.55);
	// The wall was occupied before the drifted pass, and the default free
	// update erases it (else this proves nothing; measured 0.81); 0.55
	// keeps it (measured 0.006).
	ASSERT_LT(wallAfterDriftedPass(0.0, 0), 0.2f);
	ASSERT_GT(asOccupancy, 0.5f);
	EXPECT_LT(weak, 0.1f) << "free probability " << weak << " vs " << asOccupancy;
}

TEST(FreenessCertainty, ReadFromTheIniAndValidated)
{
	mrpt::config::CConfigFileMemory ini;
	ini.write("GRID", "freeness_certainty", 0.6);
	TGridOptions o;
	o.loadFromConfigFile(ini, "GRID");
	EXPECT_DOUBLE_EQ(o.freeness_certainty, 0.6);
	for (const double bad : {-0.1, 0.3, 0.5, 1.0, 1.5})
	{
		ini.write("GRID", "freeness_certainty", bad);
		TGridOptions p;
		EXPECT_THROW(p.loadFromConfigFile(ini, "GRID"), std::invalid_argument) << bad;
	}
}
