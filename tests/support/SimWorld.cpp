/* gbaram_test — simulated corridor-loop world, path and laser scans.
 * See SimWorld.h for the overall layout. */
#include "SimWorld.h"

#include <mrpt/math/wrap2pi.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/random/RandomGenerators.h>
#include <mrpt/system/datetime.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <thread>

namespace gbaram_test
{
namespace
{
// ---------------------------------------------------------------- world ----

struct Rect
{
	double x0, y0, x1, y1;
};

// Everything the robot can see, in metres. Doorways are the short rects that
// bridge the 0.2 m gap between the corridor and a room.
const Rect kFree[] = {
	// corridor ring: outer x 0..24, y 0..16; inner block x 2..22, y 2..14
	{0, 0, 24, 2},
	{0, 14, 24, 16},
	{0, 0, 2, 16},
	{22, 0, 24, 16},
	// rooms outside the ring (+ their doorways)
	{3.0, -4.0, 8.5, -0.2},	 // big south room
	{5.0, -0.2, 6.0, 0.0},
	{13.0, -3.0, 16.0, -0.2},  // small south room
	{13.4, -0.2, 14.3, 0.0},
	{24.2, 3.0, 28.0, 9.0},	 // east room
	{24.0, 5.5, 24.2, 6.5},
	{15.0, 16.2, 21.0, 20.0},  // big north room
	{18.0, 16.0, 19.0, 16.2},
	{4.0, 16.2, 7.0, 18.5},	 // small north room
	{5.5, 16.0, 6.4, 16.2},
	// rooms inside the block (+ doorways)
	{2.2, 2.2, 7.5, 6.5},  // south-west inner room, door from the south
	{4.5, 2.0, 5.4, 2.2},
	{10.0, 2.2, 14.0, 5.0},	 // south inner room
	{11.0, 2.0, 12.0, 2.2},
	{16.0, 9.0, 21.8, 13.8},  // north-east inner room, door from the east
	{21.8, 10.5, 22.0, 11.5},
	{2.2, 9.5, 5.0, 12.0},	// west inner room, door from the west
	{2.0, 10.2, 2.2, 11.0},
	// alcoves (recesses) in the corridor walls
	{-0.6, 4.0, 0.0, 5.2},
	{-0.4, 9.5, 0.0, 10.1},
	{-1.5, 12.0, 0.0, 13.2},
	{19.5, -0.5, 20.5, 0.0},
	{10.0, 16.0, 11.5, 16.5},
	{24.0, 12.0, 24.5, 13.0},
	{8.0, 13.4, 8.8, 14.0},
	{18.0, 2.0, 19.0, 2.5},
	{21.5, 3.5, 22.0, 4.3},
};

// Pillars standing in the corridor, >= 0.5 m from the centre line.
struct Pillar
{
	double x, y, halfSize;
	bool round;
};
const Pillar kPillars[] = {
	{9.0, 0.3, 0.15, false},   {17.5, 1.75, 0.125, false}, {23.7, 8.0, 0.15, true},
	{22.3, 12.5, 0.15, false}, {13.0, 15.7, 0.15, false},  {3.5, 14.25, 0.125, true},
	{0.3, 7.0, 0.2, true},	   {1.75, 11.0, 0.1, false},
};

// World bounds: the ring plus the rooms, with a margin.
constexpr double kXMin = -3.0, kXMax = 30.0, kYMin = -6.0, kYMax = 22.0;

enum Cell : uint8_t
{
	Unknown = 0,
	Free,
	Occupied
};

/** A plain raster we draw into before writing the MRPT grid. */
struct Raster
{
	const mrpt::maps::COccupancyGridMap2D& g;
	std::vector<uint8_t> c;
	int nx, ny;
	explicit Raster(const mrpt::maps::COccupancyGridMap2D& grid)
		: g(grid),
		  c(grid.getSizeX() * grid.getSizeY(), Unknown),
		  nx(static_cast<int>(grid.getSizeX())),
		  ny(static_cast<int>(grid.getSizeY()))
	{
	}
	uint8_t& at(int i, int j) { return c[static_cast<size_t>(i + j * nx)]; }

