#include <mrpt_gbaram/eval/MapImage.h>

#include <algorithm>
#include <cmath>

namespace mrpt_gbaram
{
mrpt::img::CImage gridImage(const mrpt::maps::COccupancyGridMap2D& grid)
{
	mrpt::img::CImage img;
	// verticalFlip=false puts row 0 at the largest y (checked empirically).
	grid.getAsImage(img, /*verticalFlip=*/false, /*forceRGB=*/true);
	return img;
}

void drawTrajectory(
	mrpt::img::CImage& img, const mrpt::maps::COccupancyGridMap2D& grid, const Trajectory& traj,
	const mrpt::img::TColor& color, unsigned width)
{
	if (traj.empty()) return;
	const PixelMapper m{grid};
	for (std::size_t i = 1; i < traj.size(); i++)
	{
		const auto& a = traj[i - 1].pose;
		const auto& b = traj[i].pose;
		img.line(m.px(a.x), m.py(a.y), m.px(b.x), m.py(b.y), color, width);
	}
	const auto& p = traj.back().pose;
	const double r = 0.3;  // robot radius drawn [m]
	const int rp = std::max(2, static_cast<int>(r / grid.getResolution()));
	img.drawCircle(m.px(p.x), m.py(p.y), rp, color, width);
	img.line(
		m.px(p.x), m.py(p.y), m.px(p.x + r * std::cos(p.phi)), m.py(p.y + r * std::sin(p.phi)),
		color, width);
}

void drawPlaces(
	mrpt::img::CImage& img, const mrpt::maps::COccupancyGridMap2D& grid,
	const std::vector<mrpt::math::TPoint2D>& places,
	const std::vector<std::pair<std::size_t, std::size_t>>& edges, double radius_m)
{
	const PixelMapper m{grid};
	const unsigned w = std::max(1u, static_cast<unsigned>(0.05 / grid.getResolution()));
	for (const auto& [a, b] : edges)
	{
		if (a >= places.size() || b >= places.size()) continue;
		img.line(
			m.px(places[a].x), m.py(places[a].y), m.px(places[b].x), m.py(places[b].y),
			mrpt::img::TColor(0, 0, 0), w);
	}
	const int r = std::max(2, static_cast<int>(radius_m / grid.getResolution()));
	for (const auto& p : places)
	{
		img.drawCircle(m.px(p.x), m.py(p.y), r, mrpt::img::TColor(220, 0, 0), 2 * w);
		img.drawCircle(m.px(p.x), m.py(p.y), r / 2, mrpt::img::TColor(220, 0, 0), 2 * w);
	}
}

}  // namespace mrpt_gbaram
