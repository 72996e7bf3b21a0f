/* gbaram_apps — the headline table of results.md. See BenchHeadline.h. */
#include <gbaram_apps/bench/BenchHeadline.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace gbaram_apps
{
namespace
{
const double kNaN = std::numeric_limits<double>::quiet_NaN();

/** Accumulates one value per run into a SeedStat. */
struct StatSum
{
	double sum = 0, worst = kNaN;
	std::size_t n = 0;
	void add(double v, bool largerIsWorse)
	{
		if (!std::isfinite(v)) return;
		sum += v;
		n++;
		if (!std::isfinite(worst) || (largerIsWorse ? v > worst : v < worst)) worst = v;
	}
	SeedStat stat() const { return {n ? sum / static_cast<double>(n) : kNaN, worst, n}; }
};

struct GroupSums
{
	StatSum trans, rot, ate, wall, rt;
	std::string failures, firstNote;
};

bool sameGroup(const BenchGroup& g, const BenchRow& r)
{
	return g.log == r.log && g.method == r.method && g.config == r.config &&
		g.odometry == r.odometry;
}

std::string fmt(double v, const char* f)
{
	if (!std::isfinite(v)) return "–";
	char b[64];
	std::snprintf(b, sizeof(b), f, v);
	return b;
}

std::string pair(const SeedStat& s, const char* f)
{
	if (!s.count) return "–";
	return fmt(s.mean, f) + " / " + fmt(s.worst, f);
}

std::string ratio(const SeedStat& a, const SeedStat& b)
{
	if (!a.count || !b.count || !(b.mean > 0) || !(b.worst > 0)) return "–";
	return fmt(a.mean / b.mean, "%.2f") + " / " + fmt(a.worst / b.worst, "%.2f");
}

std::string mdText(std::string s)
{
	for (std::size_t i = 0; (i = s.find('|', i)) != std::string::npos; i += 2) s.insert(i, "\\");
	return s;
}

const BenchGroup* bestOf(
	const std::vector<BenchGroup>& gs, const std::string& log, bool odo,
	bool (*wanted)(const BenchGroup&))
{
	const BenchGroup* best = nullptr;
	for (const auto& g : gs)
	{
		if (g.log != log || g.odometry != odo || !wanted(g) || !g.primary().count) continue;
		if (!best || g.primary().mean < best->primary().mean) best = &g;
	}
	return best;
}

bool isPeer(const BenchGroup& g)
{
	return g.method != "gbaram";
}
bool isIcp(const BenchGroup& g)
{
	return g.method == "icp-slam";
}

std::string groupRow(const BenchGroup& g, const BenchGroup* peer, const BenchGroup* icp)
{
	std::ostringstream o;
	o << "| " << g.log << " | " << g.method << " | " << g.config << " | "
	  << (g.odometry ? "on" : "off") << " | " << g.ok << "/" << g.runs << " | "
	  << pair(g.trans_m, "%.4f") << " | "
	  << (peer ? ratio(g.primary(), peer->primary()) : std::string("–")) << " | "
	  << pair(g.rot_deg, "%.3f") << " | " << pair(g.ate_m, "%.4f") << " | "
	  << pair(g.wall_s, "%.1f") << " | " << (icp ? ratio(g.wall_s, icp->wall_s) : "–") << " | "
	  << pair(g.realtime, "%.0f") << " | " << mdText(g.note) << " |\n";
	return o.str();
}

const char* kHeader =
	"| log | method | config | odometry | seeds ok | trans. error mean / worst (m) "
	"| ÷ peer mean / worst | rot. error mean / worst (deg) | ATE rmse mean / worst (m) "
	"| wall mean / worst (s) | wall ÷ ICP mean / worst | real time × mean / worst | note |\n"
	"|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
}  // namespace

std::vector<BenchGroup> groupBySeeds(const std::vector<BenchRow>& rows)
{
	std::vector<BenchGroup> groups;
	std::vector<GroupSums> sums;
	for (const auto& r : rows)
	{
		auto it = std::find_if(
			groups.begin(), groups.end(), [&](const BenchGroup& g) { return sameGroup(g, r); });
		if (it == groups.end())
		{
			groups.push_back({r.log, r.method, r.config, r.odometry, 0, 0, {}, {}, {}, {}, {}, {}});
			sums.emplace_back();
			it = groups.end() - 1;
		}
		auto& s = sums[static_cast<std::size_t>(it - groups.begin())];
		it->runs++;
		if (r.status != "ok")
		{
			s.failures += std::string(s.failures.empty() ? "" : "; ") +
				(r.seed ? "seed " + std::to_string(*r.seed) + ": " : std::string()) + r.status;
			continue;
		}
		it->ok++;
		if (s.firstNote.empty()) s.firstNote = r.note;
		s.trans.add(r.trans_mean_m, true);
		s.rot.add(r.rot_mean_deg, true);
		if (r.ate_rmse_m) s.ate.add(*r.ate_rmse_m, true);
		s.wall.add(r.wall_s, true);
		s.rt.add(r.realtime_factor, false);
	}
	for (std::size_t i = 0; i < groups.size(); i++)
	{
		auto& g = groups[i];
		const auto& s = sums[i];
		g.trans_m = s.trans.stat();
		g.rot_deg = s.rot.stat();
		g.ate_m = s.ate.stat();
		g.wall_s = s.wall.stat();
		g.realtime = s.rt.stat();
		g.note = s.failures.empty() ? s.firstNote : s.failures;
	}
	return groups;
}

std::string headlineMarkdown(
	const std::vector<BenchRow>& rows, const std::vector<std::string>& gbaramConfigs)
{
	const auto groups = groupBySeeds(rows);
	std::vector<std::string> logs;
	for (const auto& g : groups)
		if (std::find(logs.begin(), logs.end(), g.log) == logs.end()) logs.push_back(g.log);
	std::string firstIcp;
	for (const auto& g : groups)
		if (g.method == "icp-slam" && firstIcp.empty()) firstIcp = g.config;

	std::ostringstream o, peers;
	for (const auto& log : logs)
	{
		const BenchGroup* peer = bestOf(groups, log, true, isPeer);
		const BenchGroup* icp = nullptr;
		for (const auto& g : groups)
			if (!icp && g.log == log && isIcp(g) && g.config == firstIcp && g.odometry) icp = &g;
		peers << "\n- " << log << ": "
			  << (peer ? peer->method + " `" + peer->config + "` with odometry"
					   : std::string("none finished"));
		for (const auto& name : gbaramConfigs)
			for (bool odo : {false, true})
				for (const auto& g : groups)
					if (g.log == log && g.method == "gbaram" && g.config == name &&
						g.odometry == odo)
						o << groupRow(g, peer, icp);
		for (bool odo : {false, true})
			if (const BenchGroup* g = bestOf(groups, log, odo, isIcp)) o << groupRow(*g, peer, icp);
		for (const auto& g : groups)
			if (g.log == log && g.method == "rbpf-slam") o << groupRow(g, peer, icp);
	}

	std::string gbList;
	for (const auto& g : gbaramConfigs) gbList += (gbList.empty() ? "`" : ", `") + g + "`";
	if (gbList.empty()) gbList = "(none run)";
	return "## Headline: one row per log × method × configuration × odometry\n\n"
		   "This plugin with its " +
		gbList +
		" configuration; ICP-SLAM with its most accurate configuration for that log and "
		"odometry mode; every rbpf-slam configuration (with odometry). Each cell is the mean "
		"over the seeds / the worst seed (largest error and wall time, smallest real-time "
		"factor), over the runs that finished (`seeds ok`; the note says why the others did "
		"not). `÷ peer` divides the mean (worst) error — translational, or ATE when the log "
		"has no relations — by the mean (worst) error of the log's most accurate peer with "
		"odometry, measured in the same run:" +
		peers.str() + "\n\n`wall ÷ ICP` divides the mean (worst) wall time by that of ICP-SLAM `" +
		firstIcp + "` with odometry on, same log.\n\n" + kHeader + o.str();
}

}  // namespace gbaram_apps
