#include <mrpt_gbaram/Fitness.h>
#include <mrpt_gbaram/GridValues.h>

#include <cmath>

namespace mrpt_gbaram
{
namespace
{
/** Cell index of a world coordinate: floor((u - origin) / res). Using a
 * precomputed 1/res and a floor on float keeps the loop cheap. */
inline int cellOf(float u, float origin, float invRes)
{
	return static_cast<int>(std::floor((u - origin) * invRes));
}
}  // namespace

double fitnessPaper(
	const mrpt::maps::COccupancyGridMap2D& grid, const ScanBeams& b,
	const mrpt::math::TPose2D& p)
{
	const auto& lut = RawCellTables::instance();
	const auto& cells = grid.getRawMap();
	const int sx = static_cast<int>(grid.getSizeX());
	const int sy = static_cast<int>(grid.getSizeY());
	const float ox = grid.getXMin(), oy = grid.getYMin();
	const float inv = 1.0f / grid.getResolution();
	const float c = static_cast<float>(std::cos(p.phi));
	const float s = static_cast<float>(std::sin(p.phi));
	const float px = static_cast<float>(p.x), py = static_cast<float>(p.y);
	double sum = 0;
	const std::size_t n = b.size();
	for (std::size_t i = 0; i < n; i++)
	{
		const float wx = px + c * b.x[i] - s * b.y[i];
		const float wy = py + s * b.x[i] + c * b.y[i];
		// Algorithm 1's index, ceil(alpha_Map u) (see paperCellIndex()).
		const int cx = static_cast<int>(std::ceil((wx - ox) * inv)) - 1;
		const int cy = static_cast<int>(std::ceil((wy - oy) * inv)) - 1;
		if (cx < 0 || cy < 0 || cx >= sx || cy >= sy) continue;
		sum += lut.paper(cells[static_cast<std::size_t>(cx + cy * sx)]);
	}
	return sum;
}

double fitnessField(
	const MatchField& f, const ScanBeams& b, const mrpt::math::TPose2D& p)
{
	const float* data = f.data();
	const int sx = f.sizeX(), sy = f.sizeY();
	const float ox = static_cast<float>(f.xMin());
	const float oy = static_cast<float>(f.yMin());
	const float inv = static_cast<float>(1.0 / f.resolution());
	const float c = static_cast<float>(std::cos(p.phi));
	const float s = static_cast<float>(std::sin(p.phi));
	const float px = static_cast<float>(p.x), py = static_cast<float>(p.y);
	float sum = 0;
	const std::size_t n = b.size();
	const float* bx = b.x.data();
	const float* by = b.y.data();
	for (std::size_t i = 0; i < n; i++)
	{
		const float wx = px + c * bx[i] - s * by[i];
		const float wy = py + s * bx[i] + c * by[i];
		const int cx = cellOf(wx, ox, inv), cy = cellOf(wy, oy, inv);
		if (static_cast<unsigned>(cx) >= static_cast<unsigned>(sx) ||
			static_cast<unsigned>(cy) >= static_cast<unsigned>(sy))
			continue;
		sum += data[cx + cy * sx];
	}
	return sum;
}

double fitnessFieldWithGradient(
	const MatchField& f, const ScanBeams& b, const mrpt::math::TPose2D& p,
	double grad[3])
{
	const double c = std::cos(p.phi), s = std::sin(p.phi);
	grad[0] = grad[1] = grad[2] = 0;
	double sum = 0;
	for (std::size_t i = 0; i < b.size(); i++)
	{
		const double lx = b.x[i], ly = b.y[i];
		const double wx = p.x + c * lx - s * ly;
		const double wy = p.y + s * lx + c * ly;
		double gx, gy;
		sum += f.bilinear(wx, wy, gx, gy);
		grad[0] += gx;
		grad[1] += gy;
		// d(wx)/dphi = -s lx - c ly ; d(wy)/dphi = c lx - s ly
		grad[2] += gx * (-s * lx - c * ly) + gy * (c * lx - s * ly);
	}
	return sum;
}

}  // namespace mrpt_gbaram
