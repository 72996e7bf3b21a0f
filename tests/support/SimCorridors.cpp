/* gbaram_test — the long-corridor building, its path and its faulty
 * odometry. See SimCorridors.h. */
#include "SimCorridors.h"

#include <mrpt/math/wrap2pi.h>
#include <mrpt/system/datetime.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gbaram_test
{
namespace
{
struct Box
{
	double x0, y0, x1, y1;
};

// The ring of corridors, and the few features: door recesses every 8 m
// along the long corridors, alternating between the two walls, and one in
// each short corridor.
std::vector<Box> freeBoxes()
{
	std::vector<Box> b = {{0, 0, 64, 2},   {0, 12, 64, 14},	 {0, 0, 2, 14},
						  {62, 0, 64, 14}, {64, 6, 64.3, 7}, {-0.3, 8, 0, 9}};
	for (int k = 0; k < 7; k++)
	{
		const double x = 6 + 8 * k + (k % 3) * 0.7;	 // not evenly spaced
		if (k % 2 == 0)
		{
			b.push_back({x, -0.3, x + 1, 0});  // bottom corridor, outer wall
			b.push_back({x + 3, 14, x + 4, 14.3});	// top corridor, outer wall
		}
		else
		{
			b.push_back({x, 2, x + 1, 2.3});  // bottom corridor, inner wall
			b.push_back({x + 3, 11.7, x + 4, 12});	// top corridor, inner wall
		}
	}
	return b;
}

constexpr double kRadius = 1.0;	 // corner radius of the path [m]
constexpr double kCornerSpeed = 0.4;  // [m/s]: 0.4 rad/s on a 1 m radius

/** Piece i of the path: straights and quarter circles, counter-clockwise. */
struct Segment
{
	mrpt::math::TPose2D start;
	double k, length;

	mrpt::math::TPose2D at(double s) const
	{
		const double th0 = start.phi;
		if (k == 0) return {start.x + s * std::cos(th0), start.y + s * std::sin(th0), th0};
		const double th = th0 + k * s;
		return {
			start.x + (std::sin(th) - std::sin(th0)) / k,
			start.y - (std::cos(th) - std::cos(th0)) / k, th};
	}
};

std::vector<Segment> pathSegments()
{
	// bottom (from x = 4), right, top, left, bottom (to x = 4)
	const double straights[5] = {58, 10, 60, 10, 2};
	std::vector<Segment> out;
	mrpt::math::TPose2D p{4, 1, 0};
	for (int i = 0; i < 5; i++)
	{
		out.push_back({p, 0, straights[i]});
		p = out.back().at(straights[i]);
		if (i == 4) break;
		out.push_back({p, 1.0 / kRadius, 0.5 * M_PI * kRadius});
		p = out.back().at(out.back().length);
		p.phi = mrpt::math::wrapToPi((i + 1) * 0.5 * M_PI);
	}
	return out;
}

/** Pose and speed limit at distance s along the path. */
mrpt::math::TPose2D poseAt(const std::vector<Segment>& segs, double s, double& speedCap)
{
	for (const auto& g : segs)
	{
		if (s <= g.length)
		{
			speedCap = g.k == 0 ? 1e9 : kCornerSpeed;
			auto p = g.at(s);
			p.phi = mrpt::math::wrapToPi(p.phi);
			return p;
		}
		s -= g.length;
	}
	speedCap = 1e9;
	return segs.back().at(segs.back().length);
}

/** The ground truth: stepping the distance driven at v (capped in the
 * corners), standing still for a while at o.stopAtS. */
void makeGroundTruth(const CorridorRunOptions& o, CorridorRun& r)
{
	const auto segs = pathSegments();
	for (const auto& g : segs) r.length += g.length;
	double s = 0;
	const int stopSamples = static_cast<int>(std::lround(o.stopSeconds * o.hz));
	int stopLeft = -1;	// -1: not reached yet
	for (std::size_t k = 0; s <= r.length; k++)
	{
		double cap;
		mrpt_gbaram::TimedPose2D tp;
		tp.pose = poseAt(segs, s, cap);
		tp.t = mrpt::Clock::toDouble(mrpt::Clock::fromDouble(1000.0 + k / o.hz));
		r.gt.push_back(tp);
		r.pathS.push_back(s);
		if (stopLeft < 0 && s >= o.stopAtS) stopLeft = stopSamples;
		if (stopLeft > 0)
		{
			stopLeft--;
			continue;
		}
		s += std::min(o.v, cap) / o.hz;
	}
}

/** Dead reckoning from the true increments, with a scale error, a heading
 * bias, wheel slip while standing still, one jump, and a constant lag. */
void makeOdometry(const CorridorRunOptions& o, CorridorRun& r)
{
	using mrpt::poses::CPose2D;
	std::vector<CPose2D> wheel(r.gt.size());
	wheel[0] = CPose2D(10, -5, mrpt::DEG2RAD(30.0));  // any frame will do
	bool jumped = false;
	for (std::size_t k = 1; k < r.gt.size(); k++)
	{
		const CPose2D inc = CPose2D(r.gt[k].pose) - CPose2D(r.gt[k - 1].pose);
		const double d = std::hypot(inc.x(), inc.y());
		CPose2D step(
			inc.x() * (1 + o.odoScaleError), inc.y() * (1 + o.odoScaleError),
			inc.phi() + o.odoHeadingBias * d);
		if (d < 1e-9 && r.pathS[k] > 0) step = CPose2D(o.v / o.hz, 0, 0);  // slip
		if (!jumped && r.pathS[k] >= o.jumpAtS)
		{
			step = step + CPose2D(o.jumpXY, 0, o.jumpPhi);
			jumped = true;
		}
		wheel[k] = wheel[k - 1] + step;
	}
	const long lag = std::lround(o.timeOffset * o.hz);
	r.odometry.resize(r.gt.size());
	for (std::size_t k = 0; k < r.gt.size(); k++)
		r.odometry[k] = wheel[static_cast<std::size_t>(std::max(0L, static_cast<long>(k) - lag))];
}
}  // namespace

mrpt::maps::COccupancyGridMap2D makeLongCorridorWorld(double resolution)
{
	mrpt::maps::COccupancyGridMap2D g(-1.0f, 65.5f, -1.0f, 15.5f, static_cast<float>(resolution));
	g.fill(0.0f);  // everything is wall ...
	for (const Box& b : freeBoxes())  // ... but the corridors and recesses
	{
		const int i0 = std::max(0, g.x2idx(b.x0)),
				  i1 = std::min<int>(g.getSizeX() - 1, g.x2idx(b.x1));
		const int j0 = std::max(0, g.y2idx(b.y0)),
				  j1 = std::min<int>(g.getSizeY() - 1, g.y2idx(b.y1));
		for (int j = j0; j <= j1; j++)
			for (int i = i0; i <= i1; i++)
			{
				const double x = g.idx2x(i), y = g.idx2y(j);
				if (x >= b.x0 && x <= b.x1 && y >= b.y0 && y <= b.y1) g.setCell(i, j, 1.0f);
			}
	}
	return g;
}

CorridorRun simulateCorridorRun(const CorridorRunOptions& o)
{
	if (o.v <= 0 || o.hz <= 0 || o.stopSeconds < 0 || o.timeOffset < 0)
		throw std::invalid_argument("simulateCorridorRun: v, hz > 0; stop, offset >= 0");
	CorridorRun r;
	makeGroundTruth(o, r);
	makeOdometry(o, r);
	r.scans = simulateScans(makeLongCorridorWorld(), r.gt, o.scans);
	return r;
}

double headingDriftPer100m(
	const mrpt_gbaram::Trajectory& est, const mrpt_gbaram::Trajectory& gt,
	const std::vector<double>& pathS)
{
	const std::size_t n = std::min({est.size(), gt.size(), pathS.size()});
	if (n < 2) return 0;
	// Heading error, unwrapped along the run, against the distance driven.
	double prev = 0, offset = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
	for (std::size_t i = 0; i < n; i++)
	{
		const double e = mrpt::math::wrapToPi(est[i].pose.phi - gt[i].pose.phi);
		if (i > 0 && e - prev > M_PI) offset -= 2 * M_PI;
		if (i > 0 && e - prev < -M_PI) offset += 2 * M_PI;
		prev = e;
		const double x = pathS[i], y = e + offset;
		sx += x;
		sy += y;
		sxx += x * x;
		sxy += x * y;
	}
	const double den = n * sxx - sx * sx;
	return den > 0 ? 100.0 * (n * sxy - sx * sy) / den : 0.0;
}

}  // namespace gbaram_test