	/** Sets every cell whose centre is inside r (or the circle) to v. */
	void fill(const Rect& r, uint8_t v, bool round = false)
	{
		const double cx = 0.5 * (r.x0 + r.x1), cy = 0.5 * (r.y0 + r.y1);
		const double rad = 0.5 * (r.x1 - r.x0);
		const int i0 = std::max(0, g.x2idx(r.x0)), i1 = std::min(nx - 1, g.x2idx(r.x1));
		const int j0 = std::max(0, g.y2idx(r.y0)), j1 = std::min(ny - 1, g.y2idx(r.y1));
		for (int j = j0; j <= j1; j++)
			for (int i = i0; i <= i1; i++)
			{
				const double x = g.idx2x(i), y = g.idx2y(j);
				if (x < r.x0 || x > r.x1 || y < r.y0 || y > r.y1) continue;
				if (round && std::hypot(x - cx, y - cy) > rad) continue;
				at(i, j) = v;
			}
	}

	/** Turns every unknown cell within `w` cells of a free one into wall. */
	void growWalls(int w)
	{
		std::vector<uint8_t> out = c;
		for (int j = 0; j < ny; j++)
			for (int i = 0; i < nx; i++)
			{
				if (at(i, j) != Unknown) continue;
				bool nearFree = false;
				for (int dj = -w; dj <= w && !nearFree; dj++)
					for (int di = -w; di <= w && !nearFree; di++)
					{
						const int a = i + di, b = j + dj;
						if (a < 0 || b < 0 || a >= nx || b >= ny) continue;
						if (di * di + dj * dj > w * w) continue;
						nearFree = at(a, b) == Free;
					}
				if (nearFree) out[static_cast<size_t>(i + j * nx)] = Occupied;
			}
		c.swap(out);
	}
};

/** Uniform in [a,b) from a mt19937 (portable, unlike std::uniform_*). */
double uniform(std::mt19937& rng, double a, double b)
{
	return a + (b - a) * (static_cast<double>(rng()) / 4294967296.0);
}

/** Random boxes stuck to the 8 corridor walls, kept 2.5 m away from the
 * corners (where the rounded path comes closer to the walls) and at most
 * 0.3 m deep so the centre line keeps >= 0.7 m clearance. */
void addClutter(Raster& r, unsigned count, uint32_t seed)
{
	std::mt19937 rng(seed);
	for (unsigned k = 0; k < count; k++)
	{
		const int wall = static_cast<int>(rng() % 8);
		const double w = uniform(rng, 0.1, 0.5), d = uniform(rng, 0.05, 0.3);
		const bool horizontal = wall < 4;  // walls along x (bottom/top corridors)
		const double along = horizontal ? uniform(rng, 2.5, 21.5 - w) : uniform(rng, 2.5, 13.5 - w);
		// wall coordinate and the side the box grows into the corridor
		static const double kWallPos[8] = {0, 2, 14, 16, 0, 2, 22, 24};
		static const double kInto[8] = {+1, -1, +1, -1, +1, -1, +1, -1};
		const double p = kWallPos[wall], s = kInto[wall];
		const double q0 = std::min(p, p + s * d), q1 = std::max(p, p + s * d);
		Rect box = horizontal ? Rect{along, q0, along + w, q1} : Rect{q0, along, q1, along + w};
		r.fill(box, Occupied);
	}
}

// ----------------------------------------------------------- trajectory ----

/** A piece of the path: a straight line (k = 0) or an arc of curvature k. */
struct Piece
{
	mrpt::math::TPose2D start;
	double k, length, speed;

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

/** One counter-clockwise loop around the rounded rectangle x=1..23,
 * y=1..15, starting and ending at (startX, 1, 0). */
std::vector<Piece> loopPieces(const TrajectoryOptions& o)
{
	const double r = o.cornerRadius;
	const double x0 = 1, x1 = 23, y0 = 1, y1 = 15;
	if (r <= 0 || r > 1.0 + 1e-9 || o.startX < x0 + r || o.startX > x1 - r)
		throw std::invalid_argument("makeLoopTrajectory: bad cornerRadius/startX");
	const double vArc = std::min(o.v, o.maxOmega * r);
	const double arc = 0.5 * M_PI * r;
	// straight lengths in driving order: bottom (part), right, top, left,
	// bottom (rest); each followed by a corner except the last.
	const double straights[5] = {
		x1 - r - o.startX, (y1 - y0) - 2 * r, (x1 - x0) - 2 * r, (y1 - y0) - 2 * r,
		o.startX - (x0 + r)};
	std::vector<Piece> out;
	mrpt::math::TPose2D p{o.startX, y0, 0};
	for (int i = 0; i < 5; i++)
	{
		Piece st{p, 0, straights[i], o.v};
		out.push_back(st);
		p = st.at(st.length);
		if (i == 4) break;
		Piece c{p, 1.0 / r, arc, vArc};
		out.push_back(c);
		p = c.at(c.length);
		p.phi = (i + 1) * 0.5 * M_PI;  // kill round-off in the heading
	}
	return out;
}

}  // namespace

mrpt::maps::COccupancyGridMap2D makeCorridorLoopWorld(const WorldOptions& opts)
{
	mrpt::maps::COccupancyGridMap2D grid(
		kXMin, kXMax, kYMin, kYMax, static_cast<float>(opts.resolution));
	Raster r(grid);
	for (const Rect& f : kFree) r.fill(f, Free);
	r.growWalls(std::max(1, static_cast<int>(std::lround(opts.wallThickness / opts.resolution))));
	for (const Pillar& p : kPillars)
		r.fill(
			{p.x - p.halfSize, p.y - p.halfSize, p.x + p.halfSize, p.y + p.halfSize}, Occupied,
			p.round);
	addClutter(r, opts.clutterCount, opts.clutterSeed);

	for (int j = 0; j < r.ny; j++)
		for (int i = 0; i < r.nx; i++)
		{
			const uint8_t v = r.at(i, j);
			grid.setCell(i, j, v == Free ? 1.0f : (v == Occupied ? 0.0f : 0.5f));
		}
	return grid;
}

double loopLength(const TrajectoryOptions& opts)
{
	double len = 0;
	for (const Piece& p : loopPieces(opts)) len += p.length;
	return len;
}

mrpt_gbaram::Trajectory makeLoopTrajectory(const TrajectoryOptions& opts)
{
	if (opts.v <= 0 || opts.hz <= 0 || opts.maxOmega <= 0)
		throw std::invalid_argument("makeLoopTrajectory: v, hz, maxOmega must be > 0");
	const std::vector<Piece> loop = loopPieces(opts);
	double loopTime = 0;
	for (const Piece& p : loop) loopTime += p.length / p.speed;
	const double total = loopTime * opts.loops;

	mrpt_gbaram::Trajectory out;
	size_t piece = 0;  // the piece the current sample falls in
	double pieceT0 = 0;	 // time (since t0) at which that piece starts
	for (size_t k = 0;; k++)
	{
		double t = k / opts.hz;
		if (t > total + 1e-9) break;
		t = std::min(t, total);
		// advance through pieces (of all loops); the last sample may sit at
		// exactly the end of the last piece.
		while (piece + 1 < loop.size() * opts.loops &&
			   t >= pieceT0 + loop[piece % loop.size()].length / loop[piece % loop.size()].speed)
		{
			pieceT0 += loop[piece % loop.size()].length / loop[piece % loop.size()].speed;
			piece++;
		}
		const Piece& p = loop[piece % loop.size()];
		const double s = std::clamp((t - pieceT0) * p.speed, 0.0, p.length);
		mrpt_gbaram::TimedPose2D tp;
		tp.pose = p.at(s);
		tp.pose.phi = mrpt::math::wrapToPi(tp.pose.phi);
		tp.t = mrpt::Clock::toDouble(mrpt::Clock::fromDouble(opts.t0 + t));
		out.push_back(tp);
	}
	return out;
}

std::vector<mrpt::obs::CObservation2DRangeScan::Ptr> simulateScans(
	const mrpt::maps::COccupancyGridMap2D& world, const mrpt_gbaram::Trajectory& gt,
	const ScanSimOptions& opts)
{
	if (opts.beams < 2) throw std::invalid_argument("simulateScans: beams < 2");
	std::vector<mrpt::obs::CObservation2DRangeScan::Ptr> scans(gt.size());
	const float maxR = static_cast<float>(opts.maxRange);

	// Noise-free ray casting, in parallel (the simulator only reads the grid;
	// with zero noise it never touches MRPT's global random generator).
	auto work = [&](size_t first, size_t step) {
		for (size_t i = first; i < gt.size(); i += step)
		{
			auto s = mrpt::obs::CObservation2DRangeScan::Create();
			s->sensorLabel = "LASER";
			s->timestamp = mrpt::Clock::fromDouble(gt[i].t);
			s->sensorPose = mrpt::poses::CPose3D();
			s->aperture = static_cast<float>(opts.aperture);
			s->maxRange = maxR;
			s->rightToLeft = true;
			s->stdError = static_cast<float>(opts.rangeNoiseStd);
			world.laserScanSimulator(
				*s, mrpt::poses::CPose2D(gt[i].pose), 0.6f, opts.beams, 0.0f, 1, 0.0f);
			scans[i] = s;
		}
	};
	unsigned nThreads = opts.threads ? opts.threads : std::thread::hardware_concurrency();
	nThreads = std::max(1u, std::min<unsigned>(nThreads, 16));
	std::vector<std::thread> pool;
	for (unsigned t = 1; t < nThreads; t++) pool.emplace_back(work, t, nThreads);
	work(0, nThreads);
	for (auto& th : pool) th.join();

	// Noise, sequentially in scan order so it only depends on the seed.
	mrpt::random::CRandomGenerator rng(opts.seed);
	for (auto& s : scans)
		for (size_t b = 0; b < s->getScanSize(); b++)
		{
			if (!s->getScanRangeValidity(b))
			{
				s->setScanRange(b, maxR);  // the simulator leaves other values
				continue;
			}
			float range = s->getScanRange(b);
			if (opts.rangeNoiseStd > 0)
				range += static_cast<float>(opts.rangeNoiseStd * rng.drawGaussian1D_normalized());
			// nothing hit within max range (or noise pushed it out) -> invalid
			if (range >= maxR || range <= 0)
			{
				s->setScanRangeValidity(b, false);
				s->setScanRange(b, maxR);
				continue;
			}
			s->setScanRange(b, range);
		}
	return scans;
}

mrpt::maps::COccupancyGridMap2D makeRoomWorld(float resolution)
{
	mrpt::maps::COccupancyGridMap2D g(-1.0f, 7.5f, -1.0f, 6.0f, resolution);
	auto fill = [&](double x0, double y0, double x1, double y1, float v) {
		for (int cy = 0; cy < static_cast<int>(g.getSizeY()); cy++)
			for (int cx = 0; cx < static_cast<int>(g.getSizeX()); cx++)
			{
				const double x = g.idx2x(cx), y = g.idx2y(cy);
				if (x >= x0 && x <= x1 && y >= y0 && y <= y1) g.setCell(cx, cy, v);
			}
	};
	fill(-0.3, -0.3, 6.8, 5.3, 0.0f);  // solid block
	fill(0.0, 0.0, 6.0, 5.0, 1.0f);	 // the room
	fill(6.0, 2.0, 6.5, 2.8, 1.0f);	 // an alcove in the east wall
	fill(1.0, 3.5, 1.6, 4.2, 0.0f);	 // L-shaped box
	fill(1.0, 3.5, 2.2, 3.8, 0.0f);
	fill(4.4, 1.1, 4.6, 1.3, 0.0f);	 // pillar
	fill(2.5, 0.0, 3.0, 0.4, 0.0f);	 // box on the south wall
	return g;
}

mrpt::obs::CObservation2DRangeScan::Ptr simulateScanAt(
	const mrpt::maps::COccupancyGridMap2D& world, const mrpt::math::TPose2D& pose, uint32_t seed)
{
	mrpt_gbaram::Trajectory t(1);
	t[0].t = 0;
	t[0].pose = pose;
	ScanSimOptions so;
	so.beams = 541;
	so.aperture = mrpt::DEG2RAD(270.0);
	so.maxRange = 12.0;
	so.rangeNoiseStd = 0.01;
	so.seed = seed;
	so.threads = 1;
	return simulateScans(world, t, so).at(0);
}

}  // namespace gbaram_test
