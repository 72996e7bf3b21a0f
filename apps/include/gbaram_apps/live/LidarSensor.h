/* gbaram_apps — a 2D laser read in its own thread through MRPT's generic
 * sensor factory (CGenericSensor::createSensor of the [LIDAR_SENSOR]
 * `driver`, e.g. CHokuyoURG; the section is handed to the driver's
 * loadConfig as rawlog-grabber does). Every CObservation2DRangeScan is
 * recorded (optional RawlogRecorder) and queued, in order of arrival.
 *
 * Link faults: when no scan has come for `no_scan_timeout_s` after
 * doProcess() returns, the driver object is destroyed and a new one is
 * created and initialized, with a backoff between attempts (min, doubling,
 * max). Note: CHokuyoURG also retries by itself inside doProcess() and can
 * block there for several seconds (measured: ~7.5 s after a 2 s TCP
 * outage); the thread then simply waits for it.
 *
 * The thread owns its state (shared), so stop() can give up waiting for a
 * driver stuck in a blocking call and leave it to finish on its own. */
#pragma once

#include <gbaram_apps/live/RawlogRecorder.h>
#include <gbaram_apps/live/ScanQueue.h>
#include <mrpt/config/CConfigFileBase.h>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

namespace gbaram_apps
{
struct LidarSensorOptions
{
	std::string section = "LIDAR_SENSOR";
	double no_scan_timeout_s = 1.0;	 //!< re-create the driver after this long without a scan
	double backoff_min_s = 0.5, backoff_max_s = 8.0;  //!< between re-creation attempts
};

struct LidarSensorStats
{
	std::size_t scans = 0;	//!< 2D scans received
	std::size_t other_observations = 0;	 //!< other observation types (ignored)
	std::size_t driver_starts = 0;	//!< driver objects created and initialized
	std::size_t start_failures = 0;	 //!< creations/initializations that threw
	std::size_t driver_messages = 0;  //!< warnings/errors the driver logged
};

class LidarSensor
{
   public:
	/** Checks the section (driver present and known to the factory, the
	 * driver's loadConfig accepts it) without connecting. Throws
	 * std::runtime_error "<iniName>: [LIDAR_SENSOR] <key>: <what>". */
	LidarSensor(
		const mrpt::config::CConfigFileBase& ini, const std::string& iniName,
		LidarSensorOptions opts, std::shared_ptr<ScanQueue> queue,
		std::shared_ptr<RawlogRecorder> recorder);
	~LidarSensor();
	LidarSensor(const LidarSensor&) = delete;
	LidarSensor& operator=(const LidarSensor&) = delete;

	void start();
	/** Asks the thread to stop and waits up to `timeout`; false when the
	 * driver did not return in time (the thread is left to end alone). */
	bool stop(std::chrono::milliseconds timeout);

	/** Messages for the user (link events, driver warnings), oldest first;
	 * each is returned once. */
	std::vector<std::string> takeMessages();
	/** Time the last scan arrived (steady clock), or the start time. */
	std::chrono::steady_clock::time_point lastScanTime() const;
	LidarSensorStats stats() const;
	/** "CHokuyoURG at 127.0.0.1:10940" / "CHokuyoURG on /dev/ttyACM0". */
	const std::string& describe() const;
	/** Error that ended recording (disk full...: RawlogRecorder::error()),
	 * empty if none. Scans are still queued after it. */
	std::string recordingError() const;

	struct State;

   private:
	std::shared_ptr<State> st_;
};

/** The one line of an MRPT exception text that says what went wrong
 * (MRPT messages carry file/line/function headers and call stacks). */
std::string mrptErrorLine(const std::string& what);

}  // namespace gbaram_apps
