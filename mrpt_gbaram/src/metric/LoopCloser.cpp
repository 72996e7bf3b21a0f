#include <mrpt/config/CConfigFileBase.h>
#include "OptionRead.h"
#include <mrpt/graphslam/levmarq.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPosePDFGaussianInf.h>
#include <mrpt_gbaram/metric/LoopCloser.h>

#include <cmath>
#include <stdexcept>

namespace mrpt_gbaram
{
void TLoopClosureOptions::loadFromConfigFile(
	const mrpt::config::CConfigFileBase& c, const std::string& s)
{
	enabled = c.read_bool(s, "enabled", enabled);
	min_keyframe_gap = options::readWhole(c, s, "min_keyframe_gap", min_keyframe_gap);
	search_radius = options::readNumber(c, s, "search_radius", search_radius);
	submap_keyframes = options::readWhole(c, s, "submap_keyframes", submap_keyframes);
	min_score = options::readNumber(c, s, "min_score", min_score);
	min_conditioning = options::readNumber(c, s, "min_conditioning", min_conditioning);
	max_drift_ratio = options::readNumber(c, s, "max_drift_ratio", max_drift_ratio);
	confirm_xy = options::readNumber(c, s, "confirm_xy", confirm_xy);
	confirm_phi = mrpt::DEG2RAD(
		options::readNumber(c, s, "confirm_phi_deg", mrpt::RAD2DEG(confirm_phi)));
	search_sigma_xy = options::readNumber(c, s, "search_sigma_xy", search_sigma_xy);
	search_sigma_phi = mrpt::DEG2RAD(
		options::readNumber(c, s, "search_sigma_phi_deg", mrpt::RAD2DEG(search_sigma_phi)));
	odom_sigma_xy = options::readNumber(c, s, "odom_sigma_xy", odom_sigma_xy);
	odom_sigma_phi = mrpt::DEG2RAD(
		options::readNumber(c, s, "odom_sigma_phi_deg", mrpt::RAD2DEG(odom_sigma_phi)));
	loop_sigma_xy = options::readNumber(c, s, "loop_sigma_xy", loop_sigma_xy);
	loop_sigma_phi = mrpt::DEG2RAD(
		options::readNumber(c, s, "loop_sigma_phi_deg", mrpt::RAD2DEG(loop_sigma_phi)));
	rebuild_min_correction = options::readNumber(
		c, s, "rebuild_min_correction", rebuild_min_correction);
	rebuild_field_min_value = options::readNumber(
		c, s, "rebuild_field_min_value", rebuild_field_min_value);
	validate();
}

void TLoopClosureOptions::saveToConfigFile(
	mrpt::config::CConfigFileBase& c, const std::string& s) const
{
	const int np = mrpt::config::MRPT_SAVE_NAME_PADDING();
	const int vp = mrpt::config::MRPT_SAVE_VALUE_PADDING();
	c.write(s, "enabled", enabled, np, vp, "Pose graph with loop closures (false: front end only)");
	c.write(
		s, "min_keyframe_gap", min_keyframe_gap, np, vp,
		"Loop candidates are at least this many keyframes old");
	c.write(
		s, "search_radius", search_radius, np, vp,
		"... and within this distance of the current estimate [m]");
	c.write(
		s, "submap_keyframes", submap_keyframes, np, vp,
		"Keyframes on each side of a candidate in its submap");
	c.write(
		s, "min_score", min_score, np, vp,
		"Accept a loop match at this fitness/beams on the submap [0,1]");
	c.write(
		s, "min_conditioning", min_conditioning, np, vp,
		"... constrained in both directions (eigenvalue ratio) [0,1]");
	c.write(
		s, "max_drift_ratio", max_drift_ratio, np, vp,
		"... correcting at most 0.1 m + this x the path since the old keyframe (0: no limit)");
	c.write(
		s, "confirm_xy", confirm_xy, np, vp, "... confirmed by the next keyframe within this [m]");
	c.write(s, "confirm_phi_deg", mrpt::RAD2DEG(confirm_phi), np, vp, "... and this [deg]");
	c.write(
		s, "search_sigma_xy", search_sigma_xy, np, vp,
		"Loop search: initial population spread [m]");
	c.write(
		s, "search_sigma_phi_deg", mrpt::RAD2DEG(search_sigma_phi), np, vp,
		"Loop search: initial population spread [deg]");
	c.write(
		s, "odom_sigma_xy", odom_sigma_xy, np, vp,
		"Std of a consecutive-keyframe edge, translation [m]");
	c.write(
		s, "odom_sigma_phi_deg", mrpt::RAD2DEG(odom_sigma_phi), np, vp,
		"Std of a consecutive-keyframe edge, rotation [deg]");
	c.write(s, "loop_sigma_xy", loop_sigma_xy, np, vp, "Std of a loop edge, translation [m]");
	c.write(
		s, "loop_sigma_phi_deg", mrpt::RAD2DEG(loop_sigma_phi), np, vp,
		"Std of a loop edge, rotation [deg]");
	c.write(
		s, "rebuild_min_correction", rebuild_min_correction, np, vp,
		"Re-build the grid when a keyframe moved this far [m]");
	c.write(
		s, "rebuild_field_min_value", rebuild_field_min_value, np, vp,
		"Re-built grid: paper value at which a cell stamps the field (0,1]");
}

void TLoopClosureOptions::validate() const
{
	using options::requireIn;
	const std::string S = "LOOP_CLOSURE";
	const double deg = M_PI / 180;
	auto positive = [&](const char* key, double v, double hi, const char* unit, double sc = 1) {
		options::requirePositive(S, key, v, hi, unit, sc);
	};
	requireIn(S, "min_keyframe_gap", min_keyframe_gap, 2, 1e6);
	positive("search_radius", search_radius, 1000, "m");
	requireIn(S, "submap_keyframes", submap_keyframes, 0, 1000);
	if (!(min_score > 0 && min_score <= 1))
		throw std::invalid_argument("[LOOP_CLOSURE] min_score: must be in (0, 1]");
	requireIn(S, "min_conditioning", min_conditioning, 0, 1);
	requireIn(S, "max_drift_ratio", max_drift_ratio, 0, 1000);
	positive("confirm_xy", confirm_xy, 1000, "m");
	positive("confirm_phi_deg", confirm_phi, M_PI, "deg", deg);
	requireIn(S, "search_sigma_xy", search_sigma_xy, 0, 1000, "m");
	requireIn(S, "search_sigma_phi_deg", search_sigma_phi, 0, M_PI, "deg", deg);
	positive("odom_sigma_xy", odom_sigma_xy, 1000, "m");
	positive("odom_sigma_phi_deg", odom_sigma_phi, M_PI, "deg", deg);
	positive("loop_sigma_xy", loop_sigma_xy, 1000, "m");
	positive("loop_sigma_phi_deg", loop_sigma_phi, M_PI, "deg", deg);
	requireIn(S, "rebuild_min_correction", rebuild_min_correction, 0, 1000, "m");
	if (!(rebuild_field_min_value > 0 && rebuild_field_min_value <= 1))
		throw std::invalid_argument("[LOOP_CLOSURE] rebuild_field_min_value: must be in (0, 1]");
}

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
	graph_.clear();
	graph_.root = 0;
	closures_ = 0;
	pending_.reset();
}

