// gbaram-bench's microbenchmark world (micro_world.h).
#include "micro_world.h"

#include <cmath>

namespace micro
{
mrpt::maps::COccupancyGridMap2D room()
{
	mrpt::maps::COccupancyGridMap2D g(-12, 12, -8, 8, 0.05f);
	for (int y = 0; y < static_cast<int>(g.getSizeY()); y++)
		for (int x = 0; x < static_cast<int>(g.getSizeX()); x++)
		{
			const double wx = g.idx2x(x), wy = g.idx2y(y);
			const bool inside = std::abs(wx) < 10 && std::abs(wy) < 6;
			const bool box = (std::abs(wx - 3) < 0.5 && std::abs(wy - 2) < 0.4) ||
				(std::abs(wx + 4) < 0.3 && std::abs(wy + 3) < 0.8) ||
				(std::abs(wx - 7) < 0.2 && std::abs(wy + 1) < 1.5);
			g.setCell(x, y, inside && !box ? 1.0f : 0.0f);
		}
	return g;
}

mrpt::obs::CObservation2DRangeScan scanIn(
	const mrpt::maps::COccupancyGridMap2D& g, std::size_t beams, double aperture,
	const mrpt::poses::CPose2D& pose)
{
	mrpt::obs::CObservation2DRangeScan s;
	s.aperture = static_cast<float>(aperture);
	s.maxRange = 30.0f;
	s.resizeScan(beams);
	g.laserScanSimulator(s, pose, 0.5f, beams, 0.01f);
	return s;
}

double apertureFor(std::size_t beams)
{
	return beams == 1081 ? 4.712389 : 3.141593;
}

}  // namespace micro
