#include <mrpt_gbaram/metric/ScanBeams.h>

#include <cmath>

namespace mrpt_gbaram
{
BeamCounts& BeamCounts::operator+=(const BeamCounts& o)
{
	total += o.total;
	valid += o.valid;
	invalid_flag += o.invalid_flag;
	non_finite += o.non_finite;
	non_positive += o.non_positive;
	max_range += o.max_range;
	too_short += o.too_short;
	return *this;
}

ScanBeams ScanBeams::decimated(std::size_t step) const
{
	if (step <= 1) return *this;
	ScanBeams out;
	out.sensor_x = sensor_x;
	out.sensor_y = sensor_y;
	out.max_range = max_range;
	out.counts = counts;
	for (std::size_t i = 0; i < size(); i += step)
	{
		out.x.push_back(x[i]);
		out.y.push_back(y[i]);
		out.range.push_back(range[i]);
		out.angle.push_back(angle[i]);
	}
	return out;
}

ScanBeams makeScanBeams(const mrpt::obs::CObservation2DRangeScan& scan, float min_range)
{
	ScanBeams b;
	const std::size_t n = scan.getScanSize();
	b.counts.total = n;
	b.max_range = scan.maxRange;
	b.x.reserve(n);
	b.y.reserve(n);
	b.range.reserve(n);
	b.angle.reserve(n);

	const double sx = scan.sensorPose.x(), sy = scan.sensorPose.y();
	const double syaw = scan.sensorPose.yaw();
	b.sensor_x = static_cast<float>(sx);
	b.sensor_y = static_cast<float>(sy);
	for (std::size_t i = 0; i < n; i++)
	{
		const float r = scan.getScanRange(i);
		if (!scan.getScanRangeValidity(i))
		{
			b.counts.invalid_flag++;
			continue;
		}
		if (!std::isfinite(r))
		{
			b.counts.non_finite++;
			continue;
		}
		if (r <= 0.0f)
		{
			b.counts.non_positive++;
			continue;
		}
		if (r >= scan.maxRange)
		{
			b.counts.max_range++;
			continue;
		}
		if (r < min_range)
		{
			b.counts.too_short++;
			continue;
		}
		const double a = syaw + scan.getScanAngle(i);
		b.x.push_back(static_cast<float>(sx + r * std::cos(a)));
		b.y.push_back(static_cast<float>(sy + r * std::sin(a)));
		b.range.push_back(r);
		b.angle.push_back(static_cast<float>(a));
	}
	b.counts.valid = b.x.size();
	return b;
}

ScanBeams makeScanBeams(const mrpt::maps::CPointsMap& points)
{
	ScanBeams b;
	const auto& xs = points.getPointsBufferRef_x();
	const auto& ys = points.getPointsBufferRef_y();
	b.counts.total = xs.size();
	float maxR = 0;
	for (std::size_t i = 0; i < xs.size(); i++)
	{
		const float x = xs[i], y = ys[i];
		if (!std::isfinite(x) || !std::isfinite(y))
		{
			b.counts.non_finite++;
			continue;
		}
		const float r = std::hypot(x, y);
		b.x.push_back(x);
		b.y.push_back(y);
		b.range.push_back(r);
		b.angle.push_back(std::atan2(y, x));
		maxR = std::max(maxR, r);
	}
	b.max_range = maxR + 1.0f;
	b.counts.valid = b.x.size();
	return b;
}

}  // namespace mrpt_gbaram
