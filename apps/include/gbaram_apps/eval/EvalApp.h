/* gbaram_apps — `gbaram-eval`: scores a trajectory.txt against Kümmerle
 * relations (FILE.relations: t1 t2 x y z roll pitch yaw) or against a
 * ground-truth path (t x y phi per line: the absolute trajectory error
 * after the best SE(2) alignment), and prints one line of figures. */
#pragma once

#include <gbaram_apps/run/AppBase.h>
#include <mrpt_gbaram/eval/RelationMetric.h>
#include <mrpt_gbaram/eval/TrajectoryError.h>

#include <iostream>
#include <optional>
#include <string>

namespace gbaram_apps
{
class EvalApp : public AppBase
{
   public:
	/** The figures, --help and --version go to `out`. */
	explicit EvalApp(std::ostream& out = std::cout);

	/** Loads both files, scores and prints; returns 0. Throws
	 * std::runtime_error (one line, naming the file) on bad input. */
	int run() override;

	// ---- results, for tests and for callers ----
	/** Set after run() when the reference is a relations file. */
	const std::optional<mrpt_gbaram::RelationReport>& relations() const { return relations_; }
	/** Set after run() when the reference is a ground-truth path. */
	const std::optional<mrpt_gbaram::ATEReport>& ate() const { return ate_; }

   private:
	void addOptions(CLI::App& cli) override;
	void configure() override {}

	std::string trajectory_file_, reference_file_;
	std::optional<mrpt_gbaram::RelationReport> relations_;
	std::optional<mrpt_gbaram::ATEReport> ate_;
};

}  // namespace gbaram_apps
