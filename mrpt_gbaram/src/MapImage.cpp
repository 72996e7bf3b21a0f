#include <mrpt_gbaram/MapImage.h>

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
	mrpt::img::CImage& img, const mrpt::maps::COccupancyGridMap2D& grid,
	const Trajectory& traj, const mrpt::img::TColor& color, unsigned width)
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
		m.px(p.x), m.py(p.y), m.px(p.x + r * std::cos(p.phi)),
		m.py(p.y + r * std::sin(p.phi)), color, width);
}

}  // namespace mrpt_gbaram