mrpt::poses::CPosePDFGaussianInf LoopCloser::edge(
	const mrpt::math::TPose2D& from, const mrpt::math::TPose2D& to, double sxy, double sphi) const
{
	mrpt::poses::CPosePDFGaussianInf e;
	e.mean = mrpt::poses::CPose2D(to) - mrpt::poses::CPose2D(from);
	e.cov_inv.setZero();
	e.cov_inv(0, 0) = e.cov_inv(1, 1) = 1.0 / (sxy * sxy);
	e.cov_inv(2, 2) = 1.0 / (sphi * sphi);
	return e;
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

LoopCloser::Result LoopCloser::addKeyframe(
	std::vector<Keyframe>& kfs, std::mt19937_64& rng, bool search)
{
	Result r;
	const std::size_t k = kfs.size() - 1;
	graph_.nodes[k] = mrpt::poses::CPose2D(kfs[k].pose);
	if (k > 0)
		graph_.insertEdge(
			k - 1, k,
			edge(kfs[k - 1].pose, kfs[k].pose, opts_.odom_sigma_xy, opts_.odom_sigma_phi));
	if (!search || !opts_.enabled || k < opts_.min_keyframe_gap || kfs[k].beams.empty()) return r;

	const auto found = nearestOldKeyframe(kfs, k);
	if (!found) return r;
	r.candidate = *found;

	// Submap: the candidate and its neighbours, endpoints in the world frame.
	const std::size_t j = r.candidate, w = opts_.submap_keyframes;
	const std::size_t j0 = j >= w ? j - w : 0;
	const std::size_t j1 = std::min(j + w, k - opts_.min_keyframe_gap / 2);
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
		return r;
	}
	// Loop edges: where each keyframe sits relative to its old one.
	graph_.insertEdge(
		pending_->j, pending_->k,
		edge(kfs[pending_->j].pose, pending_->matched, opts_.loop_sigma_xy, opts_.loop_sigma_phi));
	graph_.insertEdge(j, k, edge(kfs[j].pose, m.pose, opts_.loop_sigma_xy, opts_.loop_sigma_phi));
	pending_ = now;
	closures_++;
	r.closed = true;
	r.max_correction = optimize(kfs);
	return r;
}

std::optional<std::size_t> LoopCloser::nearestOldKeyframe(
	const std::vector<Keyframe>& kfs, std::size_t k) const
{
	// The nearest old keyframe within the search radius.
	const auto& cur = kfs[k].pose;
	double bestD = opts_.search_radius;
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
	if (m.score < opts_.min_score) return false;
	if (std::hypot(m.pose.x - cur.x, m.pose.y - cur.y) > opts_.search_radius) return false;
	r.conditioning = ScanMatcher::translationConditioning(submap.field(), kfs[k].beams, m.pose);
	if (r.conditioning < opts_.min_conditioning) return false;
	if (opts_.max_drift_ratio > 0)
	{
		double path = 0;
		for (std::size_t i = j + 1; i <= k; i++)
			path += std::hypot(
				kfs[i].pose.x - kfs[i - 1].pose.x, kfs[i].pose.y - kfs[i - 1].pose.y);
		if (std::hypot(m.pose.x - cur.x, m.pose.y - cur.y) > 0.1 + opts_.max_drift_ratio * path)
			return false;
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

double LoopCloser::optimize(std::vector<Keyframe>& kfs)
{
	mrpt::graphslam::TResultInfoSpaLevMarq info;
	mrpt::containers::yaml params = mrpt::containers::yaml::Map();
	params["max_iterations"] = 50;
	mrpt::graphslam::optimize_graph_spa_levmarq(graph_, info, nullptr, params);
	double max_correction = 0;
	for (std::size_t i = 0; i < kfs.size(); i++)
	{
		const auto p = graph_.nodes.at(i).asTPose();
		max_correction = std::max(
			max_correction, std::hypot(p.x - kfs[i].pose.x, p.y - kfs[i].pose.y));
		kfs[i].pose = p;
	}
	return max_correction;
}

}  // namespace mrpt_gbaram
