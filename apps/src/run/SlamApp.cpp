#include <gbaram_apps/run/ArgParse.h>
#include <gbaram_apps/run/GbaramConfig.h>
#include <gbaram_apps/run/Percentile.h>
#include <gbaram_apps/run/Progress.h>
#include <gbaram_apps/run/StopSignals.h>
#include <gbaram_apps/io/ScanSource.h>
#include <gbaram_apps/run/SlamApp.h>
#include <mrpt/system/datetime.h>
#include <mrpt_gbaram/version.h>

#include <algorithm>
#include <optional>
#include <atomic>
#include <cctype>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace gbaram_apps
{
namespace fs = std::filesystem;

namespace
{

std::string lower(std::string s)
{
	std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) {
		return static_cast<char>(std::tolower(c));
	});
	return s;
}

// [MappingApplication] keys this app uses.
const std::set<std::string> kAppKeys = {
	"rawlog_file", "rawlog_offset", "logoutput_dir", "insertionlindistance",
	"insertionangdistance", "max_scans"};
// icp-slam keys accepted for compatibility, with no meaning here.
const std::set<std::string> kIcpSlamKeys = {
	"log_frequency", "save_3d_scene", "save_pose_log", "camera_3dscene_follows_robot",
	"show_progress_3d_real_time", "show_progress_3d_real_time_delay_ms",
	"show_laser_scans_3d", "localizationlindistance", "localizationangdistance",
	"minicpgoodnesstoaccept", "matchagainstthegrid", "occupancygrid_count",
	"gasgrid_count", "landmarksmap_count", "beaconmap_count", "pointsmap_count",
	"likelihoodmapselection"};
}  // namespace

std::string slamUsage()
{
	return R"(Usage: gbaram-slam [options] CONFIG.ini [DATASET]

Odometry-free laser SLAM with a steady-state genetic algorithm (SSGA) on an
MRPT occupancy grid (Genetic Bayesian ARAM, metric layer).

  CONFIG.ini         INI file: [MappingApplication] (as icp-slam) and the
                     [GBARAM] [GRID] [SSGA] [MATCHER] sections. See
                     config/gbaram-slam.ini (defaults) and config/paper.ini.
  DATASET            .rawlog (either MRPT format), .clf or .clf.gz (CARMEN);
                     overrides [MappingApplication] rawlog_file.

Options:
  --out DIR          output folder (default: [MappingApplication]
                     logOutput_dir, else ./gbaram_out)
  --seed N           random seed (overrides [GBARAM] seed); same seed, same map
  --odometry on|off  use the log's odometry as motion prior (default: off,
                     or [GBARAM] use_odometry)
  --max-scans N      stop after N scans
  --quiet            no progress line, no option dump
  --verbose          log every scan's match (score, evaluations)
  --version          print the version
  -h, --help         this text

Writes DIR/trajectory.txt (timestamp x y theta, one line per scan),
grid.gridmap.gz (MRPT COccupancyGridMap2D), grid.png, trajectory.png,
map.simplemap (keyframes, MRPT CSimpleMap), summary.json and config.ini.
Exit code: 0 done, 1 bad input, 130 interrupted (outputs still written).
)";
}

SlamAppArgs parseSlamArgs(int argc, const char* const* argv)
{
	SlamAppArgs a;
	std::vector<std::string> pos;
	for (int i = 1; i < argc; i++)
	{
		const std::string s = argv[i];
		auto value = [&](const std::string& opt) -> std::string {
			if (i + 1 >= argc) throw std::invalid_argument(opt + " needs a value");
			return argv[++i];
		};
		if (s == "-h" || s == "--help")
			a.help = true;
		else if (s == "--version")
			a.version = true;
		else if (s == "--quiet" || s == "-q")
			a.quiet = true;
		else if (s == "--verbose" || s == "-v")
			a.verbose = true;
		else if (s == "--out")
			a.out_dir = value(s);
		else if (s == "--seed")
			a.seed = parseUnsignedArg(value(s), s);
		else if (s == "--odometry")
			a.odometry = parseOnOffArg(value(s), s);
		else if (s == "--max-scans")
			a.max_scans = parseUnsignedArg(value(s), s);
		else if (!s.empty() && s[0] == '-')
			throw std::invalid_argument("unknown option '" + s + "' (see --help)");
		else
			pos.push_back(s);
	}
	if (a.help || a.version) return a;
	if (pos.empty()) throw std::invalid_argument("missing CONFIG.ini (see --help)");
	if (pos.size() > 2) throw std::invalid_argument("too many arguments (see --help)");
	a.config_file = pos[0];
	if (pos.size() == 2) a.dataset = pos[1];
	return a;
}

