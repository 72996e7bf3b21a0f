#include <gbaram_apps/io/RawlogOut.h>
#include <gbaram_apps/io/ScanSource.h>
#include <gbaram_apps/run/CliOptions.h>
#include <gbaram_apps/run/GbaramConfig.h>
#include <gbaram_apps/run/LocalizationConfig.h>
#include <gbaram_apps/run/Progress.h>
#include <gbaram_apps/run/RunReport.h>
#include <gbaram_apps/run/SlamApp.h>
#include <gbaram_apps/run/StopSignals.h>
#include <mrpt/system/datetime.h>
#include <mrpt_gbaram/OptionRead.h>

#include <cctype>
#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace gbaram_apps
{
namespace fs = std::filesystem;

namespace
{
std::string lowerCase(std::string s)
{
	for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
	return s;
}

AppHelp slamHelp()
{
	AppHelp h;
	h.synopsis = "gbaram-slam [options] CONFIG.ini [DATASET]";
	h.description =
		"Odometry-free laser SLAM with a steady-state genetic algorithm (SSGA) on an\n"
		"MRPT occupancy grid, and a topological map of places (Genetic Bayesian ARAM).";
	h.footer = R"(CONFIG.ini sections: [MappingApplication] (rawlog_file, rawlog_offset,
max_scans, logOutput_dir, insertionLinDistance, insertionAngDistance, and
icp-slam's occupancyGrid_count, SAVE_3D_SCENE, matchAgainstTheGrid),
[MappingApplication_occupancyGrid_00_creationOpts] (resolution),
[MappingApplication_occupancyGrid_00_insertOpts] (maxDistanceInsertion,
maxOccupancyUpdateCertainty), [GBARAM] [GRID] [SSGA] [MATCHER]
[LOOP_CLOSURE] [TOPOLOGY] [ARAM]. An icp-slam INI runs as it is: the keys
that have no meaning here ([ICP], display and logging keys, other maps)
are named in one warning. See config/gbaram-slam.ini (defaults, every key
commented), config/gbaram-slam-loops.ini (with loop closure) and
config/paper.ini. An unknown key is warned about and ignored.

Writes into DIR, each file atomically: trajectory.txt (timestamp x y theta
place, one line per scan), grid.gridmap.gz (MRPT COccupancyGridMap2D),
topology.graphml, topology.dot, hybrid.png, map.simplemap (keyframes, MRPT
CSimpleMap), grid.png, trajectory.png, map.pgm + map.yaml (ROS map_server),
trajectory.tum (TUM RGB-D, for evo), map.3Dscene (SceneViewer3D), config.ini
(the configuration used) and summary.json.
Exit code: 0 done, 1 bad input, 2 bad command line, 130 interrupted
(Ctrl-C or SIGTERM; the outputs for the scans done are still written).)";
	return h;
}
}  // namespace

SlamApp::SlamApp() : AppBase("gbaram-slam", slamHelp()) {}

void SlamApp::addOptions(CLI::App& cli)
{
	auto& a = args_;
	addConfigOptions(cli, a.config_file, a.out_dir, a.overrides, "gbaram_out");
	cli.add_option(
		   "DATASET", a.dataset,
		   ".rawlog (either MRPT format), .clf or .clf.gz (CARMEN);\n"
		   "overrides [MappingApplication] rawlog_file")
		->type_name("");
	addOnOffOption(
		cli, "--odometry", a.overrides.odometry,
		"use the log's odometry as motion prior (default: [GBARAM]\n"
		"use_odometry, off)");
	addUnsignedOption(cli, "--max-scans", a.max_scans, "stop after N scans");
	addTextOption(
		cli, "--out-rawlog", a.out_rawlog, "FILE",
		"also write the input back as an MRPT rawlog, each scan with\n"
		"its pose (CObservationRobotPose, label GBARAM)");
	addTextOption(
		cli, "--continue", a.continue_dir, "MAPDIR",
		"continue the map gbaram-slam wrote in MAPDIR (read only): localize\n"
		"globally in it, then map on; DIR gets the merged map");
	addLogOptions(cli, a.quiet, &a.verbose, "no progress line, no option dump (warnings only)");
}

void SlamApp::configure()
{
	const std::string& cfg = args_.config_file;
	params_ = readConfig(cfg, args_.overrides, localizationKnownKeys());

	const std::string app = "MappingApplication";
	try
	{
		rawlog_offset_ = mrpt_gbaram::options::readWhole(ini_, app, "rawlog_offset", 0);
		const std::size_t maxScans = mrpt_gbaram::options::readWhole(ini_, app, "max_scans", 0);
		max_scans_ = args_.max_scans ? *args_.max_scans : maxScans;
	}
	catch (const std::invalid_argument& e)
	{
		throw std::runtime_error(cfg + ": " + e.what());
	}

	dataset_ = args_.dataset;
	if (dataset_.empty())
	{
		dataset_ = ini_.read_string(app, "rawlog_file", "");
		if (dataset_.empty())
			throw std::runtime_error(
				cfg + ": no DATASET given and [MappingApplication] rawlog_file is empty");
		// Relative paths in the INI are relative to the INI's folder.
		const fs::path p(dataset_);
		if (p.is_relative())
		{
			const fs::path beside = fs::path(cfg).parent_path() / p;
			if (fs::exists(beside)) dataset_ = beside.string();
		}
	}
	out_dir_ = outputDir(args_.out_dir, "gbaram_out");
	// Refused now rather than after the whole run.
	if (!args_.out_rawlog.empty())
	{
		checkWritable(args_.out_rawlog, out_dir_);
		std::error_code ec;
		if (fs::equivalent(args_.out_rawlog, dataset_, ec))
			throw std::runtime_error(
				"cannot write '" + args_.out_rawlog + "': it is the input log");
	}
	builder_ = makeBuilder(params_);
	// The search after a gap in the scans ([GBARAM] relocalize_after_gap_s).
	builder_->setLocalizationOptions(loadLocalizationOptions(ini_, cfg));
	if (!args_.continue_dir.empty()) loadContinuedMap();
}

