#include <gbaram_apps/io/AtomicFile.h>
#include <gbaram_apps/bench/BenchApp.h>
#include <gbaram_apps/bench/BenchPlan.h>
#include <gbaram_apps/bench/BenchPlots.h>
#include <gbaram_apps/bench/BenchProcess.h>
#include <gbaram_apps/io/HybridMap.h>
#include <gbaram_apps/io/OutputFolder.h>
#include <gbaram_apps/io/RelationsFile.h>
#include <gbaram_apps/run/StopSignals.h>
#include <mrpt/system/datetime.h>
#include <mrpt_gbaram/eval/RelationMetric.h>
#include <mrpt_gbaram/eval/TrajectoryError.h>
#include <mrpt_gbaram/version.h>

#include <unistd.h>

#include <algorithm>
#include <optional>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <thread>

namespace gbaram_apps
{
namespace fs = std::filesystem;

namespace
{

const double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string machineDescription()
{
	std::string model = "unknown CPU";
	std::ifstream cpu("/proc/cpuinfo");
	for (std::string line; std::getline(cpu, line);)
		if (line.rfind("model name", 0) == 0)
		{
			model = line.substr(line.find(':') + 2);
			break;
		}
	long memKb = 0;
	std::ifstream mem("/proc/meminfo");
	for (std::string line; std::getline(mem, line);)
		if (line.rfind("MemTotal:", 0) == 0) memKb = std::stol(line.substr(9));
	return model + ", " + std::to_string(std::thread::hardware_concurrency()) + " cores, " +
		std::to_string(static_cast<long>(std::lround(memKb / 1048576.0))) + " GiB";
}

/** Scores a finished run against the log's relations / ground truth. */
BenchRow scoreRun(
	const BenchLog& log, const PlannedRun& run, const BenchChildResult& res,
	const std::vector<mrpt_gbaram::Relation>& rels, const mrpt_gbaram::Trajectory& gt,
	mrpt_gbaram::RelationReport* report)
{
	BenchRow r;
	r.log = log.name;
	r.method = run.config.method;
	r.config = run.config.name;
	r.odometry = run.odometry;
	r.seed = run.seed;
	r.status = res.status;
	r.note = res.note;
	if (res.status.rfind("timeout", 0) == 0)
		r.note = std::string(run.config.method == "gbaram" ? "run_timeout_s" : "peer_timeout_s") +
			" reached: the run was killed (the method is too slow on this log for the budget)";
	else if (res.status != "ok" && r.note.empty())
		r.note = "the run failed; status says why";
	r.scans = res.scans;
	r.wall_s = res.wall_s;
	r.scan_median_ms = res.scan_median_ms;
	r.scan_p95_ms = res.scan_p95_ms;
	r.realtime_factor = res.wall_s > 0 ? res.data_s / res.wall_s : 0;
	r.peak_rss_mb = res.peak_rss_mb;
	r.nodes = res.nodes;
	r.edges = res.edges;
	r.relations = rels.size();
	r.missing = rels.size();
	if (res.status != "ok" || rels.empty())
	{
		r.trans_mean_m = r.trans_std_m = r.trans_max_m = kNaN;
		r.rot_mean_deg = r.rot_std_deg = r.rot_max_deg = kNaN;
		if (res.status != "ok") return r;
	}
	if (!rels.empty())
	{
		*report = mrpt_gbaram::evaluateRelations(res.trajectory, rels);
		r.missing = report->missing;
		r.trans_mean_m = report->trans_m.mean;
		r.trans_std_m = report->trans_m.std;
		r.trans_max_m = report->trans_m.max;
		r.rot_mean_deg = report->rot_deg.mean;
		r.rot_std_deg = report->rot_deg.std;
		r.rot_max_deg = report->rot_deg.max;
		if (report->trans_m.count == 0) r.trans_mean_m = r.rot_mean_deg = kNaN;
	}
	if (!gt.empty()) r.ate_rmse_m = mrpt_gbaram::absoluteTrajectoryError(res.trajectory, gt).rmse_m;
	return r;
}

/** The grid the trajectories picture is drawn on: this plugin's grid,
 * grown to hold every trajectory (up to 50 m beyond it). */
mrpt::maps::COccupancyGridMap2D pictureGrid(
	std::optional<mrpt::maps::COccupancyGridMap2D> grid,
	const std::vector<LabelledTrajectory>& runs)
{
	if (!grid) grid.emplace(-10, 10, -10, 10, 0.05f);
	const double x0 = grid->getXMin(), x1 = grid->getXMax(), y0 = grid->getYMin(),
				 y1 = grid->getYMax();
	double a = x0, b = x1, c = y0, d = y1;
	for (const auto& r : runs)
		for (const auto& p : r.trajectory)
		{
			a = std::min(a, std::max(p.pose.x - 1, x0 - 50));
			b = std::max(b, std::min(p.pose.x + 1, x1 + 50));
			c = std::min(c, std::max(p.pose.y - 1, y0 - 50));
			d = std::max(d, std::min(p.pose.y + 1, y1 + 50));
		}
	grid->resizeGrid(
		static_cast<float>(a), static_cast<float>(b), static_cast<float>(c), static_cast<float>(d),
		0.5f, false);
	return *grid;
}

/** What a log's runs are scored against. */
struct LogReference
{
	std::vector<mrpt_gbaram::Relation> rels;
	mrpt_gbaram::Trajectory gt;
};

/** The progress line of a finished run. */
void printFinished(
	const BenchLog& log, std::size_t done, std::size_t total, const PlannedRun& run,
	const BenchRow& row, bool haveRelations)
{
	char err[96];
	if (row.ate_rmse_m && !haveRelations)
		std::snprintf(err, sizeof(err), "ATE rmse %.4f m", *row.ate_rmse_m);
	else
		std::snprintf(
			err, sizeof(err), "trans %.4f m  rot %.3f deg", row.trans_mean_m, row.rot_mean_deg);
	std::printf(
		"[%s %zu/%zu] %-34s %s  wall %.1f s  (%.0fx real time, %.2f ms/scan "
		"median)%s%s\n",
		log.name.c_str(), done, total, run.label.c_str(), err, row.wall_s, row.realtime_factor,
		row.scan_median_ms, row.status == "ok" ? "" : "  ",
		row.status == "ok" ? "" : row.status.c_str());
	std::fflush(stdout);
}

/** DIR/<log>-trajectories.png and, with relations, DIR/<log>-error.png of
 * the runs that finished ok, with the suite's first seed (so that the
 * pictures stay readable with many seeds). */
void writeLogPictures(
	const std::string& outDir, const BenchLog& log, const std::vector<PlannedRun>& plan,
	const std::vector<std::optional<BenchChildResult>>& results,
	const std::vector<mrpt_gbaram::RelationReport>& reports, bool haveRelations, uint64_t firstSeed)
{
	std::vector<LabelledTrajectory> trajs;
	std::vector<ErrorSeries> errors;
	std::optional<mrpt::maps::COccupancyGridMap2D> grid;
	for (std::size_t i = 0; i < plan.size(); i++)
	{
		if (!results[i] || results[i]->status != "ok") continue;
		if (plan[i].seed && *plan[i].seed != firstSeed) continue;
		const auto& res = *results[i];
		if (!grid && fs::exists(plan[i].dir + "/grid.gridmap.gz"))
			grid = loadGridFile(plan[i].dir + "/grid.gridmap.gz");
		trajs.push_back({plan[i].label, res.trajectory});
		if (haveRelations)
		{
			const auto& rep = reports[i];
			ErrorSeries s{plan[i].label, {}};
			for (std::size_t k = 0; k < rep.per_relation_trans.size(); k++)
				s.t_err.push_back({rep.per_relation_t2[k], rep.per_relation_trans[k]});
			std::sort(s.t_err.begin(), s.t_err.end());
			errors.push_back(std::move(s));
		}
	}
	if (trajs.empty()) return;
	const auto pg = pictureGrid(grid, trajs);
	saveImageAtomically(
		outDir + "/" + log.name + "-trajectories.png",
		trajectoriesImage(pg, trajs, log.name + ": trajectories over gbaram's grid"));
	if (!errors.empty())
		saveImageAtomically(
			outDir + "/" + log.name + "-error.png", errorPlotImage(errors, log.name));
}
}  // namespace

BenchApp::BenchApp() : AppBase("gbaram-bench", benchHelp()) {}

void BenchApp::addOptions(CLI::App& cli)
{
	addBenchOptions(cli, args_);
}

void BenchApp::configure()
{
	suite_ = loadBenchSuite(args_.suite);
	if (args_.jobs) suite_.jobs = *args_.jobs;
	ctx_.date = mrpt::system::dateTimeLocalToString(mrpt::Clock::now()).substr(0, 19);
	ctx_.machine = machineDescription();
	for (const auto& a : commandLine()) ctx_.command += (ctx_.command.empty() ? "" : " ") + a;
	ctx_.suite = suite_.file;
	ctx_.jobs = suite_.jobs;
	ctx_.quick = args_.quick;
	ctx_.headline = suite_.headline;
}

void BenchApp::writeTables() const
{
	writeTextAtomically(args_.out_dir + "/results.csv", benchCsv(rows_));
	writeTextAtomically(args_.out_dir + "/results.md", benchMarkdown(rows_, ctx_));
}

void BenchApp::runLog(const BenchLog& log)
{
	LogReference ref;
	if (!log.relations.empty()) ref.rels = loadRelations(log.relations);
	if (!log.ground_truth.empty()) ref.gt = loadGroundTruthPath(log.ground_truth);

	std::printf("== %s: reading %s\n", log.name.c_str(), log.file.c_str());
	std::fflush(stdout);
	const auto scans = loadScans(
		log.file, log.sensor_label, args_.quick ? suite_.quick_max_scans : 0);
	const auto plan = planRuns(suite_, args_.out_dir, log);
	std::printf(
		"== %s: %zu scans, %zu runs, %u at a time\n", log.name.c_str(), scans.size(), plan.size(),
		suite_.jobs);
	std::fflush(stdout);

	std::vector<std::optional<BenchChildResult>> results(plan.size());
	std::vector<mrpt_gbaram::RelationReport> reports(plan.size());
	std::size_t done = 0;
	const bool finished = runPlanned(
		scans, plan, suite_, log.name, [&](std::size_t i, BenchChildResult&& res) {
			results[i] = std::move(res);
			rows_.push_back(scoreRun(log, plan[i], *results[i], ref.rels, ref.gt, &reports[i]));
			failed_ = failed_ || rows_.back().status != "ok";
			printFinished(log, ++done, plan.size(), plan[i], rows_.back(), !ref.rels.empty());
			writeTables();
		});
	if (finished)
		writeLogPictures(
			args_.out_dir, log, plan, results, reports, !ref.rels.empty(), suite_.seeds.front());
}

int BenchApp::run()
{
	checkOutputFolder(args_.out_dir);
	std::optional<StopSignals> stopSignals(std::in_place);
	try
	{
		for (const auto& log : suite_.logs)
		{
			if (StopSignals::requested()) break;
			runLog(log);
		}
	}
	catch (...)
	{
		stopSignals.reset();
		throw;
	}
	stopSignals.reset();
	writeTables();
	std::printf(
		"gbaram-bench %s: %zu runs%s\n  %s/results.md\n  %s/results.csv\n", MRPT_GBARAM_VERSION,
		rows_.size(), StopSignals::requested() ? " (INTERRUPTED)" : "", args_.out_dir.c_str(),
		args_.out_dir.c_str());
	if (StopSignals::requested()) return 130;
	return failed_ ? 1 : 0;
}

}  // namespace gbaram_apps
