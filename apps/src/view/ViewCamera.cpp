#include <gbaram_apps/view/ViewCamera.h>

#include <algorithm>
#include <cmath>

namespace gbaram_apps
{
mrpt::math::TPoint2D ViewCamera::toPixel(
	const mrpt::math::TPoint2D& p, unsigned width, unsigned height) const
{
	const double s = pxPerMetre(height);
	return {0.5 * width + (p.x - cx) * s, 0.5 * height - (p.y - cy) * s};
}

mrpt::math::TPoint2D ViewCamera::toWorld(
	double col, double row, unsigned width, unsigned height) const
{
	const double s = pxPerMetre(height);
	return {cx + (col - 0.5 * width) / s, cy - (row - 0.5 * height) / s};
}

void ViewCamera::apply(mrpt::opengl::CCamera& cam) const
{
	cam.setOrthogonal(true);
	cam.setElevationDegrees(90);
	cam.setAzimuthDegrees(-90);
	cam.setPointingAt(cx, cy, 0);
	cam.setZoomDistance(static_cast<float>(zoom));
}

namespace
{
struct BoxGrower
{
	ViewBox b{1e300, 1e300, -1e300, -1e300};
	void add(double x, double y)
	{
		b.x0 = std::min(b.x0, x);
		b.y0 = std::min(b.y0, y);
		b.x1 = std::max(b.x1, x);
		b.y1 = std::max(b.y1, y);
	}
	bool empty() const { return b.x0 > b.x1; }
};

void addObservedCells(BoxGrower& g, const mrpt::maps::COccupancyGridMap2D& grid)
{
	int cx0 = -1, cy0 = -1, cx1 = -1, cy1 = -1;
	for (unsigned y = 0; y < grid.getSizeY(); y++)
		for (unsigned x = 0; x < grid.getSizeX(); x++)
		{
			if (std::abs(grid.getCell(x, y) - 0.5f) <= 0.02f) continue;
			if (cx0 < 0 || static_cast<int>(x) < cx0) cx0 = static_cast<int>(x);
			if (cy0 < 0) cy0 = static_cast<int>(y);
			cx1 = std::max(cx1, static_cast<int>(x));
			cy1 = static_cast<int>(y);
		}
	if (cx0 < 0) return;
	g.add(grid.idx2x(cx0), grid.idx2y(cy0));
	g.add(grid.idx2x(cx1), grid.idx2y(cy1));
}
}  // namespace

ViewBox contentBox(const ViewFrame& f)
{
	BoxGrower g;
	if (f.grid) addObservedCells(g, *f.grid);
	for (const auto& p : f.path) g.add(p.pose.x, p.pose.y);
	for (std::size_t i = 0; i < f.topology.numPlaces(); i++)
		g.add(f.topology.place(i).x, f.topology.place(i).y);
	if (g.empty()) return ViewBox();
	return g.b;
}

ViewCamera fitCamera(const ViewBox& box, unsigned width, unsigned height)
{
	const double w = std::max(1.0, box.x1 - box.x0) * 1.1;
	const double h = std::max(1.0, box.y1 - box.y0) * 1.1;
	const double s = std::min(width / w, height / h);  // px per metre
	ViewCamera c;
	c.cx = 0.5 * (box.x0 + box.x1);
	c.cy = 0.5 * (box.y0 + box.y1);
	c.zoom = 2.0 * height / s;
	return c;
}

}  // namespace gbaram_apps