namespace
{
std::vector<std::string> keysOf(const mrpt::config::CConfigFileBase& c, const std::string& sec)
{
	std::vector<std::string> keys;
	c.getAllKeys(sec, keys);
	return keys;
}
}  // namespace

std::vector<std::string> warnUnknownKeys(
	const mrpt::config::CConfigFileBase& ini, const std::string& iniName)
{
	std::vector<std::string> warnings;
	mrpt::config::CConfigFileMemory defaults;
	mrpt_gbaram::TGBARAMParams().saveToConfigFile(defaults);
	for (const auto& sec : mrpt_gbaram::TGBARAMParams::sectionNames())
	{
		std::set<std::string> known;
		for (const auto& k : keysOf(defaults, sec)) known.insert(lower(k.substr(0, k.find_last_not_of(" \t") + 1)));
		for (const auto& k : keysOf(ini, sec))
			if (!known.count(lower(k)))
				warnings.push_back(
					iniName + ": [" + sec + "] unknown key '" + k + "' (ignored)");
	}
	for (const auto& k : keysOf(ini, "MappingApplication"))
	{
		const auto lk = lower(k);
		if (kAppKeys.count(lk) || kIcpSlamKeys.count(lk)) continue;
		warnings.push_back(
			iniName + ": [MappingApplication] unknown key '" + k + "' (ignored)");
	}
	return warnings;
}

SlamApp::SlamApp() : mrpt::system::COutputLogger("gbaram-slam") {}

bool SlamApp::initialize(int argc, const char* const* argv)
{
	try
	{
		args_ = parseSlamArgs(argc, argv);
	}
	catch (const std::invalid_argument& e)
	{
		throw std::runtime_error(std::string("gbaram-slam: ") + e.what());
	}
	if (args_.help)
	{
		std::cout << slamUsage();
		return false;
	}
	if (args_.version)
	{
		std::cout << "gbaram-slam " << MRPT_GBARAM_VERSION << "\n";
		return false;
	}
	if (args_.quiet) setMinLoggingLevel(mrpt::system::LVL_WARN);
	if (args_.verbose) setMinLoggingLevel(mrpt::system::LVL_DEBUG);
	loadConfig();
	return true;
}

void SlamApp::loadConfig()
{
	const std::string& cfg = args_.config_file;
	readIniFile(cfg, ini_);

	config_warnings_ = warnUnknownKeys(ini_, cfg);
	for (const auto& w : config_warnings_) MRPT_LOG_WARN(w);

	params_ = loadGbaramParams(ini_, cfg);
	auto& b = params_.builder;
	if (args_.seed) b.seed = *args_.seed;
	if (args_.odometry) b.use_odometry = *args_.odometry;
	validateGbaramParams(params_, cfg);

	const std::string app = "MappingApplication";
	const long offset = ini_.read_int(app, "rawlog_offset", 0);
	if (offset < 0)
		throw std::runtime_error(cfg + ": [MappingApplication] rawlog_offset: must be >= 0");
	rawlog_offset_ = static_cast<std::size_t>(offset);
	const long maxScans = ini_.read_int(app, "max_scans", 0);
	if (maxScans < 0)
		throw std::runtime_error(cfg + ": [MappingApplication] max_scans: must be >= 0");
	max_scans_ = args_.max_scans ? *args_.max_scans : static_cast<std::size_t>(maxScans);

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
	out_dir_ = args_.out_dir;
	if (out_dir_.empty()) out_dir_ = ini_.read_string(app, "logOutput_dir", "gbaram_out");

	builder_ = std::make_unique<mrpt_gbaram::CMetricMapBuilderGBARAM>(params_);
	builder_->setMinLoggingLevel(getMinLoggingLevel());
}

