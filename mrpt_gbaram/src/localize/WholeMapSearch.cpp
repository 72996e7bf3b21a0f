/* mrpt_gbaram — the whole map searched by branch and bound. See
 * WholeMapSearch.h. */
#include <mrpt/math/wrap2pi.h>
#include <mrpt_gbaram/localize/WholeMapSearch.h>
#include "metric/MatchField.h"

#include <algorithm>
#include <cmath>

namespace mrpt_gbaram
{
namespace
{
/** A cell whose free probability (MRPT's getCell()) is above this has been
 * seen free. */
constexpr float kFreeAbove = 0.55f;
/** The root windows span at least this [m] (and at most 2^kMaxLevels cells). */
constexpr double kRootSpan = 2.5;
constexpr int kMaxLevels = 7;
}  // namespace

/** The beams' endpoint cells at one heading, for a robot at translation
 * (0, 0) (the map's cell (0, 0)). */
struct WholeMapSearch::Rotated
{
	double phi;
	std::vector<int> cx, cy;
	std::vector<long> idx;	//!< cx + cy * w_: offsets in a level's array
	int min_x = 0, max_x = 0, min_y = 0, max_y = 0;	 //!< bounds of cx, cy
};

struct WholeMapSearch::Node
{
	int rot, l, tx, ty, bound;
};

namespace
{
/** Below this score a node cannot matter: the k-th best so far, or
 * below_best under the best, or min_score. */
double cutOf(const std::vector<WholeMapCandidate>& best, const WholeMapQuery& q)
{
	double cut = q.min_score;
	if (!best.empty()) cut = std::max(cut, best.front().score - q.below_best);
	if (best.size() >= q.best) cut = std::max(cut, best.back().score);
	return cut;
}
}  // namespace

void WholeMapSearch::prepare(const GridMapper& map)
{
	const MatchField& f = map.field();
	if (built_from_ == &f && sx_ == f.sizeX() && sy_ == f.sizeY() && x0_ == f.xMin() &&
		y0_ == f.yMin() && built_stamps_ == f.stampedCount() &&
		built_erased_ == map.fieldErased() && built_inserted_ == map.insertedScans())
		return;
	built_from_ = &f;
	built_stamps_ = f.stampedCount();
	built_erased_ = map.fieldErased();
	built_inserted_ = map.insertedScans();
	sx_ = f.sizeX(), sy_ = f.sizeY(), x0_ = f.xMin(), y0_ = f.yMin(), res_ = f.resolution();
	levels_ = 1;
	while (levels_ < kMaxLevels && (1 << (levels_ - 1)) * res_ < kRootSpan) levels_++;
	// A window of the top level may start up to 2^top - 1 cells left of or
	// below the map and still reach into it.
	pad_ = (1 << (levels_ - 1)) - 1;
	w_ = sx_ + pad_, h_ = sy_ + pad_;
	value_.assign(
		static_cast<std::size_t>(levels_),
		std::vector<uint8_t>(static_cast<std::size_t>(w_) * h_, 0));
	free_.assign(
		static_cast<std::size_t>(levels_),
		std::vector<uint8_t>(static_cast<std::size_t>(w_) * h_, 0));
	const auto& grid = map.grid();
	const bool sameGeometry = grid.getSizeX() == static_cast<unsigned>(sx_) &&
		grid.getSizeY() == static_cast<unsigned>(sy_);
	for (int y = 0; y < sy_; y++)
		for (int x = 0; x < sx_; x++)
		{
			const std::size_t i = static_cast<std::size_t>(x + pad_ + (y + pad_) * w_);
			// Rounded up: the bound stays a bound.
			value_[0][i] = static_cast<uint8_t>(
				std::min(255.0f, std::ceil(std::max(0.0f, f.at(x, y)) * 255.0f)));
			free_[0][i] = sameGeometry && grid.getCell(x, y) > kFreeAbove;
		}
	// Level l from level l - 1: the max (any) of four windows of half size.
	for (int l = 1; l < levels_; l++)
	{
		const int s = 1 << (l - 1);
		const auto& pv = value_[static_cast<std::size_t>(l - 1)];
		const auto& pf = free_[static_cast<std::size_t>(l - 1)];
		auto& v = value_[static_cast<std::size_t>(l)];
		auto& fr = free_[static_cast<std::size_t>(l)];
		for (int y = 0; y < h_; y++)
			for (int x = 0; x < w_; x++)
			{
				const std::size_t i = static_cast<std::size_t>(x + y * w_);
				const bool rx = x + s < w_, ry = y + s < h_;
				uint8_t m = pv[i], a = pf[i];
				if (rx) m = std::max(m, pv[i + s]), a |= pf[i + s];
				if (ry) m = std::max(m, pv[i + s * w_]), a |= pf[i + s * w_];
				if (rx && ry) m = std::max(m, pv[i + s + s * w_]), a |= pf[i + s + s * w_];
				v[i] = m;
				fr[i] = a;
			}
	}
}

int WholeMapSearch::nodeBound(const Rotated& r, int l, int tx, int ty) const
{
	visited_++;
	int sum = 0;
	if (tx + r.min_x >= -pad_ && tx + r.max_x < sx_ && ty + r.min_y >= -pad_ && ty + r.max_y < sy_)
	{
		// Every endpoint on the level's array: no bounds checks.
		const uint8_t* p = value_[static_cast<std::size_t>(l)].data() + (tx + pad_) +
			static_cast<long>(ty + pad_) * w_;
		for (const long i : r.idx) sum += p[i];
		return sum;
	}
	for (std::size_t i = 0; i < r.cx.size(); i++) sum += bound(l, r.cx[i] + tx, r.cy[i] + ty);
	return sum;
}

void WholeMapSearch::descend(
	const std::vector<Rotated>& rot, const Node& n, const WholeMapQuery& q, double invBeams,
	std::vector<WholeMapCandidate>& best) const
{
	if (n.bound * invBeams < cutOf(best, q)) return;
	if (n.l == 0)
	{
		const WholeMapCandidate c{
			{x0_ + (n.tx + 0.5) * res_, y0_ + (n.ty + 0.5) * res_, rot[n.rot].phi},
			n.bound * invBeams};
		// One pose per neighbourhood: the better one.
		auto near = [&](const WholeMapCandidate& b) {
			return std::hypot(b.pose.x - c.pose.x, b.pose.y - c.pose.y) <= q.distinct_distance &&
				std::abs(mrpt::math::wrapToPi(b.pose.phi - c.pose.phi)) <= q.distinct_angle;
		};
		if (std::any_of(best.begin(), best.end(), [&](const WholeMapCandidate& b) {
				return near(b) && b.score >= c.score;
			}))
			return;
		best.erase(std::remove_if(best.begin(), best.end(), near), best.end());
		best.insert(
			std::upper_bound(
				best.begin(), best.end(), c,
				[](const WholeMapCandidate& a, const WholeMapCandidate& b) {
			return a.score > b.score;
				}),
			c);
		if (best.size() > q.best) best.pop_back();
		return;
	}
	const int s = 1 << (n.l - 1);
	Node kids[4];
	int k = 0;
	for (int dy = 0; dy < 2; dy++)
		for (int dx = 0; dx < 2; dx++)
		{
			const int tx = n.tx + dx * s, ty = n.ty + dy * s;
			if (tx >= sx_ || ty >= sy_ || !anyFree(n.l - 1, tx, ty)) continue;
			kids[k++] = {n.rot, n.l - 1, tx, ty, nodeBound(rot[n.rot], n.l - 1, tx, ty)};
		}
	// Best bound first (an insertion sort: at most four).
	for (int i = 1; i < k; i++)
		for (int j = i; j > 0 && kids[j].bound > kids[j - 1].bound; j--)
			std::swap(kids[j], kids[j - 1]);
	for (int i = 0; i < k; i++) descend(rot, kids[i], q, invBeams, best);
}

std::vector<WholeMapCandidate> WholeMapSearch::search(
	const ScanBeams& beams, const WholeMapQuery& q) const
{
	visited_ = 0;
	std::vector<WholeMapCandidate> best;
	if (beams.empty() || levels_ == 0 || q.best == 0 || !(q.heading_step > 0)) return best;
	// Each heading's endpoint cells for the robot at the centre of cell
	// (0, 0): a translation by whole cells then adds to the cell indices
	// exactly.
	const int turns = std::max(1, static_cast<int>(std::lround(2 * M_PI / q.heading_step)));
	std::vector<Rotated> rot(static_cast<std::size_t>(turns));
	const double inv = 1.0 / res_;
	for (int h = 0; h < turns; h++)
	{
		Rotated& r = rot[static_cast<std::size_t>(h)];
		r.phi = mrpt::math::wrapToPi(h * 2 * M_PI / turns);
		const double c = std::cos(r.phi), s = std::sin(r.phi);
		r.cx.resize(beams.size());
		r.cy.resize(beams.size());
		for (std::size_t i = 0; i < beams.size(); i++)
		{
			const double wx = 0.5 * res_ + c * beams.x[i] - s * beams.y[i];
			const double wy = 0.5 * res_ + s * beams.x[i] + c * beams.y[i];
			r.cx[i] = static_cast<int>(std::floor(wx * inv));
			r.cy[i] = static_cast<int>(std::floor(wy * inv));
		}
		r.min_x = *std::min_element(r.cx.begin(), r.cx.end());
		r.max_x = *std::max_element(r.cx.begin(), r.cx.end());
		r.min_y = *std::min_element(r.cy.begin(), r.cy.end());
		r.max_y = *std::max_element(r.cy.begin(), r.cy.end());
		r.idx.resize(beams.size());
		for (std::size_t i = 0; i < beams.size(); i++)
			r.idx[i] = r.cx[i] + static_cast<long>(r.cy[i]) * w_;
	}
	const int top = levels_ - 1, span = 1 << top;
	std::vector<Node> roots;
	for (int h = 0; h < turns; h++)
		for (int ty = 0; ty < sy_; ty += span)
			for (int tx = 0; tx < sx_; tx += span)
				if (anyFree(top, tx, ty))
					roots.push_back({h, top, tx, ty, nodeBound(rot[h], top, tx, ty)});
	std::sort(
		roots.begin(), roots.end(), [](const Node& a, const Node& b) { return a.bound > b.bound; });
	const double invBeams = 1.0 / (255.0 * static_cast<double>(beams.size()));
	for (const auto& n : roots)
	{
		if (n.bound * invBeams < cutOf(best, q)) break;	 // sorted: no later root can do better
		descend(rot, n, q, invBeams, best);
	}
	return best;
}

}  // namespace mrpt_gbaram
