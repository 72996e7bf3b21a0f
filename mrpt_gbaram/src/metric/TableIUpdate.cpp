#include "metric/TableIUpdate.h"

#include <algorithm>
#include <cmath>

namespace mrpt_gbaram
{
ScanExtent scanExtent(const ScanBeams& beams, const mrpt::math::TPose2D& p)
{
	const double c = std::cos(p.phi), s = std::sin(p.phi);
	ScanExtent e{p.x, p.x, p.y, p.y};
	for (std::size_t i = 0; i < beams.size(); i++)
	{
		const double wx = p.x + c * beams.x[i] - s * beams.y[i];
		const double wy = p.y + s * beams.x[i] + c * beams.y[i];
		e.x0 = std::min(e.x0, wx);
		e.x1 = std::max(e.x1, wx);
		e.y0 = std::min(e.y0, wy);
		e.y1 = std::max(e.y1, wy);
	}
	return e;
}

void growGridToFit(mrpt::maps::COccupancyGridMap2D& grid, const ScanExtent& e, double margin)
{
	const double x0 = e.x0 - margin, y0 = e.y0 - margin;
	const double x1 = e.x1 + margin, y1 = e.y1 + margin;
	if (x0 < grid.getXMin() || x1 > grid.getXMax() || y0 < grid.getYMin() || y1 > grid.getYMax())
	{
		grid.resizeGrid(
			static_cast<float>(std::min<double>(x0, grid.getXMin())),
			static_cast<float>(std::max<double>(x1, grid.getXMax())),
			static_cast<float>(std::min<double>(y0, grid.getYMin())),
			static_cast<float>(std::max<double>(y1, grid.getYMax())), 0.5f, true);
	}
}

std::size_t insertScanTableI(
	mrpt::maps::COccupancyGridMap2D& grid, const ScanBeams& beams, const mrpt::math::TPose2D& p,
	double alpha_res)
{
	return insertScanTableI(grid, beams, p, alpha_res, scanExtent(beams, p));
}

std::size_t insertScanTableI(
	mrpt::maps::COccupancyGridMap2D& grid, const ScanBeams& beams, const mrpt::math::TPose2D& p,
	double alpha_res, const ScanExtent& extent)
{
	if (beams.empty()) return 0;
	growGridToFit(grid, extent, 2.0 * grid.getResolution());

	const auto& lut = RawCellTables::instance();
	const double res = grid.getResolution();
	const double ox = grid.getXMin(), oy = grid.getYMin();
	const int sx = static_cast<int>(grid.getSizeX());
	const int sy = static_cast<int>(grid.getSizeY());
	const double c = std::cos(p.phi), s = std::sin(p.phi);
	// The beam starts at the sensor origin (x_p, y_p of Algorithm 1).
	const double xp = p.x + c * beams.sensor_x - s * beams.sensor_y;
	const double yp = p.y + s * beams.sensor_x + c * beams.sensor_y;

	auto update = [&](int cx, int cy, bool endpoint) {
		if (cx < 0 || cy < 0 || cx >= sx || cy >= sy) return;
		auto* cell = grid.getRow(cy) + cx;
		const CellState next = tableITransition(lut.state(*cell), endpoint);
		*cell = lut.code(next);
	};

	std::size_t visited = 0;
	for (std::size_t i = 0; i < beams.size(); i++)
	{
		const double d = beams.range[i];
		const double a = beams.angle[i] + p.phi;  // theta_i + r_p
		const double dx = d * std::cos(a), dy = d * std::sin(a);
		const int L = std::max(1, static_cast<int>(std::ceil(alpha_res * d)));
		const int ex = paperCellIndex(xp + dx, ox, res);
		const int ey = paperCellIndex(yp + dy, oy, res);
		for (int j = 1; j < L; j++)
		{
			const double f = static_cast<double>(j) / L;
			const int cx = paperCellIndex(xp + f * dx, ox, res);
			const int cy = paperCellIndex(yp + f * dy, oy, res);
			if (cx == ex && cy == ey) continue;
			update(cx, cy, false);
			visited++;
		}
		update(ex, ey, true);  // j = L
		visited++;
	}
	return visited;
}

}  // namespace mrpt_gbaram
