/* gbaram_test — people in the corridor loop. See SimPeople.h. */
#include "SimPeople.h"

#include <mrpt/random/RandomGenerators.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace gbaram_test
{
namespace
{
/** Uniform in [a,b) from a mt19937 (portable, unlike std::uniform_*). */
double uniformIn(std::mt19937& rng, double a, double b)
{
	return a + (b - a) * (static_cast<double>(rng()) / 4294967296.0);
}

// The loop's centre-line rectangle (SimWorld.cpp) and its half width.
constexpr double kX0 = 1, kX1 = 23, kY0 = 1, kY1 = 15;
constexpr double kHalfWidth = 1.0;

/** Point at arclength s (counter-clockwise from the lower-left corner) on
 * the centre-line rectangle inset by d. */
mrpt::math::TPoint2D onInsetRectangle(double s, double d)
{
	const double x0 = kX0 + d, x1 = kX1 - d, y0 = kY0 + d, y1 = kY1 - d;
	const double w = x1 - x0, h = y1 - y0, per = 2 * (w + h);
	s = std::fmod(s, per);
	if (s < 0) s += per;
	if (s < w) return {x0 + s, y0};
	if (s < w + h) return {x1, y0 + (s - w)};
	if (s < 2 * w + h) return {x1 - (s - w - h), y1};
	return {x0, y1 - (s - 2 * w - h)};
}

/** Distance along the unit ray (o, u) to the disc (c, r); +inf if missed or
 * if the ray starts inside it. */
double rayDisc(
	const mrpt::math::TPoint2D& o, double ux, double uy, const Person& p,
	const mrpt::math::TPoint2D& c)
{
	const double cx = c.x - o.x, cy = c.y - o.y;
	const double inf = std::numeric_limits<double>::infinity();
	const double d2 = cx * cx + cy * cy;
	if (d2 <= p.radius * p.radius) return inf;
	const double b = cx * ux + cy * uy;
	const double q = d2 - b * b;
	if (b <= 0 || q >= p.radius * p.radius) return inf;
	return b - std::sqrt(p.radius * p.radius - q);
}

/** People of the two roles, then the others; all drawn from `rng`. */
std::vector<Person> drawPeople(
	const PeopleOptions& o, const mrpt::math::TPose2D& start, double robotSpeed)
{
	std::mt19937 rng(o.seed);
	std::vector<Person> out;
	for (unsigned k = 0; k < o.count; k++)
	{
		Person p;
		p.radius = uniformIn(rng, o.minRadius, o.maxRadius);
		p.speed = uniformIn(rng, o.minSpeed, o.maxSpeed);
		// at least 0.2 m between the disc and the centre line, inside the
		// corridor; either side
		const double side = (rng() & 1u) ? 1.0 : -1.0;
		p.offset = side * uniformIn(rng, p.radius + 0.2, kHalfWidth - p.radius);
		const double ahead = uniformIn(rng, 4.0, 8.0);	// [m] ahead of the robot
		if (k == 1)
		{
			p.follower = true;
			p.speed = robotSpeed;
			p.offset = side * uniformIn(rng, 0.0, 0.4);
			p.lead = ahead / robotSpeed;
			out.push_back(p);
			continue;
		}
		p.dir = (k % 2 == 0 && k > 0) ? 1 : -1;
		// person 0: in the robot's (bottom) corridor, `ahead` metres in front
		const double xStart = k == 0 ? start.x + ahead : uniformIn(rng, kX0, kX1);
		p.s0 = k == 0 ? xStart - (kX0 + p.offset) : uniformIn(rng, 0.0, 72.0);
		out.push_back(p);
	}
	return out;
}
}  // namespace

PeopleWorld::PeopleWorld(const mrpt_gbaram::Trajectory& robot, const PeopleOptions& o)
	: robot_(robot), seed_(o.seed)
{
	if (robot.size() < 2 || o.count < 2)
		throw std::invalid_argument("PeopleWorld: need >= 2 poses and >= 2 people");
	if (!(o.minSpeed > 0 && o.minSpeed <= o.maxSpeed && o.minRadius > 0 &&
		  o.minRadius <= o.maxRadius && o.maxRadius < 0.4))
		throw std::invalid_argument("PeopleWorld: bad speed or radius range");
	// The robot's speed on the straight parts: its largest step.
	double v = 0;
	for (std::size_t i = 1; i < robot.size(); i++)
		v = std::max(
			v,
			std::hypot(
				robot[i].pose.x - robot[i - 1].pose.x, robot[i].pose.y - robot[i - 1].pose.y) /
				(robot[i].t - robot[i - 1].t));
	people_ = drawPeople(o, robot.front().pose, v);
}

mrpt::math::TPoint2D PeopleWorld::position(std::size_t k, std::size_t i) const
{
	const Person& p = people_.at(k);
	if (p.follower)
	{
		const double dt = robot_[1].t - robot_[0].t;
		const auto steps = static_cast<std::size_t>(std::lround(p.lead / dt));
		const auto& q = robot_[(i + steps) % robot_.size()].pose;
		return {q.x - p.offset * std::sin(q.phi), q.y + p.offset * std::cos(q.phi)};
	}
	const double t = robot_.at(i).t - robot_.front().t;
	return onInsetRectangle(p.s0 + p.dir * p.speed * t, p.offset);
}

std::size_t PeopleWorld::addToScans(
	std::vector<mrpt::obs::CObservation2DRangeScan::Ptr>& scans, double noiseStd) const
{
	if (scans.size() != robot_.size())
		throw std::invalid_argument("PeopleWorld::addToScans: one scan per robot pose");
	mrpt::random::CRandomGenerator rng(seed_ + 7919u);
	std::size_t hits = 0;
	std::vector<mrpt::math::TPoint2D> centres(people_.size());
	for (std::size_t i = 0; i < scans.size(); i++)
	{
		auto& s = *scans[i];
		const auto& rp = robot_[i].pose;
		for (std::size_t k = 0; k < people_.size(); k++) centres[k] = position(k, i);
		const mrpt::math::TPoint2D o{rp.x, rp.y};
		for (std::size_t b = 0; b < s.getScanSize(); b++)
		{
			const double a = rp.phi + s.getScanAngle(b);
			const double ux = std::cos(a), uy = std::sin(a);
			double best = s.getScanRangeValidity(b) ? s.getScanRange(b) : s.maxRange;
			bool hit = false;
			for (std::size_t k = 0; k < people_.size(); k++)
				if (const double d = rayDisc(o, ux, uy, people_[k], centres[k]); d < best)
				{
					best = d;
					hit = true;
				}
			if (!hit) continue;
			hits++;
			const double r = best + noiseStd * rng.drawGaussian1D_normalized();
			s.setScanRange(b, static_cast<float>(std::max(0.01, r)));
			s.setScanRangeValidity(b, true);
		}
	}
	return hits;
}

bool freeInStaticWorld(
	const mrpt::maps::COccupancyGridMap2D& world, double x, double y, double margin)
{
	const int r = static_cast<int>(std::ceil(margin / world.getResolution()));
	const int cx = world.x2idx(x), cy = world.y2idx(y);
	for (int dy = -r; dy <= r; dy++)
		for (int dx = -r; dx <= r; dx++)
		{
			const int i = cx + dx, j = cy + dy;
			if (i < 0 || j < 0 || i >= static_cast<int>(world.getSizeX()) ||
				j >= static_cast<int>(world.getSizeY()))
				return false;
			if (world.getCell(i, j) <= 0.5f) return false;
		}
	return true;
}

std::size_t countGhostCells(
	const mrpt::maps::COccupancyGridMap2D& world, const mrpt::maps::COccupancyGridMap2D& map,
	const mrpt::math::TPose2D& mapToWorld, double margin, double minOccupied)
{
	const double c = std::cos(mapToWorld.phi), s = std::sin(mapToWorld.phi);
	std::size_t n = 0;
	for (int j = 0; j < static_cast<int>(map.getSizeY()); j++)
		for (int i = 0; i < static_cast<int>(map.getSizeX()); i++)
		{
			if (1.0 - map.getCell(i, j) < minOccupied) continue;
			const double mx = map.idx2x(i), my = map.idx2y(j);
			const double wx = mapToWorld.x + c * mx - s * my;
			const double wy = mapToWorld.y + s * mx + c * my;
			if (freeInStaticWorld(world, wx, wy, margin)) n++;
		}
	return n;
}

}  // namespace gbaram_test
