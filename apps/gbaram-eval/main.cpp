// gbaram-eval: scores a trajectory.txt against Kümmerle relations or a
// ground-truth path (timestamp x y phi).
#include <gbaram_apps/io/RelationsFile.h>
#include <mrpt_gbaram/eval/RelationMetric.h>
#include <mrpt_gbaram/eval/TrajectoryError.h>

#include <cstdio>
#include <exception>
#include <string>

int main(int argc, char** argv)
{
	if (argc != 3 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")
	{
		std::printf(
			"Usage: gbaram-eval TRAJECTORY.txt (FILE.relations | GROUND_TRUTH.txt)\n"
			"Prints the Kümmerle relation error (for *.relations) or the absolute\n"
			"trajectory error after the best SE(2) alignment (otherwise).\n");
		return argc == 2 ? 0 : 1;
	}
	try
	{
		const auto est = gbaram_apps::loadTrajectoryTxt(argv[1]);
		const std::string ref = argv[2];
		if (ref.size() > 10 && ref.substr(ref.size() - 10) == ".relations")
		{
			const auto r = mrpt_gbaram::evaluateRelations(est, gbaram_apps::loadRelations(ref));
			std::printf(
				"relations %zu missing %zu  trans %.4f +- %.4f m (max %.3f)  rot %.3f +- %.3f "
				"deg (max %.2f)\n",
				r.relations, r.missing, r.trans_m.mean, r.trans_m.std, r.trans_m.max,
				r.rot_deg.mean, r.rot_deg.std, r.rot_deg.max);
		}
		else
		{
			const auto a = mrpt_gbaram::absoluteTrajectoryError(
				est, gbaram_apps::loadGroundTruthPath(ref));
			std::printf(
				"ATE rmse %.4f m  mean %.4f  max %.4f  matched %zu missing %zu\n", a.rmse_m,
				a.mean_m, a.max_m, a.matched, a.missing);
		}
		return 0;
	}
	catch (const std::exception& e)
	{
		std::fprintf(stderr, "gbaram-eval: error: %s\n", e.what());
		return 1;
	}
}
