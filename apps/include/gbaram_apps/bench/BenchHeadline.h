/* gbaram_apps — the headline of gbaram-bench's results.md: the runs of one
 * log x method x configuration x odometry mode (one per seed) summed up as
 * the mean and the worst seed, and the ratios against the peers measured in
 * the same run. */
#pragma once

#include <gbaram_apps/bench/BenchReport.h>

#include <cstddef>
#include <string>
#include <vector>

namespace gbaram_apps
{
/** The mean and the worst over a group's finished runs (NaN when none has
 * the value). Worst is the largest value for errors and times, the
 * smallest for the real-time factor. */
struct SeedStat
{
	double mean, worst;
	std::size_t count = 0;	//!< runs that have the value
};

/** The runs of one log x method x config x odometry mode. */
struct BenchGroup
{
	std::string log, method, config;
	bool odometry = false;
	std::size_t runs = 0, ok = 0;  //!< runs in the group; of them, status ok
	SeedStat trans_m, rot_deg, ate_m, wall_s, realtime;
	/** Why runs failed ("seed 3: timeout after 600 s"), else the first
	 * run's note. */
	std::string note;
	/** The error groups are ranked and divided by: trans_m when the log has
	 * relations, else ate_m. */
	const SeedStat& primary() const { return trans_m.count ? trans_m : ate_m; }
};

/** Groups `rows` (in the order each group first appears) and sums up each
 * group's runs that ended ok. */
std::vector<BenchGroup> groupBySeeds(const std::vector<BenchRow>& rows);

/** The headline section of results.md (a "## Headline" heading, its
 * explanation and the table): for each log, this plugin's `gbaramConfigs`
 * in each odometry mode, ICP-SLAM's most accurate configuration in each
 * mode, and every rbpf-slam configuration. `÷ peer` divides the mean
 * (worst) error by the mean (worst) error of the log's most accurate peer
 * with odometry (icp-slam or rbpf-slam); `wall ÷ ICP` divides the mean
 * (worst) wall time by that of the first ICP-SLAM configuration with
 * odometry on. */
std::string headlineMarkdown(
	const std::vector<BenchRow>& rows, const std::vector<std::string>& gbaramConfigs);

}  // namespace gbaram_apps
