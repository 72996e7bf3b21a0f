/* gbaram_apps — a gbaram-bench suite: which logs to run, which
 * configurations of this plugin, which peers (MRPT's ICP-SLAM and RBPF
 * grid mapping), with and without odometry, with which GA seeds. An INI
 * file (see config/bench-radish.ini):
 *
 *   [BENCH]
 *   logs     = intel aces        ; each has a section [LOG_<name>]
 *   gbaram   = default paper     ; each has a section [GBARAM_<name>]
 *   headline = default           ; gbaram configs in the headline table
 *                                ; (default: the first)
 *   icp_slam = classic gridmatch ; each has a section [ICP_<name>]
 *   rbpf_slam = optimal icp      ; each has a section [RBPF_<name>]
 *   odometry = off on            ; the odometry modes to run (RBPF: on only)
 *   seeds = 1 2 3 4 5            ; each gbaram and rbpf-slam run once per seed
 *                                ; (the old `seed = N` means `seeds = N`)
 *   jobs = 2                     ; runs at a time (one process each)
 *   quick_max_scans = 1500       ; scans per log with --quick
 *   run_timeout_s = 1200         ; a gbaram run still going after this is killed
 *   peer_timeout_s = 1200        ; the same for a peer run (default: run_timeout_s)
 *
 *   [LOG_intel]
 *   file = ../datasets/radish/intel.clf.gz   ; rawlog or CARMEN log
 *   relations = ../datasets/radish/intel.relations   ; and/or
 *   ground_truth = simul.rawlog.GT.txt                 ; t x y phi per line
 *   sensor_label =               ; laser label in rawlogs (empty: first)
 *
 *   [GBARAM_default]
 *   config = gbaram-slam.ini     ; a gbaram-slam INI
 *   [ICP_classic]
 *   config = /usr/share/mrpt/config_files/icp-slam/icp-slam_demo_classic.ini
 *   [RBPF_optimal]
 *   config = /usr/share/mrpt/config_files/rbpf-slam/gridmapping_optimal_sampling.ini
 *
 * Relative paths are relative to the suite file's folder. */
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace gbaram_apps
{
struct BenchLog
{
	std::string name, file, relations, ground_truth, sensor_label;
};

/** One configuration of one method: `method` is "gbaram", "icp-slam" or
 * "rbpf-slam". */
struct BenchMethodConfig
{
	std::string method, name, file;
};

struct BenchSuite
{
	std::string file;  //!< the suite INI itself
	std::vector<BenchLog> logs;
	std::vector<BenchMethodConfig> configs;	 //!< gbaram ones first
	std::vector<bool> odometry;	 //!< modes, in the order given
	std::vector<std::string> headline;	//!< gbaram configs of the headline table
	std::vector<uint64_t> seeds = {1};	//!< gbaram and rbpf-slam runs: one per seed
	unsigned jobs = 1;
	std::size_t quick_max_scans = 1500;
	double run_timeout_s = 1200;  //!< gbaram runs
	double peer_timeout_s = 1200;  //!< icp-slam and rbpf-slam runs
};

/** Whether runs of `method` take a seed (one run per seed of the suite):
 * gbaram (the GA) and rbpf-slam (the particle filter's random numbers);
 * ICP-SLAM is deterministic and runs once. */
bool methodTakesSeed(const std::string& method);

/** Reads and checks a suite: every section and key named in [BENCH]
 * present, every file readable, each log with relations or ground truth,
 * seeds whole numbers 0..2^32-1, each listed once (`seed` and `seeds` not
 * both).
 * Throws std::runtime_error "<suite>: [<section>] <key>: <what>". */
BenchSuite loadBenchSuite(const std::string& path);

}  // namespace gbaram_apps
