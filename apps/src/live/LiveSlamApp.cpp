#include <gbaram_apps/run/GbaramConfig.h>
#include <gbaram_apps/run/LocalizationConfig.h>
#include <gbaram_apps/io/HybridMap.h>
#include <gbaram_apps/live/LidarSensor.h>
#include <gbaram_apps/live/LinkWatchdog.h>
#include <gbaram_apps/live/LiveSlamApp.h>
#include <gbaram_apps/run/StopSignals.h>
#include <gbaram_apps/live/LiveView.h>
#include <gbaram_apps/live/MapCheckpoint.h>
#include <gbaram_apps/io/AtomicFile.h>
#include <gbaram_apps/run/Percentile.h>
#include <gbaram_apps/run/RunReport.h>
#include <mrpt/system/datetime.h>
#include <mrpt_gbaram/version.h>

#include <unistd.h>

#include <algorithm>
#include <optional>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace gbaram_apps
{
namespace fs = std::filesystem;
using steady = std::chrono::steady_clock;

namespace
{

double secondsSince(steady::time_point t)
{
	return std::chrono::duration<double>(steady::now() - t).count();
}

const KnownKeys kLiveKeys = {
	{"LIVE",
	 {"save_period_s", "backlog_policy", "queue_max", "no_scan_timeout_s",
	  "reconnect_backoff_min_s", "reconnect_backoff_max_s", "status_period_s",
	  "rawlog_sync_period_s", "stop_timeout_s", "view_period_s"}}};
}  // namespace

LiveSlamApp::LiveSlamApp() : AppBase("gbaram-slam-live", liveHelp()) {}
LiveSlamApp::~LiveSlamApp() = default;

void LiveSlamApp::addOptions(CLI::App& cli)
{
	addLiveOptions(cli, args_);
	addLogOptions(cli, args_.quiet, nullptr, "no status line, no option dump (warnings only)");
}

void LiveSlamApp::configure()
{
	const std::string& cfg = args_.config_file;
	KnownKeys known = localizationKnownKeys();
	known.insert(kLiveKeys.begin(), kLiveKeys.end());
	params_ = readConfig(cfg, args_.overrides, known);	// as gbaram-slam reads it
	// Live, a link outage is a gap in the scans: re-localize after it.
	if (!ini_.keyExists("GBARAM", "relocalize_after_gap_s"))
		params_.builder.relocalize_after_gap_s = kLiveGapRelocalizeS;
	try
	{
		opts_.loadFromConfigFile(ini_, "LIVE");
	}
	catch (const std::exception& e)
	{
		throw std::runtime_error(cfg + ": " + e.what());
	}
	// The sensor section, checked by the driver itself (no connection yet).
	LidarSensor check(
		ini_, cfg, LidarSensorOptions{}, std::make_shared<ScanQueue>(BacklogPolicy::ProcessAll, 1),
		nullptr);

	out_dir_ = outputDir(args_.out_dir, "gbaram_live_out");
	builder_ = makeBuilder(params_);
	// The search after a gap in the scans (a link outage) uses these.
	builder_->setLocalizationOptions(loadLocalizationOptions(ini_, cfg));
}

std::string LiveSlamApp::configText() const
{
	mrpt::config::CConfigFileMemory used;
	params_.saveToConfigFile(used);
	builder_->localizationOptions().saveToConfigFile(used, "LOCALIZATION");
	opts_.saveToConfigFile(used, "LIVE");
	std::vector<std::string> keys;
	ini_.getAllKeys("LIDAR_SENSOR", keys);
	for (const auto& k : keys)
		used.write("LIDAR_SENSOR", k, ini_.read_string("LIDAR_SENSOR", k, ""));
	used.write("MappingApplication", "logOutput_dir", out_dir_);
	return used.getContent();
}

/** What one run() works with: the sensor with its queue and recorder, the
 * periodic writers and the clocks of the loop. Members in the order they
 * must be built (and torn down in reverse: the checkpoint thread before
 * the sensor). */
struct LiveSlamApp::Session
{
	Session(const LiveSlamApp& app, const LidarSensorOptions& so)
		: queue(std::make_shared<ScanQueue>(app.opts_.backlog_policy, app.opts_.queue_max)),
		  rec(std::make_shared<RawlogRecorder>(
			  (fs::path(app.out_dir_) / "session.rawlog").string(),
			  app.opts_.rawlog_sync_period_s)),
		  sensor(app.ini_, app.args_.config_file, so, queue, rec),
		  checkpoint(app.out_dir_),
		  watchdog(app.opts_.no_scan_timeout_s),
		  lastStatus(app.start_),
		  lastSave(app.start_),
		  lastView(app.start_)
	{
	}

	std::shared_ptr<ScanQueue> queue;
	std::shared_ptr<RawlogRecorder> rec;
	LidarSensor sensor;
	std::unique_ptr<LiveView> view;
	MapCheckpoint checkpoint;
	LinkWatchdog watchdog;
	steady::time_point lastStatus, lastSave, lastView;
	std::size_t statusScans = 0;  //!< scans processed at the last status line
	const bool tty = ::isatty(STDERR_FILENO);
	bool stoppedBySignal = false;
	bool recordingStopped = false;	//!< session.rawlog's write failed (reported)
	double tFirst = 0, tLast = 0;  //!< stamps of the first and last scan
	std::vector<double> scanMs;	 //!< SLAM time per scan
};

namespace
{
LidarSensorOptions sensorOptions(const TLiveOptions& o)
{
	LidarSensorOptions so;
	so.no_scan_timeout_s = o.no_scan_timeout_s;
	so.backoff_min_s = o.reconnect_backoff_min_s;
	so.backoff_max_s = o.reconnect_backoff_max_s;
	return so;
}
}  // namespace

int LiveSlamApp::run()
{
	start_ = steady::now();
	checkOutputFolder(out_dir_);  // before the sensor starts
	Session ss(*this, sensorOptions(opts_));
	live_ = LiveStats();
	live_.driver = ss.sensor.describe();
	live_.backlog_policy = backlogPolicyName(opts_.backlog_policy);
	live_.queue_max = opts_.queue_max;
	if (!args_.quiet)
	{
		builder_->logOptions();
		std::ostringstream o;
		opts_.dumpToTextStream(o);
		MRPT_LOG_INFO(o.str());
	}
	MRPT_LOG_INFO_STREAM(
		"Sensor: " << ss.sensor.describe() << "; backlog policy " << live_.backlog_policy
				   << "; output " << out_dir_);

	std::optional<StopSignals> stopSignals(std::in_place);
	try
	{
		mapUntilStopped(ss);
	}
	catch (...)
	{
		stopSignals.reset();
		ss.sensor.stop(std::chrono::milliseconds(static_cast<long>(1000 * opts_.stop_timeout_s)));
		throw;
	}
	stopSignals.reset();
	ss.checkpoint.wait();
	ss.rec->sync();
	finishLiveStats(ss);
	writeTextAtomically((fs::path(out_dir_) / "live.json").string(), live_.toJson());
	if (processed_ == 0)
	{
		MRPT_LOG_ERROR(
			"no scan received from " + ss.sensor.describe() + "; no map written (see live.json)");
		return 1;
	}
	writeResults(ss);
	return 0;
}

void LiveSlamApp::event(const std::string& m, bool warn)
{
	char b[32];
	std::snprintf(b, sizeof b, "t=%.2f s: ", secondsSince(start_));
	live_.events.push_back(b + m);
	if (warn)
		MRPT_LOG_WARN(m);
	else
		MRPT_LOG_INFO(m);
}

void LiveSlamApp::processScan(Session& ss, const LiveScan& s)
{
	const auto& gap = builder_->gapRelocalization();
	const std::size_t gaps = gap.gaps, fixes = gap.fixes();
	const auto t0 = steady::now();
	builder_->processScan(*s.scan, std::nullopt);
	const auto t1 = steady::now();
	reportGap(gaps, fixes);
	ss.scanMs.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
	live_.lag_ms.push_back(std::chrono::duration<double, std::milli>(t1 - s.received).count());
	live_.seq.push_back(s.seq);
	live_.pose_at_s.push_back(std::chrono::duration<double>(t1.time_since_epoch()).count());
	live_.stamp_lag_ms.push_back(
		1000.0 *
		(mrpt::Clock::toDouble(mrpt::Clock::now()) - mrpt::Clock::toDouble(s.scan->timestamp)));
	const double t = mrpt::Clock::toDouble(s.scan->timestamp);
	if (processed_ == 0) ss.tFirst = t;
	ss.tLast = t;
	processed_++;
}

void LiveSlamApp::reportGap(std::size_t gaps, std::size_t fixes)
{
	const auto& g = builder_->gapRelocalization();
	char b[200];
	if (g.gaps > gaps)
	{
		std::snprintf(
			b, sizeof b, "%.2f s without scans: mapping paused, re-localizing on the map",
			g.gap_s.back());
		event(b, true);
	}
	if (g.fixes() > fixes)
	{
		const auto p = builder_->currentPose();
		std::snprintf(
			b, sizeof b,
			"re-localized %.2f s (of scans) after the gap, %s: x=%.3f y=%.3f theta=%.1f deg; "
			"mapping on",
			g.time_to_fix_s.back(),
			g.local_fixes > live_.relocalization.local_fixes ? "near the last pose"
															 : "on the whole map",
			p.x, p.y, mrpt::RAD2DEG(p.phi));
		event(b, false);
	}
	live_.relocalization = g;
}

void LiveSlamApp::mapUntilStopped(Session& ss)
{
	ss.sensor.start();	// first: opening a window may take a while
	if (args_.view)
	{
		std::string why;
		ss.view = LiveView::open(why);
		if (!ss.view) MRPT_LOG_WARN("--view: " + why + "; view off");
	}
	for (;;)
	{
		if (StopSignals::requested()) ss.stoppedBySignal = true;
		if (StopSignals::requested() || stop_requested_) break;
		if (args_.duration_s && secondsSince(start_) >= *args_.duration_s) break;
		if (auto s = ss.queue->pop(std::chrono::milliseconds(20))) processScan(ss, *s);
		received_ = ss.sensor.stats().scans;
		for (const auto& m : ss.sensor.takeMessages()) event(m, true);
		if (const auto err = ss.sensor.recordingError(); !err.empty() && !ss.recordingStopped)
		{
			ss.recordingStopped = true;	 // one warning; the rawlog ends at its last whole entry
			event("recording stopped: " + err + "; mapping goes on", true);
		}
		periodicWork(ss);
	}
	if (ss.tty && !args_.quiet) std::fprintf(stderr, "\n");
	MRPT_LOG_INFO("Stopping: sensor off, processing the queued scans, writing the map");
	live_.sensor_stopped_cleanly = ss.sensor.stop(
		std::chrono::milliseconds(static_cast<long>(1000 * opts_.stop_timeout_s)));
	if (!live_.sensor_stopped_cleanly)
		event("the driver did not return within stop_timeout_s; leaving it", true);
	for (const auto& m : ss.sensor.takeMessages()) event(m, true);
	while (auto s = ss.queue->pop(std::chrono::milliseconds(0))) processScan(ss, *s);
}

void LiveSlamApp::periodicWork(Session& ss)
{
	// Link watchdog: reported within no_scan_timeout_s (< 2 s).
	const auto now = steady::now();
	const double quiet = std::chrono::duration<double>(now - ss.sensor.lastScanTime()).count();
	if (const auto m = ss.watchdog.update(now, ss.sensor.lastScanTime(), ss.sensor.describe()))
		event(*m, !ss.watchdog.up());
	if (opts_.save_period_s > 0 && secondsSince(ss.lastSave) >= opts_.save_period_s &&
		processed_ > 0)
	{
		ss.lastSave = now;
		live_.scans_processed = processed_;
		ss.checkpoint.startWrite(hybridMapOf(*builder_), "live.json", live_.toJson());
	}
	if (const auto e = ss.checkpoint.takeError(); !e.empty())
		event("periodic map save failed: " + e, true);
	if (ss.view && secondsSince(ss.lastView) >= opts_.view_period_s)
	{
		ss.lastView = now;
		if (!ss.view->show(hybridMapOf(*builder_)))
		{
			ss.view.reset();
			MRPT_LOG_WARN("--view: window closed; view off");
		}
	}
	if (!args_.quiet && opts_.status_period_s > 0 &&
		secondsSince(ss.lastStatus) >= opts_.status_period_s)
		showStatus(ss, now, quiet);
}

void LiveSlamApp::showStatus(Session& ss, steady::time_point now, double quietS)
{
	const double dt = secondsSince(ss.lastStatus);
	const std::size_t n = processed_ - ss.statusScans;
	ss.statusScans = processed_;
	ss.lastStatus = now;
	const std::size_t k = std::min<std::size_t>(live_.lag_ms.size(), 200);
	std::vector<double> recent(live_.lag_ms.end() - static_cast<long>(k), live_.lag_ms.end());
	const std::string line = statusLine(
		n / dt, percentile(recent, 0.5), percentile(recent, 0.95), ss.queue->size(),
		builder_->places().topology().numPlaces(), quietS, ss.watchdog.up());
	std::fprintf(stderr, ss.tty ? "\r%s\033[K" : "%s\n", line.c_str());
}

void LiveSlamApp::finishLiveStats(const Session& ss)
{
	const auto st = ss.sensor.stats();
	received_ = st.scans;
	live_.scans_received = st.scans;
	live_.scans_processed = processed_;
	live_.scans_dropped = ss.queue->dropped();
	live_.max_backlog = ss.queue->maxDepth();
	live_.driver_starts = st.driver_starts;
	live_.driver_start_failures = st.start_failures;
	live_.driver_messages = st.driver_messages;
	live_.checkpoints = ss.checkpoint.written();
	live_.rawlog_entries = ss.rec->count();
	live_.wall_s = secondsSince(start_);
	live_.outages = ss.watchdog.outages();
	live_.downtime_s = ss.watchdog.downtimeSeconds();
	live_.stopped_by_signal = ss.stoppedBySignal;
	live_.relocalization = builder_->gapRelocalization();
	live_.searching = builder_->relocalizingAfterGap();
}

void LiveSlamApp::writeResults(const Session& ss)
{
	auto& s = summary_;
	s = summarizeRun(*builder_, ss.scanMs, ss.tLast - ss.tFirst, live_.wall_s);
	s.input = ss.sensor.describe();
	s.config_file = args_.config_file;
	s.odometry = false;
	s.interrupted = ss.stoppedBySignal;
	writeMapFolder(out_dir_, *builder_, s, configText());

	const auto& p = builder_->currentPose();
	std::printf(
		"gbaram-slam-live %s: %zu scans from %s in %.1f s\n"
		"  lag (scan received -> pose) %.1f ms median, %.1f ms p95; per scan %.2f ms median\n"
		"  backlog policy %s: %zu dropped, max backlog %zu; link outages %zu (%.1f s down)\n"
		"  topological map: %zu places, %zu links; final pose x=%.3f y=%.3f theta=%.2f deg\n"
		"  map folder: %s (session.rawlog: %zu entries)\n",
		MRPT_GBARAM_VERSION, s.scans, s.input.c_str(), s.wall_s, percentile(live_.lag_ms, 0.5),
		percentile(live_.lag_ms, 0.95), s.scan_ms_median, live_.backlog_policy.c_str(),
		live_.scans_dropped, live_.max_backlog, live_.outages, live_.downtime_s, s.nodes, s.edges,
		p.x, p.y, mrpt::RAD2DEG(p.phi), out_dir_.c_str(), live_.rawlog_entries);
	std::fflush(stdout);
}

}  // namespace gbaram_apps
