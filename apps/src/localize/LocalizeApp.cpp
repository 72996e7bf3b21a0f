/* gbaram_apps — gbaram-localize. See LocalizeApp.h. */
#include <gbaram_apps/io/OutputFolder.h>
#include <gbaram_apps/io/ScanSource.h>
#include <gbaram_apps/localize/LocalizeApp.h>
#include <gbaram_apps/run/CliOptions.h>
#include <gbaram_apps/run/LocalizationConfig.h>
#include <gbaram_apps/run/Progress.h>
#include <gbaram_apps/run/StopSignals.h>
#include <mrpt/system/datetime.h>

#include <chrono>
#include <filesystem>
#include <stdexcept>

namespace gbaram_apps
{
namespace fs = std::filesystem;

namespace
{
AppHelp localizeHelp()
{
	AppHelp h;
	h.synopsis =
		"gbaram-localize [--out DIR] [--seed N] [--odometry on|off] [--initial-pose X,Y,DEG]\n"
		"                CONFIG.ini MAPDIR DATASET";
	h.description =
		"Localization on a hybrid map written by gbaram-slam (MAPDIR, never modified):\n"
		"the SSGA tracks each scan on the saved grid; without --initial-pose, and\n"
		"whenever the track is lost, a global search (places ranked by the ARAM's\n"
		"laser channel, the SSGA around each) finds the robot, and a fix is declared\n"
		"only once the next scans agree with it.";
	h.footer = R"(CONFIG.ini: the sections of gbaram-slam (the [ARAM] channels must be those
the map was made with) and [LOCALIZATION] (global search, lost track).
MAPDIR needs grid.gridmap.gz, topology.graphml, trajectory.txt and
map.simplemap; the dataset's laser must have the map's beam count and field
of view.
Writes into DIR (default ./gbaram_localize), each file atomically:
trajectory.txt (timestamp x y theta place, one line per posed scan; scans
before a fix have none), localization.json and trajectory.png.
Exit code: 0 done, 1 bad input, 2 bad command line, 130 interrupted.)";
	return h;
}

}  // namespace

LocalizeApp::LocalizeApp() : AppBase("gbaram-localize", localizeHelp()) {}

void LocalizeApp::addOptions(CLI::App& cli)
{
	auto& a = args_;
	addConfigOptions(cli, a.config_file, a.out_dir, a.overrides, "gbaram_localize");
	cli.add_option("MAPDIR", a.map_dir, "map folder written by gbaram-slam (read only)")
		->required()
		->type_name("");
	cli.add_option("DATASET", a.dataset, ".rawlog, .clf or .clf.gz")->required()->type_name("");
	addOnOffOption(
		cli, "--odometry", a.overrides.odometry,
		"use the log's odometry as motion prior (default: [GBARAM]\nuse_odometry, off)");
	addParsedOption(
		cli, "--initial-pose", a.initial_pose, "X,Y,DEG",
		"the robot's pose at the first scan, in the map's frame\n"
		"(default: found by the global search)",
		[](const std::string& v) { return parsePoseArg(v, "--initial-pose"); });
	addLogOptions(cli, a.quiet, nullptr, "no progress line (warnings only)");
}

void LocalizeApp::configure()
{
	const std::string& cfg = args_.config_file;
	params_ = readConfig(cfg, args_.overrides, localizationKnownKeys());
	loc_opts_ = loadLocalizationOptions(ini_, cfg);
	out_dir_ = outputDir(args_.out_dir, "gbaram_localize");
	map_ = loadSavedMap(args_.map_dir);
	std::error_code ec;
	if (fs::exists(out_dir_, ec) && fs::equivalent(out_dir_, args_.map_dir, ec))
		throw UsageError("--out: '" + out_dir_ + "' is the map folder, which is never written");
	if (const auto& p = args_.initial_pose; p)
	{
		const auto& g = map_.hybrid.grid;
		if (p->x < g.getXMin() || p->x > g.getXMax() || p->y < g.getYMin() || p->y > g.getYMax())
			throw UsageError(
				"--initial-pose: (" + std::to_string(p->x) + ", " + std::to_string(p->y) +
				") is outside the map of " + args_.map_dir + " (x " + std::to_string(g.getXMin()) +
				".." + std::to_string(g.getXMax()) + ", y " + std::to_string(g.getYMin()) + ".." +
				std::to_string(g.getYMax()) + ")");
	}
	builder_ = makeBuilder(params_);
	builder_->setLocalizationOptions(loc_opts_);
	loadIntoBuilder(map_, *builder_, /*continueMapping=*/false);
	if (args_.initial_pose) builder_->relocalize(*args_.initial_pose);
}

void LocalizeApp::processScans(ScanSource& source)
{
	StopSignals stopSignals;
	Progress progress(source.sizeHint(), !args_.quiet);
	ScanRecord rec;
	std::size_t read = 0;
	std::optional<double> first, last;
	while (!stopRequested() && source.next(rec))
	{
		if (read++ == 0) checkSameLaser(map_, *rec.scan, rec.where);
		builder_->processScan(*rec.scan, rec.odometry);
		const double t = mrpt::Clock::toDouble(rec.scan->timestamp);
		if (!first) first = t;
		last = t;
		progress.update(read, builder_->isLocalized() ? "localized" : "searching");
	}
	progress.finish(read);
	report_.scans = builder_->scansProcessed();
	report_.data_s = first ? *last - *first : 0;
}

int LocalizeApp::run()
{
	auto source = openScanSource(args_.dataset, params_.builder.sensor_label);
	MRPT_LOG_INFO_STREAM("Input: " << source->describe());
	checkOutputFolder(out_dir_);
	const auto start = std::chrono::steady_clock::now();
	processScans(*source);
	report_.wall_s =
		std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
	if (report_.scans == 0) throw std::runtime_error(args_.dataset + ": no laser scans to process");
	writeOutputs();
	return stopRequested() ? kExitInterrupted : kExitOk;
}

}  // namespace gbaram_apps
