/* mrpt_gbaram — the loop-closure front end (LoopCloser.h). */
#include <mrpt/core/format.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt_gbaram/metric/LoopCloser.h>

#include "LoopVerification.h"

#include <cmath>
#include <utility>

namespace mrpt_gbaram
{
void LoopCloser::setOptions(
	const TLoopClosureOptions& o, const TGridOptions& grid, const TSSGAOptions& ga,
	const TMatcherOptions& m)
{
	opts_ = o;
	grid_ = grid;
	// The loop search is the front end's SSGA, wider and with a larger
	// budget: the drift to undo can be a metre or more.
	TSSGAOptions wide = ga;
	wide.population = std::max(ga.population, 150u);
	wide.max_offspring = std::max(ga.max_offspring, 3000u);
	wide.stall_generations = std::max(ga.stall_generations, 40u);
	wide.init_sigma_xy = o.search_sigma_xy;
	wide.init_sigma_phi = o.search_sigma_phi;
	TMatcherOptions mm = m;
	mm.recovery_score = 0;
	mm.prior_weight_xy = mm.prior_weight_phi = 0;
	mm.odometry_prior_weight_xy = mm.odometry_prior_weight_phi = 0;
	mm.refine = true;
	matcher_.setOptions(wide, mm);
	clear();
}

void LoopCloser::clear()
{
	pending_.reset();
	last_closure_ = 0;
}

namespace
{
/** The scan endpoints of keyframes j0..j1 in the world frame. */
void submapPoints(
	const std::vector<Keyframe>& kfs, std::size_t j0, std::size_t j1, std::vector<float>& xs,
	std::vector<float>& ys)
{
	for (std::size_t i = j0; i <= j1; i++)
	{
		const auto& p = kfs[i].pose;
		const double c = std::cos(p.phi), s = std::sin(p.phi);
		for (std::size_t b = 0; b < kfs[i].beams.size(); b++)
		{
			xs.push_back(static_cast<float>(p.x + c * kfs[i].beams.x[b] - s * kfs[i].beams.y[b]));
			ys.push_back(static_cast<float>(p.y + s * kfs[i].beams.x[b] + c * kfs[i].beams.y[b]));
		}
	}
}
}  // namespace

LoopCloser::Result LoopCloser::search(const std::vector<Keyframe>& kfs, std::mt19937_64& rng)
{
	Result r;
	const std::size_t k = kfs.size() - 1;
	if (!opts_.enabled || k < opts_.min_keyframe_gap || kfs[k].beams.empty()) return r;

	const auto found = nearestOldKeyframe(kfs, k);
	if (!found) return r;
	r.candidate = *found;

	// Submap: the candidate and its neighbours, endpoints in the world frame.
	const std::size_t j = r.candidate, w = opts_.submap_keyframes;
	const std::size_t j0 = j >= w ? j - w : 0;
	const std::size_t j1 = std::min(j + w, k - opts_.min_keyframe_gap / 2);
	j0_ = j0;
	j1_ = j1;
	std::vector<float> xs, ys;
	submapPoints(kfs, j0, j1, xs, ys);
	if (xs.empty()) return r;
	const GridMapper submap = makePointsReference(xs.data(), ys.data(), xs.size(), grid_);
	const MatchResult m = matcher_.match(submap, kfs[k].beams, kfs[k].pose, rng);
	r.tried = true;
	r.score = m.score;
	if (!acceptMatch(kfs, k, j, submap, m, r)) return r;

	// Temporal consistency: the correction (matched (-) estimated) must be
	// confirmed by the next keyframe before either becomes an edge.
	const Pending now{k, j, m.pose, kfs[k].pose};
	if (!confirms(now))
	{
		pending_ = now;
		r.pending = true;
		r.reason = "waits for confirmation by the next keyframe";
		return r;
	}
	// Loop edges: where each keyframe sits relative to its old one.
	// The previous keyframe's edge is already in the graph when it closed a
	// loop itself (consecutive closures): it is not added twice.
	using mrpt::poses::CPose2D;
	if (!pending_->added)
		r.edges.push_back(
			{pending_->j, pending_->k,
			 (CPose2D(pending_->matched) - CPose2D(kfs[pending_->j].pose)).asTPose()});
	r.edges.push_back({j, k, (CPose2D(m.pose) - CPose2D(kfs[j].pose)).asTPose()});
	pending_ = now;
	pending_->added = true;
	last_closure_ = k;
	r.closed = true;
	return r;
}

double LoopCloser::searchRadius(const std::vector<Keyframe>& kfs, std::size_t k) const
{
	if (opts_.search_radius_growth <= 0) return opts_.search_radius;
	double path = 0;
	for (std::size_t i = last_closure_ + 1; i <= k && i < kfs.size(); i++)
		path += std::hypot(kfs[i].pose.x - kfs[i - 1].pose.x, kfs[i].pose.y - kfs[i - 1].pose.y);
	return std::min(
		opts_.max_search_radius, opts_.search_radius + opts_.search_radius_growth * path);
}

std::optional<std::size_t> LoopCloser::nearestOldKeyframe(
	const std::vector<Keyframe>& kfs, std::size_t k) const
{
	// The nearest old keyframe within the search radius.
	const auto& cur = kfs[k].pose;
	double bestD = searchRadius(kfs, k);
	std::optional<std::size_t> best;
	for (std::size_t j = 0; j + opts_.min_keyframe_gap <= k; j++)
	{
		const double d = std::hypot(kfs[j].pose.x - cur.x, kfs[j].pose.y - cur.y);
		if (d < bestD)
		{
			bestD = d;
			best = j;
		}
	}
	return best;
}

bool LoopCloser::acceptMatch(
	const std::vector<Keyframe>& kfs, std::size_t k, std::size_t j, const GridMapper& submap,
	const MatchResult& m, Result& r) const
{
	const auto& cur = kfs[k].pose;
	const double corr = std::hypot(m.pose.x - cur.x, m.pose.y - cur.y);
	auto reject = [&r](const std::string& why) {
		r.reason = why;
		return false;
	};
	if (m.score < opts_.min_score) return reject(mrpt::format("score %.3f < min_score", m.score));
	const double radius = searchRadius(kfs, k);
	if (corr > radius)
		return reject(mrpt::format("correction %.2f m > search radius %.2f m", corr, radius));
	r.conditioning = ScanMatcher::translationConditioning(submap.field(), kfs[k].beams, m.pose);
	if (r.conditioning < opts_.min_conditioning)
		return reject(mrpt::format(
			"conditioning %.3f < min_conditioning (a slide along a corridor?)", r.conditioning));
	if (opts_.max_drift_ratio > 0)
	{
		double path = 0;
		for (std::size_t i = j + 1; i <= k; i++)
			path += std::hypot(
				kfs[i].pose.x - kfs[i - 1].pose.x, kfs[i].pose.y - kfs[i - 1].pose.y);
		if (corr > 0.1 + opts_.max_drift_ratio * path)
			return reject(mrpt::format("correction %.2f m > max_drift_ratio allows", corr));
	}
	return verifyCovered(kfs, k, submap, m, r);
}

bool LoopCloser::verifyCovered(
	const std::vector<Keyframe>& kfs, std::size_t k, const GridMapper& submap, const MatchResult& m,
	Result& r) const
{
	auto reject = [&r](const std::string& why) {
		r.reason = why;
		return false;
	};
	const bool gain = opts_.min_score_gain > -1, slide = opts_.max_slide_ratio < 1;
	if (!gain && !slide && opts_.min_coverage <= 0) return true;
	const auto& beams = kfs[k].beams;
	const detail::SubmapCoverage cov(kfs, j0_, j1_, submap.field().resolution());
	const auto at = detail::coveredScore(submap.field(), cov, beams, m.pose);
	const double n = static_cast<double>(beams.size());
	if (static_cast<double>(at.covered) < opts_.min_coverage * n)
		return reject(mrpt::format(
			"%zu of %zu beams in the submap < min_coverage", at.covered, beams.size()));
	const auto& cur = kfs[k].pose;
	const double corr = std::hypot(m.pose.x - cur.x, m.pose.y - cur.y);
	if (gain && corr > 0.1)
	{
		const auto here = detail::coveredScore(submap.field(), cov, beams, cur);
		if (at.mean - here.mean < opts_.min_score_gain)
			return reject(mrpt::format(
				"correction %.2f m scores %.3f vs %.3f unmoved (covered beams): < min_score_gain",
				corr, at.mean, here.mean));
	}
	if (!slide) return true;
	const auto ax = detail::translationAxes(submap.field(), cov, beams, m.pose);
	// The principal axes and their diagonals: the information at a wrong
	// match need not point along the corridor.
	const double r2 = std::sqrt(0.5);
	const std::pair<double, double> dirs[] = {
		{ax.flat_x, ax.flat_y},
		{ax.firm_x, ax.firm_y},
		{r2 * (ax.flat_x + ax.firm_x), r2 * (ax.flat_y + ax.firm_y)},
		{r2 * (ax.flat_x - ax.firm_x), r2 * (ax.flat_y - ax.firm_y)}};
	for (const auto& [ux, uy] : dirs)
	{
		const double reach = std::min(opts_.max_slide, cov.extent(ux, uy));
		const double best = detail::bestSlidScore(
			submap.field(), cov, beams, m.pose, ux, uy, 0.5, reach, at.covered / 2);
		if (best >= opts_.max_slide_ratio * at.mean)
			return reject(mrpt::format(
				"slid along (%.2f, %.2f) it scores %.3f vs %.3f: >= max_slide_ratio (a corridor "
				"slide?)",
				ux, uy, best, at.mean));
	}
	return true;
}

bool LoopCloser::confirms(const Pending& now) const
{
	// The pending match of the previous keyframe, with the same correction
	// (matched (-) estimated) within confirm_xy / confirm_phi.
	using mrpt::poses::CPose2D;
	if (!(pending_ && pending_->k + 1 == now.k)) return false;
	const CPose2D corr = CPose2D(now.matched) + (-CPose2D(now.estimated));
	const CPose2D prev = CPose2D(pending_->matched) + (-CPose2D(pending_->estimated));
	const CPose2D d = corr - prev;
	return std::hypot(d.x(), d.y()) < opts_.confirm_xy && std::abs(d.phi()) < opts_.confirm_phi;
}

}  // namespace mrpt_gbaram
