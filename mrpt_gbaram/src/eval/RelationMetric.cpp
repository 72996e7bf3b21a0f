/* mrpt_gbaram — Kümmerle relation metric. See RelationMetric.h. */
#include <mrpt_gbaram/eval/RelationMetric.h>

#include <mrpt/core/bits_math.h>
#include <mrpt/math/wrap2pi.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mrpt_gbaram
{
using mrpt::math::TPose2D;

ErrorStats computeErrorStats(const std::vector<double>& values)
{
	ErrorStats s;
	s.count = values.size();
	if (values.empty()) return s;
	double maxAbs = 0;
	for (double v : values)
	{
		s.max = std::max(s.max, v);
		maxAbs = std::max(maxAbs, std::abs(v));
	}
	// Sums of values near DBL_MAX overflow to inf although their mean and std
	// are finite: such values are scaled down by a power of two first (exact,
	// so values of ordinary size, scale 1, give the same bits as without it).
	const double scale = std::isfinite(maxAbs) && maxAbs > 1e150
		? std::ldexp(1.0, -std::ilogb(maxAbs))
		: 1.0;
	const double n = static_cast<double>(s.count);
	double sum = 0;
	for (double v : values) sum += v * scale;
	const double meanScaled = sum / n;
	double sq = 0;
	for (double v : values) sq += (v * scale - meanScaled) * (v * scale - meanScaled);
	s.mean = meanScaled / scale;
	s.std = std::sqrt(sq / n) / scale;	// population std
	return s;
}

RelationReport evaluateRelations(
	const Trajectory& est, const std::vector<Relation>& rels, double maxTimeGap)
{
	if (!(maxTimeGap >= 0))
		throw std::invalid_argument("evaluateRelations: maxTimeGap must be >= 0");
	requireSortedByTime(est, "evaluateRelations");

	RelationReport r;
	r.relations = rels.size();
	for (const Relation& rel : rels)
	{
		const auto i1 = nearestInTime(est, rel.t1, maxTimeGap);
		const auto i2 = nearestInTime(est, rel.t2, maxTimeGap);
		if (!i1 || !i2)
		{
			++r.missing;
			continue;
		}
		const TPose2D estRel = relativePose(est[*i1].pose, est[*i2].pose);
		const TPose2D e = relativePose(rel.delta, estRel);	// delta⁻¹ ⊕ est_rel
		r.per_relation_trans.push_back(std::hypot(e.x, e.y));
		r.per_relation_rot_deg.push_back(mrpt::RAD2DEG(std::abs(mrpt::math::wrapToPi(e.phi))));
		r.per_relation_t2.push_back(rel.t2);
	}
	r.trans_m = computeErrorStats(r.per_relation_trans);
	r.rot_deg = computeErrorStats(r.per_relation_rot_deg);
	return r;
}

}  // namespace mrpt_gbaram
