#include "metric/DynamicBeams.h"
#include "metric/GridValues.h"

#include <cmath>

namespace mrpt_gbaram
{
std::size_t flagDynamicBeams(
	const mrpt::maps::COccupancyGridMap2D& grid, const ScanBeams& b,
	const mrpt::math::TPose2D& pose, double min_free, int margin_cells, std::vector<uint8_t>& flags)
{
	const auto& lut = RawCellTables::instance();
	const auto& cells = grid.getRawMap();
	const int sx = static_cast<int>(grid.getSizeX()), sy = static_cast<int>(grid.getSizeY());
	// Free with probability >= min_free <=> paper value 1 - 2 p_free <= this.
	const float maxPaper = static_cast<float>(1.0 - 2.0 * min_free);
	const double c = std::cos(pose.phi), s = std::sin(pose.phi);
	const int m = margin_cells;
	flags.assign(b.size(), 0);
	std::size_t n = 0;
	for (std::size_t i = 0; i < b.size(); i++)
	{
		const int cx = grid.x2idx(pose.x + c * b.x[i] - s * b.y[i]);
		const int cy = grid.y2idx(pose.y + s * b.x[i] + c * b.y[i]);
		if (cx - m < 0 || cy - m < 0 || cx + m >= sx || cy + m >= sy) continue;
		bool free = true;
		for (int y = cy - m; y <= cy + m && free; y++)
		{
			const auto* row = &cells[static_cast<std::size_t>(y) * static_cast<std::size_t>(sx)];
			for (int x = cx - m; x <= cx + m; x++)
				if (lut.paper(row[x]) > maxPaper)
				{
					free = false;
					break;
				}
		}
		if (free)
		{
			flags[i] = 1;
			n++;
		}
	}
	return n;
}

ScanBeams keepUnflagged(const ScanBeams& b, const std::vector<uint8_t>& flags)
{
	ScanBeams out;
	out.sensor_x = b.sensor_x;
	out.sensor_y = b.sensor_y;
	out.max_range = b.max_range;
	out.counts = b.counts;
	for (std::size_t i = 0; i < b.size(); i++)
	{
		if (flags[i]) continue;
		out.x.push_back(b.x[i]);
		out.y.push_back(b.y[i]);
		out.range.push_back(b.range[i]);
		out.angle.push_back(b.angle[i]);
	}
	return out;
}

}  // namespace mrpt_gbaram
