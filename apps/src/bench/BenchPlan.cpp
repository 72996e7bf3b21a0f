/* gbaram_apps — the runs of a log and their scheduling. See BenchPlan.h. */
#include <gbaram_apps/bench/BenchPlan.h>
#include <gbaram_apps/run/StopSignals.h>

#include <chrono>
#include <cstdio>
#include <thread>
#include <utility>

namespace gbaram_apps
{
std::vector<PlannedRun> planRuns(
	const BenchSuite& suite, const std::string& outDir, const BenchLog& log)
{
	std::vector<PlannedRun> plan;
	for (const auto& c : suite.configs)
	{
		const bool rbpf = c.method == "rbpf-slam";
		const auto modes = rbpf ? std::vector<bool>{true} : suite.odometry;
		std::vector<std::optional<uint64_t>> seeds = {std::nullopt};
		if (methodTakesSeed(c.method)) seeds.assign(suite.seeds.begin(), suite.seeds.end());
		for (bool odo : modes)
			for (const auto& seed : seeds)
			{
				PlannedRun p;
				p.config = c;
				p.odometry = odo;
				p.seed = seed;
				p.timeout_s = c.method == "gbaram" ? suite.run_timeout_s : suite.peer_timeout_s;
				const std::string odoStr = odo ? "on" : "off";
				const std::string seedStr = seed ? std::to_string(*seed) : "";
				p.label = c.method + " " + c.name + " odo " + odoStr +
					(seed ? " seed " + seedStr : std::string());
				p.dir = outDir + "/runs/" + log.name + "_" + c.method + "_" + c.name + "_odo-" +
					odoStr + (seed ? "_seed-" + seedStr : std::string());
				plan.push_back(p);
			}
	}
	return plan;
}

bool runPlanned(
	const std::vector<ScanRecord>& scans, const std::vector<PlannedRun>& plan,
	const BenchSuite& suite, const std::string& logName,
	const std::function<void(std::size_t, BenchChildResult&&)>& finished)
{
	std::vector<std::pair<std::size_t, BenchChild>> active;
	std::size_t next = 0, done = 0;
	double lastBeat = steadySeconds();
	while (done < plan.size())
	{
		if (StopSignals::requested())
		{
			for (auto& [i, ch] : active) killBenchChild(ch);
			return false;
		}
		while (next < plan.size() && active.size() < suite.jobs)
		{
			BenchRunSpec spec{
				plan[next].config.method, plan[next].config.file, plan[next].odometry,
				plan[next].seed.value_or(1)};
			active.emplace_back(next, startBenchChild(scans, spec, plan[next].dir));
			next++;
		}
		for (auto it = active.begin(); it != active.end();)
		{
			auto res = pollBenchChild(it->second, plan[it->first].timeout_s);
			if (!res)
			{
				++it;
				continue;
			}
			done++;
			finished(it->first, std::move(*res));
			it = active.erase(it);
		}
		if (steadySeconds() - lastBeat > 30)
		{
			lastBeat = steadySeconds();
			for (const auto& [i, ch] : active)
				std::fprintf(
					stderr, "   ... %s %s running for %.0f s\n", logName.c_str(),
					plan[i].label.c_str(), lastBeat - ch.started_s);
		}
		std::this_thread::sleep_for(std::chrono::milliseconds(20));
	}
	return true;
}

}  // namespace gbaram_apps