SlamApp::ScanTimes SlamApp::processScans(ScanSource& source)
{
	using clock = std::chrono::steady_clock;
	StopSignals stopSignals;
	Progress progress(source.sizeHint(), !args_.quiet);
	ScanTimes times;
	ScanRecord rec;
	std::size_t read = 0;
	while (!stopRequested() && source.next(rec))
	{
		if (read++ < rawlog_offset_) continue;
		if (saved_ && times.ms.empty()) checkContinuedScan(rec);
		const auto t0 = clock::now();
		try
		{
			builder_->processScan(*rec.scan, rec.odometry);
		}
		catch (const mrpt_gbaram::GridMapper::MemoryLimitExceeded& e)
		{
			times.stopped = rec.where + ": " + e.what();
			break;
		}
		times.ms.push_back(std::chrono::duration<double, std::milli>(clock::now() - t0).count());
		const double t = mrpt::Clock::toDouble(rec.scan->timestamp);
		if (times.ms.size() == 1) times.first = t;
		times.last = t;
		progress.update(read, "places " + std::to_string(builder_->places().aram().size()));
		if (max_scans_ && times.ms.size() >= max_scans_) break;
	}
	progress.finish(read);
	return times;
}

std::string SlamApp::usedConfig() const
{
	mrpt::config::CConfigFileMemory used;
	params_.saveToConfigFile(used);
	const std::string app = "MappingApplication";
	// Everything needed to replay the run with `gbaram-slam DIR/config.ini`:
	// the input (absolute), the offset, --max-scans and, in [GBARAM], --seed
	// and --odometry.
	used.write(app, "rawlog_file", fs::absolute(dataset_).string());
	used.write(app, "rawlog_offset", static_cast<uint64_t>(rawlog_offset_));
	used.write(app, "max_scans", static_cast<uint64_t>(max_scans_));
	used.write(app, "logOutput_dir", out_dir_);
	// A value is written as it was given (the dump prints 6 decimals), so
	// that the replay reads exactly the same number.
	IniValues given;
	for (const auto& sec : mrpt_gbaram::TGBARAMParams::sectionNames())
	{
		std::vector<std::string> keys;
		ini_.getAllKeys(sec, keys);
		for (const auto& k : keys)
		{
			const std::string text = ini_.read_string(sec, k, "");
			if (!text.empty() && text.rfind("//", 0) != 0) given[{sec, lowerCase(k)}] = text;
		}
	}
	for (const auto& v : icp_values_) given[{v.section, lowerCase(v.key)}] = v.text;
	if (args_.overrides.seed) given.erase({"GBARAM", "seed"});
	if (args_.overrides.odometry) given.erase({"GBARAM", "use_odometry"});
	return replaceIniValues(used.getContent(), given);
}

int SlamApp::run()
{
	auto source = openScanSource(dataset_, params_.builder.sensor_label);
	MRPT_LOG_INFO_STREAM("Input: " << source->describe());
	checkOutputFolder(out_dir_);  // before the first scan, not after the run
	if (!args_.quiet) builder_->logOptions();

	const auto start = std::chrono::steady_clock::now();
	const ScanTimes times = processScans(*source);
	const double wall =
		std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

	auto& s = summary_;
	s = summarizeRun(*builder_, times.ms, times.last - times.first, wall);
	s.input = dataset_;
	s.config_file = args_.config_file;
	s.truncated = source->stats().truncated;
	s.interrupted = stopRequested();
	s.warnings = configWarnings();
	for (const auto& w : source->stats().warnings) s.warnings.push_back(w);
	for (const auto& w : source->stats().warnings) MRPT_LOG_WARN(w);
	if (s.scans == 0) throw std::runtime_error(dataset_ + ": no laser scans to process");

	if (!times.stopped.empty()) s.warnings.push_back("stopped: " + times.stopped);
	written_ = writeMapFolder(out_dir_, *builder_, s, usedConfig());
	if (!args_.out_rawlog.empty())
	{
		const EstimatedPoses poses{builder_->trajectory(), builder_->scanCovariances()};
		writeRawlogWithPoses(
			args_.out_rawlog, dataset_, builder_->sensorLabel(), rawlog_offset_, poses);
		written_.push_back(args_.out_rawlog);
	}
	printSummary(slamSummaryText(name(), s, builder_->currentPose(), out_dir_));
	if (!times.stopped.empty())
		throw std::runtime_error(
			times.stopped + "; stopped there (outputs written for the scans before)");
	return s.interrupted ? kExitInterrupted : kExitOk;
}

}  // namespace gbaram_apps
