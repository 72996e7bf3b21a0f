/* mrpt_gbaram — negative evidence on a known grid. See ScanAgreement.h. */
#include <mrpt_gbaram/localize/ScanAgreement.h>

#include <algorithm>
#include <cmath>

namespace mrpt_gbaram
{
namespace
{
constexpr float kOccupied = 0.35f, kFree = 0.65f;

/** Free probability of cell (cx, cy); 0.5 (unknown) outside the grid. */
float cellAt(const mrpt::maps::COccupancyGridMap2D& g, int cx, int cy)
{
	if (cx < 0 || cy < 0 || cx >= static_cast<int>(g.getSizeX()) ||
		cy >= static_cast<int>(g.getSizeY()))
		return 0.5f;
	return g.getCell(cx, cy);
}

bool known(float v)
{
	return v < kOccupied || v > kFree;
}

/** One beam, from the sensor (ox, oy) to the endpoint (ex, ey). */
void checkBeam(
	const mrpt::maps::COccupancyGridMap2D& g, double ox, double oy, double ex, double ey,
	double margin, ScanAgreement& out)
{
	const double res = g.getResolution();
	const double dx = ex - ox, dy = ey - oy, len = std::hypot(dx, dy);
	bool seen = false, through = false;
	// The ray up to the margin before the endpoint.
	const int n = static_cast<int>((len - margin) / res);
	for (int k = 1; k < n && !through; k++)
	{
		const double f = k * res / len;
		const float v = cellAt(g, g.x2idx(ox + f * dx), g.y2idx(oy + f * dy));
		seen = seen || known(v);
		through = v < kOccupied;
	}
	// The endpoint and its neighbourhood.
	const int ecx = g.x2idx(ex), ecy = g.y2idx(ey);
	const int r = std::max(1, static_cast<int>(std::ceil(margin / res)));
	bool hit = false;
	for (int y = ecy - r; y <= ecy + r && !hit; y++)
		for (int x = ecx - r; x <= ecx + r && !hit; x++) hit = cellAt(g, x, y) < kOccupied;
	const float ve = cellAt(g, ecx, ecy);
	seen = seen || known(ve) || hit;
	if (!seen) return;
	out.covered++;
	if (through)
		out.through++;
	else if (hit)
		out.hits++;
	else if (ve > kFree)
		out.in_free++;
}

}  // namespace

ScanAgreement scanAgreement(
	const mrpt::maps::COccupancyGridMap2D& grid, const ScanBeams& beams,
	const mrpt::math::TPose2D& pose, double margin, std::size_t max_beams)
{
	ScanAgreement out;
	if (beams.empty() || max_beams == 0) return out;
	const double c = std::cos(pose.phi), s = std::sin(pose.phi);
	const double ox = pose.x + c * beams.sensor_x - s * beams.sensor_y;
	const double oy = pose.y + s * beams.sensor_x + c * beams.sensor_y;
	const std::size_t step = std::max<std::size_t>(1, (beams.size() + max_beams - 1) / max_beams);
	for (std::size_t i = 0; i < beams.size(); i += step)
	{
		out.beams++;
		const double ex = pose.x + c * beams.x[i] - s * beams.y[i];
		const double ey = pose.y + s * beams.x[i] + c * beams.y[i];
		checkBeam(grid, ox, oy, ex, ey, margin, out);
	}
	return out;
}

}  // namespace mrpt_gbaram
