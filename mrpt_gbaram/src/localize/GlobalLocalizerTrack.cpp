/* mrpt_gbaram — global re-localization: following the hypotheses scan by
 * scan and deciding the fix. See GlobalLocalizer.h. */
#include <mrpt/math/wrap2pi.h>
#include <mrpt_gbaram/localize/GlobalLocalizer.h>
#include <mrpt_gbaram/localize/ScanAgreement.h>

#include <algorithm>
#include <cmath>

namespace mrpt_gbaram
{
namespace
{
using mrpt::math::TPose2D;
using mrpt::poses::CPose2D;

/** Velocities are measured over at least this long [s], capped [m/s]. */
constexpr double kMinDt = 0.05, kMaxDt = 1.0, kMaxSpeed = 3.0;

TPose2D predictOf(const LocalizationHypothesis& h, double t, const std::optional<CPose2D>& odometry)
{
	if (odometry && h.odometry) return (CPose2D(h.pose) + (*odometry - *h.odometry)).asTPose();
	if (!h.has_vel) return h.pose;
	const double dt = std::min(t - h.t, kMaxDt);
	return (CPose2D(h.pose) + CPose2D(h.vel[0] * dt, h.vel[1] * dt, h.vel[2] * dt)).asTPose();
}

void updateMotion(LocalizationHypothesis& h, const TPose2D& pose, double t)
{
	const double dt = t - h.t;
	if (dt >= kMinDt && dt <= kMaxDt)
	{
		const auto inc = (CPose2D(pose) - CPose2D(h.pose)).asTPose();
		h.travelled += std::hypot(inc.x, inc.y);
		h.turned += std::abs(inc.phi);
		const double s = std::hypot(inc.x, inc.y) / dt;
		const double k = s > kMaxSpeed ? kMaxSpeed / s : 1.0;
		h.vel[0] = k * inc.x / dt;
		h.vel[1] = k * inc.y / dt;
		h.vel[2] = inc.phi / dt;
		h.has_vel = true;
	}
	if (dt >= kMinDt || !h.has_vel) h.t = t;
	h.pose = pose;
}

}  // namespace

void GlobalLocalizer::track(
	const GridMapper& map, const ScanMatcher& matcher, const ScanBeams& beams, double t,
	const std::optional<CPose2D>& odometry, std::mt19937_64& rng)
{
	std::vector<LocalizationHypothesis> alive;
	for (auto& h : hyps_)
	{
		const TPose2D predicted = predictOf(h, t, odometry);
		const bool useOdo = odometry && h.odometry;
		const MatchResult m = matcher.match(map, beams, predicted, rng, {h.pose}, useOdo);
		// The match must agree with the motion since (odometry, or the
		// hypothesis's own velocity) and fit the map.
		const bool jumped = std::hypot(m.pose.x - predicted.x, m.pose.y - predicted.y) >
				opts_.max_jump ||
			std::abs(mrpt::math::wrapToPi(m.pose.phi - predicted.phi)) > opts_.max_jump_angle;
		if (jumped || m.score < opts_.drop_score) continue;
		updateMotion(h, m.pose, t);
		h.odometry = odometry;
		addScore(h, m.score, map, beams);
		if (h.contradictions.size() >= opts_.fix_scans &&
			h.meanContradiction() > opts_.drop_contradiction)
			continue;
		alive.push_back(std::move(h));
	}
	hyps_ = std::move(alive);
	prune();
}

double GlobalLocalizer::lead(const LocalizationHypothesis& best, bool all) const
{
	// Rivals: the other distinct hypotheses; unless `all`, not those the
	// map contradicts several times more than the best (they cannot be the
	// true one).
	const double ruledOut = opts_.rival_contradiction_ratio * best.meanContradiction() +
		opts_.rival_contradiction_gap;
	double lead = 1;
	for (const auto& h : hyps_)
		if (&h != &best && distinct(h.pose, best.pose) &&
			(all || h.meanContradiction() <= ruledOut))
			lead = std::min(lead, best.meanScore() - h.meanScore());
	return lead;
}

std::optional<TPose2D> GlobalLocalizer::checkFix() const
{
	// Confirmed (streak, travel, no contradiction) and ahead of every rival
	// not ruled out by ambiguity_margin; or, without the travel, ahead of
	// every other hypothesis by decisive_margin.
	// In a symmetric building two hypotheses stay alike: wait.
	for (const auto& h : hyps_)
	{
		if (!confirmed(h, false)) continue;
		// After a lost track, far from where it was lost (further than the
		// robot can have gone): a look-alike is likelier, so far ahead only.
		const bool reachable = !lost_pose_ || opts_.refix_radius <= 0 ||
			std::hypot(h.pose.x - lost_pose_->x, h.pose.y - lost_pose_->y) <=
				opts_.refix_radius + opts_.refix_speed * std::max(0.0, h.t - lost_t_);
		const double margin = reachable ? opts_.ambiguity_margin
										: std::max(opts_.ambiguity_margin, opts_.decisive_margin);
		if (confirmed(h, true) && lead(h, false) >= margin) return h.pose;
		// A cold start on a robot standing still never travels: far ahead
		// will do. After a lost track (the map held a look-alike) the
		// travel is needed.
		if (!after_lost_ && opts_.decisive_margin > 0 && lead(h, true) >= opts_.decisive_margin)
			return h.pose;
	}
	return std::nullopt;
}

LocalizationStep GlobalLocalizer::step(
	const GridMapper& map, const ScanMatcher& matcher, const PlaceLayer& places,
	const mrpt::obs::CObservation2DRangeScan& scan, const ScanBeams& beams, double t,
	const std::optional<CPose2D>& odometry, std::mt19937_64& rng)
{
	LocalizationStep out;
	if (!hyps_.empty()) track(map, matcher, beams, t, odometry, rng);
	since_search_++;
	const bool inRound = round_next_ < round_.size();
	const bool due = !inRound &&
		(!searched_once_ || since_search_ >= opts_.search_interval ||
		 (hyps_.empty() && since_search_ >= 3));
	if (due)
	{
		startRound(places, scan);
		searchWholeMap(map, matcher, beams, t, odometry, rng);
		out.searched = true;
	}
	if (due || inRound) searchSlice(map, matcher, beams, t, odometry, rng);
	// No fix while a round is still adding hypotheses: a rival may be in
	// the part not searched yet.
	if (round_next_ >= round_.size()) out.fix = checkFix();
	out.hypotheses = hyps_.size();
	if (out.fix) reset();
	return out;
}

}  // namespace mrpt_gbaram
