/* mrpt_gbaram — the keyframe graph (KeyframeGraph.h). */
#include <mrpt/graphs/CNetworkOfPoses.h>
#include <mrpt/graphslam/levmarq.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPosePDFGaussianInf.h>
#include <mrpt_gbaram/metric/KeyframeGraph.h>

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
		edges_.push_back(e);
	}
	closures_++;
	c.max_correction = optimize();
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
	attempts_.push_back(std::move(a));
}

double KeyframeGraph::optimize()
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
	params["max_iterations"] = 50;
	mrpt::graphslam::optimize_graph_spa_levmarq(g, info, nullptr, params);
	double max_correction = 0;
	for (std::size_t i = 0; i < kfs_.size(); i++)
	{
		const auto p = g.nodes.at(i).asTPose();
		max_correction = std::max(
			max_correction, std::hypot(p.x - kfs_[i].pose.x, p.y - kfs_[i].pose.y));
		kfs_[i].pose = p;
	}
	return max_correction;
}

}  // namespace mrpt_gbaram
