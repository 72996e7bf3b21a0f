/* mrpt_gbaram — the keyframe graph (KeyframeGraph.h). */
#include <mrpt/graphs/CNetworkOfPoses.h>
#include <mrpt/graphslam/levmarq.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPosePDFGaussianInf.h>
#include <mrpt_gbaram/metric/KeyframeGraph.h>

#include "RobustPoseGraph.h"

#include <algorithm>
#include <cmath>

namespace mrpt_gbaram
{
void KeyframeGraph::setOptions(
	const TLoopClosureOptions& o, const TGridOptions& grid, const TSSGAOptions& ga,
	const TMatcherOptions& m)
{
	opts_ = o;
	closer_.setOptions(o, grid, ga, m);
	clear();
}

void KeyframeGraph::clear()
{
	kfs_.clear();
	edges_.clear();
	closures_ = 0;
	attempts_.clear();
	loop_edge_attempt_.clear();
	stats_ = {};
	closer_.clear();
}

KeyframeGraph::Correction KeyframeGraph::addKeyframe(Keyframe kf, std::mt19937_64& rng, bool search)
{
	using mrpt::poses::CPose2D;
	Correction c;
	kfs_.push_back(std::move(kf));
	const std::size_t k = kfs_.size() - 1;
	if (k > 0)
	{
		GraphEdge e;
		e.from = k - 1;
		e.to = k;
		e.rel = (CPose2D(kfs_[k].pose) - CPose2D(kfs_[k - 1].pose)).asTPose();
		e.sigma_xy = opts_.odom_sigma_xy;
		e.sigma_phi = opts_.odom_sigma_phi;
		edges_.push_back(e);
	}
	if (!search) return c;
	c.loop = closer_.search(kfs_, rng);
	if (c.loop.tried) recordAttempt(k, c.loop);
	if (!c.loop.closed) return c;
	for (const auto& l : c.loop.edges)
	{
		GraphEdge e;
		e.from = l.from;
		e.to = l.to;
		e.rel = l.rel;
		e.sigma_xy = opts_.loop_sigma_xy;
		e.sigma_phi = opts_.loop_sigma_phi;
		e.loop = true;
		loop_edge_attempt_.push_back({edges_.size(), attempts_.size() - 1});
		edges_.push_back(e);
	}
	closures_++;
	if (!optimize(c)) return c;
	c.moved = true;
	c.rebuild = c.max_correction >= opts_.rebuild_min_correction;
	return c;
}

void KeyframeGraph::recordAttempt(std::size_t k, const LoopCloser::Result& r)
{
	LoopAttempt a;
	a.keyframe = k;
	a.candidate = r.candidate;
	a.score = r.score;
	a.reason = r.reason;
	a.outcome = r.closed ? LoopAttempt::Outcome::Accepted
		: r.pending		 ? LoopAttempt::Outcome::Proposed
						 : LoopAttempt::Outcome::Rejected;
	stats_.proposed++;
	if (r.closed) stats_.verified++;
	if (a.outcome == LoopAttempt::Outcome::Rejected) stats_.rejected++;
	attempts_.push_back(std::move(a));
}

bool KeyframeGraph::optimize(Correction& c)
{
	std::vector<mrpt::math::TPose2D> init;
	init.reserve(kfs_.size());
	for (const auto& kf : kfs_) init.push_back(kf.pose);
	detail::PoseGraphSolution sol;
	if (opts_.robust_back_end)
		sol = detail::solveRobustPoseGraph(init, edges_, opts_.switch_sigma, opts_.max_iterations);
	else
	{
		sol.poses = optimizeLevmarq();
		sol.weights.assign(edges_.size(), 1.0);
		sol.ok = true;
		for (const auto& p : sol.poses)
			if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.phi))
				sol = {false, {}, {}, "non-finite pose after optimization"};
	}
	if (!sol.ok)
	{
		// The last good estimate stays: no keyframe moves, no map rebuild.
		stats_.failures++;
		c.warning = "pose graph not optimized (" + sol.message + "): keeping the last estimate";
		return false;
	}
	for (std::size_t i = 0; i < edges_.size(); i++) edges_[i].weight = sol.weights[i];
	updateSwitches();
	c.max_correction = 0;
	for (std::size_t i = 0; i < kfs_.size(); i++)
	{
		const auto& p = sol.poses[i];
		c.max_correction = std::max(
			c.max_correction, std::hypot(p.x - kfs_[i].pose.x, p.y - kfs_[i].pose.y));
		kfs_[i].pose = p;
	}
	return true;
}

std::vector<mrpt::math::TPose2D> KeyframeGraph::optimizeLevmarq() const
{
	mrpt::graphs::CNetworkOfPoses2DInf g;
	g.root = 0;
	for (std::size_t i = 0; i < kfs_.size(); i++) g.nodes[i] = mrpt::poses::CPose2D(kfs_[i].pose);
	for (const auto& e : edges_)
	{
		mrpt::poses::CPosePDFGaussianInf pdf;
		pdf.mean = mrpt::poses::CPose2D(e.rel);
		pdf.cov_inv.setZero();
		pdf.cov_inv(0, 0) = pdf.cov_inv(1, 1) = 1.0 / (e.sigma_xy * e.sigma_xy);
		pdf.cov_inv(2, 2) = 1.0 / (e.sigma_phi * e.sigma_phi);
		g.insertEdge(e.from, e.to, pdf);
	}
	mrpt::graphslam::TResultInfoSpaLevMarq info;
	mrpt::containers::yaml params = mrpt::containers::yaml::Map();
	params["max_iterations"] = static_cast<int>(opts_.max_iterations);
	mrpt::graphslam::optimize_graph_spa_levmarq(g, info, nullptr, params);
	std::vector<mrpt::math::TPose2D> out;
	for (std::size_t i = 0; i < kfs_.size(); i++) out.push_back(g.nodes.at(i).asTPose());
	return out;
}

void KeyframeGraph::updateSwitches()
{
	for (const auto& [e, a] : loop_edge_attempt_) attempts_[a].weight = 1;
	for (const auto& [e, a] : loop_edge_attempt_)
		attempts_[a].weight = std::min(attempts_[a].weight, edges_[e].weight);
	stats_.switched_off = 0;
	for (const auto& [e, a] : loop_edge_attempt_)
	{
		auto& at = attempts_[a];
		at.outcome = at.weight < 0.5 ? LoopAttempt::Outcome::SwitchedOff
									 : LoopAttempt::Outcome::Accepted;
	}
	for (const auto& at : attempts_)
		if (at.outcome == LoopAttempt::Outcome::SwitchedOff) stats_.switched_off++;
}

}  // namespace mrpt_gbaram
