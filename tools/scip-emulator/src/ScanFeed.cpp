#include <gbaram_apps/io/ScanSource.h>
#include <gbaram_scip/ScanFeed.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/random/RandomGenerators.h>

#include <cmath>
#include <stdexcept>

namespace gbaram_scip
{
std::vector<uint32_t> toScipRanges(
	const mrpt::obs::CObservation2DRangeScan& scan, const ScipDeviceInfo& device)
{
	const std::size_t n = scan.getScanSize();
	if (n != device.steps())
		throw std::invalid_argument(
			"toScipRanges: scan has " + std::to_string(n) + " beams, the device " +
			std::to_string(device.steps()) + " steps");
	std::vector<uint32_t> out(n, 1);
	for (std::size_t i = 0; i < n; i++)
	{
		const std::size_t k = scan.rightToLeft ? i : n - 1 - i;
		const float r = scan.getScanRange(i);
		if (!scan.getScanRangeValidity(i) || !std::isfinite(r)) continue;
		const double mm = std::round(r * 1000.0);
		if (mm < device.dmin_mm || mm > device.dmax_mm) continue;
		out[k] = static_cast<uint32_t>(mm);
	}
	return out;
}

ScipDeviceInfo deviceFor(const mrpt::obs::CObservation2DRangeScan& scan)
{
	ScipDeviceInfo d;
	const auto n = static_cast<uint32_t>(scan.getScanSize());
	if (n < 2) throw std::invalid_argument("deviceFor: a scan needs at least 2 beams");
	d.amin = 0;
	d.amax = n - 1;
	d.afrt = n / 2;
	d.ares = static_cast<uint32_t>(std::lround(n * 2.0 * M_PI / scan.aperture));
	d.dmax_mm = static_cast<uint32_t>(std::min(262143.0, std::round(scan.maxRange * 1000.0)));
	d.model = "EMULATED";
	return d;
}

ScipScanList scansFromLog(const std::string& path, ScipDeviceInfo& device)
{
	auto src = gbaram_apps::openScanSource(path);
	ScipScanList out;
	gbaram_apps::ScanRecord rec;
	while (src->next(rec))
	{
		if (out.empty()) device = deviceFor(*rec.scan);
		if (rec.scan->getScanSize() != device.steps())
			throw std::runtime_error(
				rec.where + ": scan of " + std::to_string(rec.scan->getScanSize()) +
				" beams; the first had " + std::to_string(device.steps()));
		out.push_back(toScipRanges(*rec.scan, device));
	}
	if (out.empty()) throw std::runtime_error(path + ": no 2D laser scans");
	return out;
}

ScipScanList simulateScans(
	const mrpt::maps::COccupancyGridMap2D& world, const std::vector<mrpt::math::TPose2D>& poses,
	const ScipDeviceInfo& device, double noiseStd, uint32_t seed)
{
	mrpt::random::getRandomGenerator().randomize(seed);
	ScipScanList out;
	out.reserve(poses.size());
	for (const auto& p : poses)
	{
		mrpt::obs::CObservation2DRangeScan s;
		s.aperture = static_cast<float>(device.driverAperture());
		s.rightToLeft = true;
		s.maxRange = static_cast<float>(device.dmax_mm / 1000.0);
		world.laserScanSimulator(
			s, mrpt::poses::CPose2D(p), 0.5f, device.steps(), static_cast<float>(noiseStd));
		out.push_back(toScipRanges(s, device));
	}
	return out;
}

mrpt::maps::COccupancyGridMap2D builtinRoom()
{
	mrpt::maps::COccupancyGridMap2D g(-1.0f, 13.0f, -1.0f, 9.0f, 0.05f);
	const float res = g.getResolution();
	auto box = [&](double x0, double y0, double x1, double y1, float v) {
		for (double y = y0; y < y1; y += res)
			for (double x = x0; x < x1; x += res) g.setCell(g.x2idx(x), g.y2idx(y), v);
	};
	box(-1, -1, 13, 9, 0.5f);  // unknown outside
	box(-0.2, -0.2, 12.2, 8.2, 0.0f);  // walls
	box(0, 0, 12, 8, 1.0f);	 // free room
	box(3.0, 3.6, 3.4, 4.4, 0.0f);	// pillars and boxes
	box(6.0, 3.8, 6.6, 4.2, 0.0f);
	box(8.8, 3.5, 9.2, 4.5, 0.0f);
	box(0, 6.5, 1.2, 8, 0.0f);
	box(10.5, 0, 12, 0.8, 0.0f);
	box(5.0, 7.6, 7.0, 8, 0.0f);
	box(2.0, 0, 2.3, 1.0, 0.0f);
	return g;
}

std::vector<mrpt::math::TPose2D> builtinRoomPath(double speed, double rateHz, unsigned laps)
{
	const double a = 4.0, b = 2.2, cx = 6.0, cy = 4.0;
	const double perimeter = M_PI * (3 * (a + b) - std::sqrt((3 * a + b) * (a + 3 * b)));
	const auto n = static_cast<std::size_t>(perimeter / speed * rateHz * laps);
	std::vector<mrpt::math::TPose2D> out;
	for (std::size_t i = 0; i < n; i++)
	{
		const double t = 2 * M_PI * laps * static_cast<double>(i) / static_cast<double>(n);
		out.emplace_back(
			cx + a * std::cos(t), cy + b * std::sin(t),
			std::atan2(b * std::cos(t), -a * std::sin(t)));
	}
	return out;
}

}  // namespace gbaram_scip
