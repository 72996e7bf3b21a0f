/* gbaram_apps — the live SLAM application behind `gbaram-slam-live`: a 2D
 * laser through MRPT's sensor factory ([LIDAR_SENSOR], rawlog-grabber
 * style) in, the gbaram-slam map folder out, plus session.rawlog (every
 * observation, as it arrived) and live.json (lag, drops, link events).
 * A class with initialize(argc, argv) and run(), like SlamApp. */
#pragma once

#include <gbaram_apps/live/LiveAppArgs.h>
#include <gbaram_apps/live/LiveOptions.h>
#include <gbaram_apps/live/LiveStats.h>
#include <gbaram_apps/live/ScanQueue.h>
#include <gbaram_apps/io/OutputFolder.h>
#include <gbaram_apps/run/AppBase.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <string>

namespace gbaram_apps
{
/** initialize() (AppBase) parses the arguments, loads and checks the INI
 * (also the [LIDAR_SENSOR] section through the driver's own loadConfig)
 * without connecting. It throws std::runtime_error (one line, naming
 * file/section/key) on bad input, UsageError on a bad command line. */
class LiveSlamApp : public AppBase
{
   public:
	LiveSlamApp();
	~LiveSlamApp() override;

	/** Maps until SIGINT/SIGTERM, requestStop() or --duration; then stops
	 * the sensor, processes the queued scans, writes the final map folder.
	 * Returns 0, or 1 when no scan ever arrived (no map written). */
	int run() override;
	/** When the driver was stuck at the end, main exits with _Exit. */
	bool mustExitAtOnce() const override { return !sensorStoppedCleanly(); }

	// ---- results and progress, for tests and callers ----
	const mrpt_gbaram::CMetricMapBuilderGBARAM& builder() const { return *builder_; }
	const RunSummary& summary() const { return summary_; }
	const LiveStats& liveStats() const { return live_; }
	const std::string& outDir() const { return out_dir_; }
	std::size_t scansProcessed() const { return processed_; }
	std::size_t scansReceived() const { return received_; }
	/** When run() started (steady clock); event times in liveStats() count from it. */
	std::chrono::steady_clock::time_point runStart() const { return start_; }
	/** False when the driver was stuck at the end (then exit with _Exit). */
	bool sensorStoppedCleanly() const { return live_.sensor_stopped_cleanly; }

   private:
	void addOptions(CLI::App& cli) override;
	void configure() override;
	std::string configText() const;

	// ---- run(), in steps ----
	struct Session;	 //!< the sensor, queue, recorder and loop state of a run
	/** Maps until a stop is asked for, then stops the sensor and maps the
	 * queued scans. */
	void mapUntilStopped(Session& ss);
	void processScan(Session& ss, const LiveScan& scan);
	/** Once a loop: link watchdog, periodic map save, view, status line. */
	void periodicWork(Session& ss);
	void showStatus(Session& ss, std::chrono::steady_clock::time_point now, double quietS);
	/** Reports a gap in the scans and the re-localization after it (the
	 * builder's counts before the scan: gaps, fixes). */
	void reportGap(std::size_t gaps, std::size_t fixes);
	/** A link event: into live.json (with the time since start) and the log. */
	void event(const std::string& message, bool warn);
	void finishLiveStats(const Session& ss);
	/** summary.json, the map folder and the final summary on stdout. */
	void writeResults(const Session& ss);

	LiveAppArgs args_;
	mrpt_gbaram::TGBARAMParams params_;
	TLiveOptions opts_;
	std::unique_ptr<mrpt_gbaram::CMetricMapBuilderGBARAM> builder_;
	std::string out_dir_;
	RunSummary summary_;
	LiveStats live_;
	std::chrono::steady_clock::time_point start_;
	std::atomic<std::size_t> processed_{0}, received_{0};
};

}  // namespace gbaram_apps
