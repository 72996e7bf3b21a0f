/* gbaram_apps — the tables gbaram-bench writes: results.csv (one row per
 * run) and results.md (the headline table, every run, and the published
 * figures beside them). */
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace gbaram_apps
{
/** One run, scored. Errors are the Kümmerle relation metric (m, deg). */
struct BenchRow
{
	std::string log, method, config;
	bool odometry = false;
	std::size_t relations = 0, missing = 0;
	double trans_mean_m = 0, trans_std_m = 0, trans_max_m = 0;
	double rot_mean_deg = 0, rot_std_deg = 0, rot_max_deg = 0;
	std::optional<double> ate_rmse_m;  //!< when the log has a ground-truth path
	double wall_s = 0, scan_median_ms = 0, scan_p95_ms = 0, realtime_factor = 0;
	double peak_rss_mb = 0;
	std::optional<std::size_t> nodes, edges;  //!< gbaram only
	std::size_t scans = 0;
	std::string status = "ok";	//!< "ok", or what went wrong (then errors are NaN)
	std::optional<uint64_t> seed;  //!< gbaram and rbpf-slam runs
	std::string note;  //!< why a run failed, or the method's remark on it
};

/** The columns of results.csv, in order: the ones issue #4 names, then
 * edges, trans_max_m, rot_max_deg, ate_rmse_m, scans, status, seed,
 * note. */
const std::vector<std::string>& benchCsvColumns();

/** results.csv: a header line, then one line per row; empty fields for
 * values a method does not have (nodes of ICP-SLAM, ATE without ground
 * truth). */
std::string benchCsv(const std::vector<BenchRow>& rows);

/** What results.md says about the run itself. */
struct BenchContext
{
	std::string date, machine, command, suite;
	unsigned jobs = 1;
	bool quick = false;
	/** This plugin's configurations in the headline table (empty: the
	 * first one). */
	std::vector<std::string> headline;
};

/** results.md: the headline table (BenchHeadline.h, over seeds) for this
 * plugin's ctx.headline configurations (or its first), then every run,
 * where `wall ÷ ICP` divides a run's wall time by that of the first
 * ICP-SLAM configuration with odometry on, for the same log. */
std::string benchMarkdown(const std::vector<BenchRow>& rows, const BenchContext& ctx);

/** The published translational errors (docs/DESIGN.md §6) for a log named
 * intel, aces or fr079: scan matching, GMapping, graph mapping,
 * Cartographer; empty for other logs. */
std::vector<double> publishedErrors(const std::string& log);

}  // namespace gbaram_apps
