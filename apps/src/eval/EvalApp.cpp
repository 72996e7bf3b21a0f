#include <gbaram_apps/eval/EvalApp.h>
#include <gbaram_apps/io/RelationsFile.h>

#include <CLI/CLI.hpp>

#include <cstdio>

namespace gbaram_apps
{
namespace
{
AppHelp evalHelp()
{
	AppHelp h;
	h.synopsis = "gbaram-eval TRAJECTORY.txt REFERENCE";
	h.description =
		"Scores a trajectory (gbaram-slam's trajectory.txt: timestamp x y theta [place])\n"
		"against a reference.";
	h.footer = R"(For FILE.relations (Kuemmerle et al. 2009: t1 t2 x y z roll pitch yaw per
line) it prints the relation error: relations, missing (no pose within
0.05 s), translation mean +- std and max [m], rotation [deg]. For any other
file (ground truth, t x y phi per line) it prints the absolute trajectory
error after the best SE(2) alignment: rmse, mean, max [m], matched, missing.
Exit code: 0 done, 1 bad input, 2 bad command line.)";
	return h;
}

bool endsWith(const std::string& s, const std::string& tail)
{
	return s.size() > tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}
}  // namespace

EvalApp::EvalApp(std::ostream& out) : AppBase("gbaram-eval", evalHelp(), out) {}

void EvalApp::addOptions(CLI::App& cli)
{
	cli.add_option("TRAJECTORY.txt", trajectory_file_, "the trajectory to score")
		->required()
		->type_name("");
	cli.add_option(
		   "REFERENCE", reference_file_,
		   "FILE.relations (relation error) or GROUND_TRUTH.txt (ATE)")
		->required()
		->type_name("");
}

int EvalApp::run()
{
	const auto est = loadTrajectoryTxt(trajectory_file_);
	char line[256];
	if (endsWith(reference_file_, ".relations"))
	{
		const auto& r = relations_.emplace(
			mrpt_gbaram::evaluateRelations(est, loadRelations(reference_file_)));
		std::snprintf(
			line, sizeof(line),
			"relations %zu missing %zu  trans %.4f +- %.4f m (max %.3f)  rot %.3f +- %.3f "
			"deg (max %.2f)\n",
			r.relations, r.missing, r.trans_m.mean, r.trans_m.std, r.trans_m.max, r.rot_deg.mean,
			r.rot_deg.std, r.rot_deg.max);
	}
	else
	{
		const auto& a = ate_.emplace(
			mrpt_gbaram::absoluteTrajectoryError(est, loadGroundTruthPath(reference_file_)));
		std::snprintf(
			line, sizeof(line), "ATE rmse %.4f m  mean %.4f  max %.4f  matched %zu missing %zu\n",
			a.rmse_m, a.mean_m, a.max_m, a.matched, a.missing);
	}
	out_ << line;
	out_.flush();
	return kExitOk;
}

}  // namespace gbaram_apps
