/* Consumer of an installed mrpt_gbaram: the headers must be found, the
 * library must link, and one trivial evaluation must give a zero error. */
#include <mrpt_gbaram/eval/RelationMetric.h>
#include <mrpt_gbaram/eval/Trajectory.h>
#include <mrpt_gbaram/version.h>

#include <cmath>
#include <cstdio>
#include <string>

int main()
{
	const std::string version = MRPT_GBARAM_VERSION;
	if (version.empty())
	{
		std::fprintf(stderr, "empty MRPT_GBARAM_VERSION\n");
		return 1;
	}

	// Two poses 1 s apart; the relation between them is exactly right.
	mrpt_gbaram::Trajectory est(2);
	est[0].t = 0.0;
	est[0].pose = {1.0, 2.0, 0.5};
	est[1].t = 1.0;
	est[1].pose = {1.0 + std::cos(0.5), 2.0 + std::sin(0.5), 0.8};
	mrpt_gbaram::Relation rel;
	rel.t1 = 0.0;
	rel.t2 = 1.0;
	rel.delta = {1.0, 0.0, 0.3};  // 1 m ahead, turned 0.3 rad

	const auto report = mrpt_gbaram::evaluateRelations(est, {rel});
	std::printf(
		"mrpt_gbaram %s: %zu relation(s), mean trans error %g m\n", version.c_str(),
		report.relations, report.trans_m.mean);
	if (report.relations != 1 || !(std::abs(report.trans_m.mean) < 1e-9)) return 2;
	return 0;
}
