#include <gbaram_apps/bench/BenchHeadline.h>
#include <gbaram_apps/bench/BenchReport.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>

namespace gbaram_apps
{
namespace
{
std::string fmt(double v, const char* f = "%.4f")
{
	if (!std::isfinite(v)) return "nan";
	char b[64];
	std::snprintf(b, sizeof(b), f, v);
	return b;
}

template <class T>
std::string opt(const std::optional<T>& v, const char* f)
{
	if (!v) return "";
	if constexpr (std::is_floating_point_v<T>)
		return fmt(*v, f);
	else
		return std::to_string(*v);
}

std::string csvField(const std::string& s)
{
	if (s.find_first_of(",\"\n") == std::string::npos) return s;
	std::string q = "\"";
	for (char c : s) q += (c == '"') ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
	return q + "\"";
}

const BenchRow* find(
	const std::vector<BenchRow>& rows, const std::string& log, const std::string& method, bool odo,
	const std::string& config = {})
{
	const BenchRow* best = nullptr;
	for (const auto& r : rows)
	{
		if (r.log != log || r.method != method || r.odometry != odo) continue;
		if (!config.empty() && r.config != config) continue;
		if (r.status != "ok") continue;
		if (!best || r.trans_mean_m < best->trans_mean_m) best = &r;
	}
	return best;
}

std::string firstConfig(const std::vector<BenchRow>& rows, const std::string& method)
{
	for (const auto& r : rows)
		if (r.method == method) return r.config;
	return {};
}

std::string mdText(std::string s)
{
	for (std::size_t i = 0; (i = s.find('|', i)) != std::string::npos; i += 2) s.insert(i, "\\");
	return s;
}

std::string mdRow(const BenchRow& r, const BenchRow* peer)
{
	std::ostringstream o;
	o << "| " << r.log << " | " << r.method << " | " << r.config << " | "
	  << (r.odometry ? "on" : "off") << " | " << (r.seed ? std::to_string(*r.seed) : "–") << " | "
	  << fmt(r.trans_mean_m) << " ± " << fmt(r.trans_std_m) << " | " << fmt(r.rot_mean_deg, "%.3f")
	  << " ± " << fmt(r.rot_std_deg, "%.3f") << " | " << (r.relations - r.missing) << "/"
	  << r.relations << " | " << fmt(r.wall_s, "%.1f") << " | "
	  << (peer && peer->wall_s > 0 ? fmt(r.wall_s / peer->wall_s, "%.2f") : std::string("–"))
	  << " | " << fmt(r.scan_median_ms, "%.2f") << " / " << fmt(r.scan_p95_ms, "%.2f") << " | "
	  << fmt(r.realtime_factor, "%.0f") << " | " << fmt(r.peak_rss_mb, "%.0f") << " | "
	  << (r.nodes ? std::to_string(*r.nodes) + " / " + std::to_string(r.edges.value_or(0))
				  : std::string("–"));
	o << " | " << (r.ate_rmse_m ? fmt(*r.ate_rmse_m) : std::string("–")) << " | ";
	if (r.status != "ok") o << "**" << mdText(r.status) << "** ";
	o << mdText(r.note) << " |\n";
	return o.str();
}

const char* kHeader =
	"| log | method | config | odometry | seed | trans. error (m) | rot. error (deg) | relations "
	"| wall (s) | wall ÷ ICP | scan median / p95 (ms) | real time × | peak RSS (MB) "
	"| places / links | ATE rmse (m) | status / note |\n"
	"|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
}  // namespace

const std::vector<std::string>& benchCsvColumns()
{
	static const std::vector<std::string> cols = {
		"log",			"method",		   "config",	   "odometry",
		"relations",	"missing",		   "trans_mean_m", "trans_std_m",
		"rot_mean_deg", "rot_std_deg",	   "wall_s",	   "scan_median_ms",
		"scan_p95_ms",	"realtime_factor", "peak_rss_mb",  "nodes",
		"edges",		"trans_max_m",	   "rot_max_deg",  "ate_rmse_m",
		"scans",		"status",		   "seed",		   "note"};
	return cols;
}

std::string benchCsv(const std::vector<BenchRow>& rows)
{
	std::ostringstream o;
	const auto& cols = benchCsvColumns();
	for (std::size_t i = 0; i < cols.size(); i++) o << (i ? "," : "") << cols[i];
	o << "\n";
	for (const auto& r : rows)
	{
		o << csvField(r.log) << "," << r.method << "," << csvField(r.config) << ","
		  << (r.odometry ? "on" : "off") << "," << r.relations << "," << r.missing << ","
		  << fmt(r.trans_mean_m, "%.6f") << "," << fmt(r.trans_std_m, "%.6f") << ","
		  << fmt(r.rot_mean_deg, "%.5f") << "," << fmt(r.rot_std_deg, "%.5f") << ","
		  << fmt(r.wall_s, "%.3f") << "," << fmt(r.scan_median_ms, "%.4f") << ","
		  << fmt(r.scan_p95_ms, "%.4f") << "," << fmt(r.realtime_factor, "%.2f") << ","
		  << fmt(r.peak_rss_mb, "%.1f") << "," << opt(r.nodes, "") << "," << opt(r.edges, "") << ","
		  << fmt(r.trans_max_m, "%.6f") << "," << fmt(r.rot_max_deg, "%.5f") << ","
		  << opt(r.ate_rmse_m, "%.6f") << "," << r.scans << "," << csvField(r.status) << ","
		  << opt(r.seed, "") << "," << csvField(r.note) << "\n";
	}
	return o.str();
}

std::vector<double> publishedErrors(const std::string& log)
{
	static const std::map<std::string, std::vector<double>> pub = {
		{"intel", {0.220, 0.070, 0.031, 0.0229}},
		{"aces", {0.173, 0.060, 0.044, 0.0375}},
		{"fr079", {0.258, 0.061, 0.056, 0.0452}}};
	const auto it = pub.find(log);
	return it == pub.end() ? std::vector<double>{} : it->second;
}

std::string benchMarkdown(const std::vector<BenchRow>& rows, const BenchContext& ctx)
{
	std::vector<std::string> logs;
	for (const auto& r : rows)
		if (logs.empty() || logs.back() != r.log) logs.push_back(r.log);
	const std::string icp = firstConfig(rows, "icp-slam");
	std::vector<std::string> gbs = ctx.headline;
	if (gbs.empty() && !firstConfig(rows, "gbaram").empty())
		gbs.push_back(firstConfig(rows, "gbaram"));

	std::ostringstream o;
	o << "# gbaram-bench results\n\n"
	  << "- Date: " << ctx.date << "\n- Machine: " << ctx.machine << "\n- Command: `" << ctx.command
	  << "`\n- Suite: `" << ctx.suite << "`"
	  << (ctx.quick ? " (**--quick**: only the first scans of each log)" : "") << "\n"
	  << "- Runs at a time: " << ctx.jobs << " (each run is one single-threaded process)\n"
	  << "- Errors: Kümmerle et al. 2009 relation metric, mean ± std; `relations` is "
		 "scored/given (a relation is missing when no pose is within 0.05 s).\n"
	  << "- Wall time: the sum of the per-scan processing times (reading the log excluded). "
		 "`wall ÷ ICP`: this row's wall time over ICP-SLAM `"
	  << icp << "` with odometry on, same log, same run. Real time × = data duration / wall.\n"
	  << "- Peak RSS: the maximum resident set of the run's process (wait4 ru_maxrss); it "
		 "includes the log's scans, read once and shared by all runs of the log.\n\n";

	o << headlineMarkdown(rows, gbs);
	o << "\n## Every run\n\n" << kHeader;
	for (const auto& r : rows) o << mdRow(r, find(rows, r.log, "icp-slam", true, icp));

	o << "\n## Published figures (translational error, m; docs/DESIGN.md §6)\n\n"
	  << "| log | scan matching | GMapping | graph mapping | Cartographer |\n"
		 "|---|---|---|---|---|\n";
	for (const auto& log : logs)
	{
		const auto p = publishedErrors(log);
		if (p.empty()) continue;
		o << "| " << log << " | " << fmt(p[0], "%.3f") << " | " << fmt(p[1], "%.3f") << " | "
		  << fmt(p[2], "%.3f") << " | " << fmt(p[3], "%.4f") << " |\n";
	}
	o << "\nCartographer's wall clock vs data duration: Intel 179 s / 2691 s, ACES 41 s / "
		 "1366 s, Freiburg 079 62 s / 1061 s.\n\n"
	  << "Pictures: `<log>-trajectories.png` (every run's path over this plugin's grid) and "
		 "`<log>-error.png` (translational relation error over time).\n";
	return o.str();
}

}  // namespace gbaram_apps
