/* mrpt_gbaram — re-localization after a gap in the scans. See
 * GapRelocalizer.h. */
#include <mrpt/math/wrap2pi.h>
#include <mrpt_gbaram/localize/GapRelocalizer.h>

#include <algorithm>
#include <cmath>

namespace mrpt_gbaram
{
namespace
{
using mrpt::math::TPose2D;

/** More local centres than this: the whole-map search at once. */
constexpr std::size_t kMaxLocalCentres = 400;
/** A cell with a free probability above this is known free. */
constexpr float kFree = 0.65f;
/** Look-alikes this much further [m] from the motion prior's prediction
 * than the best hypothesis do not block its fix (nearFix()). */
constexpr double kPriorMargin = 2.0;

bool knownFree(const mrpt::maps::COccupancyGridMap2D& g, double x, double y)
{
	if (x < g.getXMin() || x >= g.getXMax() || y < g.getYMin() || y >= g.getYMax()) return false;
	return g.getPos(static_cast<float>(x), static_cast<float>(y)) > kFree;
}

/** Centres on a lattice of 3 x coarse_offset around `last` within
 * `radius`, kept where one of the coarse offsets GlobalLocalizer tries
 * around them is known free: together they cover the disc every
 * coarse_offset. `last` itself comes first. */
std::vector<TPose2D> latticeCentres(
	const mrpt::maps::COccupancyGridMap2D& g, const TPose2D& last, double radius,
	const TLocalizationOptions& o)
{
	std::vector<TPose2D> out{last};
	const double d = o.coarse_offset, step = std::max(3 * d, o.seed_spacing);
	const int n = static_cast<int>(std::ceil(radius / step));
	for (int i = -n; i <= n; i++)
		for (int j = -n; j <= n; j++)
		{
			const double x = last.x + i * step, y = last.y + j * step;
			if ((i == 0 && j == 0) || std::hypot(x - last.x, y - last.y) > radius + d) continue;
			bool free = false;
			for (int a = -1; a <= 1 && !free; a++)
				for (int b = -1; b <= 1 && !free; b++) free = knownFree(g, x + a * d, y + b * d);
			if (free) out.push_back({x, y, last.phi});
		}
	return out;
}
/** Distance [m] plus heading difference [rad] x 1 m: how far a pose is
 * from where the robot would be had it kept its speed over the gap. */
double offPrediction(const TPose2D& p, const TPose2D& q)
{
	return std::hypot(p.x - q.x, p.y - q.y) + std::abs(mrpt::math::wrapToPi(p.phi - q.phi));
}
}  // namespace

std::optional<TPose2D> GapRelocalizer::nearFix() const
{
	// The hypotheses the local search would confirm, but for rivals.
	const auto& o = local_.options();
	const LocalizationHypothesis* best = nullptr;
	for (const auto& h : local_.hypotheses())
		if (h.streak >= o.fix_scans && h.meanContradiction() <= o.max_contradiction &&
			(!best || h.meanScore() > best->meanScore()))
			best = &h;
	if (!best) return std::nullopt;
	// A rival as good and as little contradicted blocks the fix unless it
	// is much further from the robot's own motion continued over the gap
	// (a robot that turned back and drove off as fast, versus one that
	// kept going): the prior decides only between look-alikes.
	const double ruledOut = o.rival_contradiction_ratio * best->meanContradiction() +
		o.rival_contradiction_gap;
	const double off = offPrediction(best->pose, predicted_);
	for (const auto& h : local_.hypotheses())
	{
		const bool far = std::hypot(h.pose.x - best->pose.x, h.pose.y - best->pose.y) >
				o.distinct_distance ||
			std::abs(mrpt::math::wrapToPi(h.pose.phi - best->pose.phi)) > o.distinct_angle;
		if (&h != best && far && h.meanScore() > best->meanScore() - o.ambiguity_margin &&
			h.meanContradiction() <= ruledOut &&
			offPrediction(h.pose, predicted_) < off + kPriorMargin)
			return std::nullopt;
	}
	return best->pose;
}

void GapRelocalizer::setOptions(const TLocalizationOptions& o, unsigned localScans)
{
	TLocalizationOptions near = o;
	near.fix_distance = 0;
	near.fix_turn = 0;
	// The robot is often at the map's frontier after a gap (it was mapping
	// new ground): the true pose then scores less than look-alikes inside
	// the map, whose beams meet only mapped walls but more of them
	// contradict the map. A rival blocks the fix only when the map
	// contradicts it about as little as the fix; more hypotheses, searched
	// more often, for the true one to be among them early.
	near.rival_contradiction_ratio = std::min(o.rival_contradiction_ratio, 1.5);
	near.rival_contradiction_gap = std::min(o.rival_contradiction_gap, 0.05);
	near.hypotheses = 2 * o.hypotheses;
	near.search_interval = std::max(1u, o.search_interval / 2);
	near.whole_map_poses = 0;  // near the last pose only
	global_.setOptions(o);
	local_.setOptions(near);
	local_scans_ = localScans;
	phase_ = Phase::Idle;
}

void GapRelocalizer::stop()
{
	phase_ = Phase::Idle;
	local_.reset();
	global_.reset();
}

void GapRelocalizer::clear()
{
	stop();
	local_centres_.clear();
	stats_ = GapRelocalizationStats();
}

void GapRelocalizer::start(
	const GridMapper& map, const TPose2D& last, const TPose2D& predicted, double radius, double t,
	double gap, const Trajectory& traj, const std::vector<long>& scanPlaces,
	const TopologicalMap& topo)
{
	predicted_ = predicted;
	stats_.gaps++;
	stats_.gap_s.push_back(gap);
	t_start_ = t;
	scans_ = 0;
	global_.setSearchCentres(traj, scanPlaces, topo);
	local_centres_ = latticeCentres(map.grid(), last, radius, local_.options());
	phase_ = Phase::Global;
	if (local_centres_.size() > kMaxLocalCentres || local_scans_ == 0) return;
	Trajectory centres;
	for (const auto& c : local_centres_) centres.push_back({t, c});
	// No places: every centre is searched (GlobalLocalizer::candidateCentres).
	local_.setSearchCentres(centres, {}, TopologicalMap());
	phase_ = Phase::Local;
}

LocalizationStep GapRelocalizer::step(
	const GridMapper& map, const ScanMatcher& matcher, const PlaceLayer& places,
	const mrpt::obs::CObservation2DRangeScan& scan, const ScanBeams& beams, double t,
	std::mt19937_64& rng)
{
	if (phase_ == Phase::Idle) return {};
	const bool near = phase_ == Phase::Local;
	// The motion since the gap is the scans' own (no odometry: the prior is
	// what the gap made untrustworthy).
	auto& loc = near ? local_ : global_;
	LocalizationStep s = loc.step(map, matcher, places, scan, beams, t, std::nullopt, rng);
	if (near && !s.fix) s.fix = nearFix();
	scans_++;
	if (s.fix)
	{
		(near ? stats_.local_fixes : stats_.global_fixes)++;
		stats_.time_to_fix_s.push_back(t - t_start_);
		phase_ = Phase::Idle;
		return s;
	}
	stats_.unposed_scans++;
	if (near && scans_ >= local_scans_)
	{
		phase_ = Phase::Global;
		scans_ = 0;
		global_.reset();
	}
	return s;
}

}  // namespace mrpt_gbaram
