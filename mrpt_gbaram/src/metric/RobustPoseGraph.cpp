/* mrpt_gbaram — the robust pose graph with Ceres (RobustPoseGraph.h). */
#include "RobustPoseGraph.h"

#include <ceres/ceres.h>
#include <mrpt/math/wrap2pi.h>

#include <cmath>
#include <memory>

namespace mrpt_gbaram::detail
{
namespace
{
template <typename T>
T wrapAngle(const T& a)
{
	const T twoPi(2.0 * M_PI);
	return a - twoPi * ceres::floor((a + T(M_PI)) / twoPi);
}

/** The error of a relative pose measurement, in the frame of `a`, scaled
 * by the edge's standard deviations. */
struct RelPoseError
{
	RelPoseError(const GraphEdge& e)
		: x(e.rel.x), y(e.rel.y), phi(e.rel.phi), sxy(e.sigma_xy), sphi(e.sigma_phi)
	{
	}
	template <typename T>
	void residual(const T* a, const T* b, T* r) const
	{
		const T dx = b[0] - a[0], dy = b[1] - a[1];
		const T c = ceres::cos(a[2]), s = ceres::sin(a[2]);
		r[0] = (c * dx + s * dy - T(x)) / T(sxy);
		r[1] = (-s * dx + c * dy - T(y)) / T(sxy);
		r[2] = wrapAngle(b[2] - a[2] - T(phi)) / T(sphi);
	}
	template <typename T>
	bool operator()(const T* a, const T* b, T* r) const
	{
		residual(a, b, r);
		return true;
	}
	double x, y, phi, sxy, sphi;
};

/** A loop edge: the error above times its switch. */
struct SwitchedPoseError
{
	explicit SwitchedPoseError(const GraphEdge& e) : base(e) {}
	template <typename T>
	bool operator()(const T* a, const T* b, const T* sw, T* r) const
	{
		base.residual(a, b, r);
		for (int i = 0; i < 3; i++) r[i] *= sw[0];
		return true;
	}
	RelPoseError base;
};

/** The switch's prior: 1, with std sigma. */
struct SwitchPrior
{
	explicit SwitchPrior(double s) : sigma(s) {}
	template <typename T>
	bool operator()(const T* sw, T* r) const
	{
		r[0] = (T(1.0) - sw[0]) / T(sigma);
		return true;
	}
	double sigma;
};

bool finitePose(const double* p)
{
	return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

bool finiteInputs(const std::vector<mrpt::math::TPose2D>& init, const std::vector<GraphEdge>& edges)
{
	for (const auto& p : init)
		if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.phi)) return false;
	for (const auto& e : edges)
		if (!std::isfinite(e.rel.x) || !std::isfinite(e.rel.y) || !std::isfinite(e.rel.phi) ||
			!(e.sigma_xy > 0) || !(e.sigma_phi > 0) || e.from >= init.size() || e.to >= init.size())
			return false;
	return true;
}

void addEdges(
	ceres::Problem& problem, std::vector<double>& x, std::vector<double>& sw,
	const std::vector<GraphEdge>& edges, const std::vector<bool>& skip, double switch_sigma)
{
	for (std::size_t i = 0; i < edges.size(); i++)
	{
		const auto& e = edges[i];
		if (skip[i])
		{
			sw[i] = 0;
			continue;
		}
		double* a = &x[3 * e.from];
		double* b = &x[3 * e.to];
		if (!e.loop)
		{
			problem.AddResidualBlock(
				new ceres::AutoDiffCostFunction<RelPoseError, 3, 3, 3>(new RelPoseError(e)),
				nullptr, a, b);
			continue;
		}
		problem.AddResidualBlock(
			new ceres::AutoDiffCostFunction<SwitchedPoseError, 3, 3, 3, 1>(
				new SwitchedPoseError(e)),
			nullptr, a, b, &sw[i]);
		problem.AddResidualBlock(
			new ceres::AutoDiffCostFunction<SwitchPrior, 1, 1>(new SwitchPrior(switch_sigma)),
			nullptr, &sw[i]);
		problem.SetParameterLowerBound(&sw[i], 0, 0.0);
		problem.SetParameterUpperBound(&sw[i], 0, 1.0);
	}
}

/** One solve from `init`; edges with skip[i] are left out (weight 0). */
PoseGraphSolution solveOnce(
	const std::vector<mrpt::math::TPose2D>& init, const std::vector<GraphEdge>& edges,
	const std::vector<bool>& skip, double switch_sigma, unsigned max_iterations)
{
	PoseGraphSolution out;
	std::vector<double> x(3 * init.size());
	for (std::size_t i = 0; i < init.size(); i++)
	{
		x[3 * i] = init[i].x;
		x[3 * i + 1] = init[i].y;
		x[3 * i + 2] = init[i].phi;
	}
	std::vector<double> sw(edges.size(), 1.0);
	ceres::Problem problem;
	for (std::size_t i = 0; i < init.size(); i++) problem.AddParameterBlock(&x[3 * i], 3);
	addEdges(problem, x, sw, edges, skip, switch_sigma);
	problem.SetParameterBlockConstant(&x[0]);

	ceres::Solver::Options so;
	so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
	so.max_num_iterations = static_cast<int>(max_iterations);
	so.num_threads = 1;
	so.logging_type = ceres::SILENT;
	so.minimizer_progress_to_stdout = false;
	ceres::Solver::Summary summary;
	ceres::Solve(so, &problem, &summary);
	if (!summary.IsSolutionUsable()) return out.message = "solver failure: " + summary.message, out;
	out.poses.resize(init.size());
	for (std::size_t i = 0; i < init.size(); i++)
	{
		const double* p = &x[3 * i];
		if (!finitePose(p)) return out.message = "non-finite pose after optimization", out;
		out.poses[i] = {p[0], p[1], mrpt::math::wrapToPi(p[2])};
	}
	out.weights = sw;
	out.ok = true;
	return out;
}
}  // namespace

PoseGraphSolution solveRobustPoseGraph(
	const std::vector<mrpt::math::TPose2D>& init, const std::vector<GraphEdge>& edges,
	double switch_sigma, unsigned max_iterations)
{
	PoseGraphSolution out;
	if (init.empty()) return out.ok = true, out;
	if (!finiteInputs(init, edges))
		return out.message = "non-finite or inconsistent pose graph input", out;
	// First pass: every loop edge switchable. Second pass, from the start
	// poses again, without the loop edges the first switched off: a
	// switched-off edge keeps no residual pull on the map.
	std::vector<bool> skip(edges.size(), false);
	const auto first = solveOnce(init, edges, skip, switch_sigma, max_iterations);
	if (!first.ok) return first;
	bool any = false;
	for (std::size_t i = 0; i < edges.size(); i++)
		if (edges[i].loop && first.weights[i] < 0.5) skip[i] = any = true;
	return any ? solveOnce(init, edges, skip, switch_sigma, max_iterations) : first;
}

}  // namespace mrpt_gbaram::detail