int SlamApp::run()
{
	using clock = std::chrono::steady_clock;
	auto source = openScanSource(dataset_, params_.builder.sensor_label);
	MRPT_LOG_INFO_STREAM("Input: " << source->describe());
	if (!args_.quiet) builder_->logOptions();

	std::optional<StopSignals> stopSignals(std::in_place);

	Progress progress(source->sizeHint(), !args_.quiet);
	std::vector<double> scanMs;
	ScanRecord rec;
	std::size_t read = 0;
	double tFirst = 0, tLast = 0;
	const auto start = clock::now();
	try
	{
		while (!StopSignals::requested() && source->next(rec))
		{
			if (read++ < rawlog_offset_) continue;
			const auto t0 = clock::now();
			builder_->processScan(*rec.scan, rec.odometry);
			scanMs.push_back(
				std::chrono::duration<double, std::milli>(clock::now() - t0).count());
			const double t = mrpt::Clock::toDouble(rec.scan->timestamp);
			if (scanMs.size() == 1) tFirst = t;
			tLast = t;
			progress.update(
				read, "places " + std::to_string(builder_->places().aram().size()));
			if (max_scans_ && scanMs.size() >= max_scans_) break;
		}
	}
	catch (...)
	{
		stopSignals.reset();
		throw;
	}
	stopSignals.reset();
	progress.finish(read);
	const double wall = std::chrono::duration<double>(clock::now() - start).count();

	auto& s = summary_;
	s.version = MRPT_GBARAM_VERSION;
	s.input = dataset_;
	s.config_file = args_.config_file;
	s.scans = scanMs.size();
	s.scans_matched = builder_->trajectory().size() - builder_->scansSkipped();
	s.scans_skipped = builder_->scansSkipped();
	s.recoveries = builder_->recoveries();
	s.keyframes = builder_->keyframes().size();
	s.nodes = builder_->places().topology().numPlaces();
	s.edges = builder_->places().topology().numEdges();
	s.data_duration_s = tLast - tFirst;
	s.wall_s = wall;
	s.realtime_factor = wall > 0 ? s.data_duration_s / wall : 0;
	s.scan_ms_median = percentile(scanMs, 0.5);
	s.scan_ms_p95 = percentile(scanMs, 0.95);
	s.seed = params_.builder.seed;
	s.odometry = params_.builder.use_odometry;
	s.truncated = source->stats().truncated;
	s.interrupted = StopSignals::requested();
	s.beams = builder_->beamCounts();
	s.warnings = config_warnings_;
	for (const auto& w : source->stats().warnings) s.warnings.push_back(w);
	for (const auto& w : source->stats().warnings) MRPT_LOG_WARN(w);
	if (s.scans == 0)
		throw std::runtime_error(dataset_ + ": no laser scans to process");

	mrpt::config::CConfigFileMemory used;
	params_.saveToConfigFile(used);
	used.write("MappingApplication", "rawlog_file", dataset_);
	used.write("MappingApplication", "rawlog_offset", static_cast<uint64_t>(rawlog_offset_));
	used.write("MappingApplication", "logOutput_dir", out_dir_);
	written_ = writeMapFolder(out_dir_, *builder_, s, used.getContent());

	const auto& p = builder_->currentPose();
	std::printf(
		"gbaram-slam %s: %zu scans of %s\n"
		"  data %.1f s, processed in %.1f s: %.1fx real time; per scan %.2f ms median, "
		"%.2f ms p95\n"
		"  matched %zu, skipped %zu (too few beams), wide searches %zu, keyframes %zu\n"
		"  topological map: %zu places, %zu links\n"
		"  beams dropped: %zu invalid, %zu NaN/inf, %zu <= 0, %zu max range\n"
		"  final pose: x=%.3f y=%.3f theta=%.2f deg; odometry %s; seed %llu%s%s\n"
		"  map folder: %s\n  grid picture: %s\n  hybrid map picture: %s\n",
		MRPT_GBARAM_VERSION, s.scans, dataset_.c_str(), s.data_duration_s, wall,
		s.realtime_factor, s.scan_ms_median, s.scan_ms_p95, s.scans_matched,
		s.scans_skipped, s.recoveries, s.keyframes, s.nodes, s.edges, s.beams.invalid_flag,
		s.beams.non_finite, s.beams.non_positive, s.beams.max_range, p.x, p.y,
		mrpt::RAD2DEG(p.phi), s.odometry ? "on" : "off",
		static_cast<unsigned long long>(s.seed), s.truncated ? "; INPUT TRUNCATED" : "",
		s.interrupted ? "; INTERRUPTED" : "", out_dir_.c_str(),
		(fs::path(out_dir_) / "grid.png").c_str(), (fs::path(out_dir_) / "hybrid.png").c_str());
	return s.interrupted ? 130 : 0;
}

}  // namespace gbaram_apps
