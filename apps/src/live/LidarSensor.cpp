#include <gbaram_apps/live/DriverSocketWrites.h>
#include <gbaram_apps/live/LidarSensor.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/hwdrivers/CGenericSensor.h>
#include <mrpt/system/COutputLogger.h>
#include <mrpt_gbaram/OptionRead.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstring>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace gbaram_apps
{
using steady = std::chrono::steady_clock;

std::string mrptErrorLine(const std::string& what)
{
	// MRPT: "file:line: [function] message\n" + stack lines; keep the
	// message of the first line that has one, without the location prefix.
	std::istringstream in(what);
	std::string l, first;
	while (std::getline(in, l))
	{
		while (!l.empty() && (l.back() == '\r' || l.back() == ' ')) l.pop_back();
		if (l.empty() || l[0] == '=' || l.rfind("Call stack", 0) == 0 ||
			l.rfind("Location:", 0) == 0 || l.rfind("[", 0) == 0)
			continue;
		if (l.rfind("Message:", 0) == 0) l = l.substr(l.find_first_not_of(' ', 8));
		const auto br = l.find("] ");
		if (l.find(".cpp:") != std::string::npos && br != std::string::npos) l = l.substr(br + 2);
		if (l.rfind("Assert condition failed: ", 0) == 0) continue;	 // the message line follows
		if (first.empty()) first = l;
		if (l.find("Assert") == std::string::npos) return l;
	}
	return first.empty() ? what : first;
}

struct LidarSensor::State
{
	mrpt::config::CConfigFileMemory ini;
	std::string iniName, driverClass, where;
	LidarSensorOptions opts;
	double period_s = 1.0 / 80;
	std::shared_ptr<ScanQueue> queue;
	std::shared_ptr<RawlogRecorder> recorder;

	std::atomic<bool> stop{false};
	bool started = false;
	std::atomic<int64_t> last_scan_ns{0};
	mutable std::mutex mtx;
	std::condition_variable done_cv;
	bool done = false;
	std::vector<std::string> messages;
	std::map<std::string, steady::time_point> last_said;
	std::map<std::string, std::size_t> suppressed;
	LidarSensorStats stats;
	std::string rec_error;
	std::size_t seq = 0;

	void say(const std::string& m)
	{
		std::lock_guard<std::mutex> lk(mtx);
		messages.push_back(m);
	}
	/** Driver messages: the same text at most once every 2 s. */
	void driverSays(std::string m)
	{
		while (!m.empty() && (m.back() == '\n' || m.back() == ' ')) m.pop_back();
		const auto p = m.find("(): ");
		if (p != std::string::npos && m.find("mrpt::") != std::string::npos) m = m.substr(p + 4);
		std::lock_guard<std::mutex> lk(mtx);
		stats.driver_messages++;
		const auto now = steady::now();
		auto it = last_said.find(m);
		if (it != last_said.end() && now - it->second < std::chrono::seconds(2))
		{
			suppressed[m]++;
			return;
		}
		std::string text = opts.section + ": " + driverClass + " says: " + m;
		if (const auto e = m.find("Expected "), r = m.find(" data bytes, received ");
			e != std::string::npos && r != std::string::npos)
		{
			const std::string expected = m.substr(e + 9, r - e - 9);
			std::string got = m.substr(r + 22);
			got = got.substr(0, got.find_first_not_of("0123456789"));
			text = opts.section + ": bad scan from " + where + ": " + got +
				" data bytes instead of " + expected + " (short or garbled scan; dropped)";
		}
		else if (m.find("connection lost") != std::string::npos)
			text = opts.section + ": connection to " + where + " lost; the driver is reconnecting";
		if (suppressed[m] > 0) text += " (and " + std::to_string(suppressed[m]) + " more times)";
		suppressed[m] = 0;
		last_said[m] = now;
		messages.push_back(text);
	}

	mrpt::hwdrivers::CGenericSensor::Ptr make(bool quiet)
	{
		auto s = mrpt::hwdrivers::CGenericSensor::createSensorPtr(driverClass);
		if (!s)
			throw std::runtime_error(
				iniName + ": [" + opts.section + "] driver: '" + driverClass +
				"' is not a sensor class known to MRPT's CGenericSensor::createSensor");
		if (auto* lg = dynamic_cast<mrpt::system::COutputLogger*>(s.get()); lg && !quiet)
		{
			lg->logging_enable_console_output = false;
			lg->setMinLoggingLevel(mrpt::system::LVL_WARN);
			lg->logRegisterCallback([this](
										std::string_view msg, mrpt::system::VerbosityLevel lvl,
										std::string_view, mrpt::Clock::time_point) {
				if (lvl >= mrpt::system::LVL_WARN) driverSays(std::string(msg));
			});
		}
		else if (lg)
			lg->logging_enable_console_output = false;
		s->loadConfig(ini, opts.section);
		return s;
	}

	void run()
	{
		mrpt::hwdrivers::CGenericSensor::Ptr drv;
		auto nextTry = steady::now();
		double backoff = opts.backoff_min_s;
		auto quietSince = steady::now();
		auto retryLater = [&](const std::string& why) {
			drv.reset();
			char b[64];
			std::snprintf(b, sizeof b, "%.1f", backoff);
			say(opts.section + ": " + why + "; next attempt in " + b + " s");
			nextTry = steady::now() +
				std::chrono::duration_cast<steady::duration>(
						  std::chrono::duration<double>(backoff));
			backoff = std::min(opts.backoff_max_s, backoff * 2);
		};
		// A write to a closed link must not kill or hang this thread
		// (DriverSocketWrites.h); it is a link loss: re-create the driver.
		guardDriverWrites(true);
		std::size_t brokenSeen = brokenLinkWrites();
		auto linkClosedWhileWriting = [&] {
			if (brokenLinkWrites() == brokenSeen) return false;
			brokenSeen = brokenLinkWrites();
			retryLater(
				"the link to " + where + " closed while the driver was writing (" +
				std::strerror(lastBrokenLinkErrno()) + "): reconnecting");
			return true;
		};
		while (!stop)
		{
			if (!drv)
			{
				if (steady::now() < nextTry)
				{
					std::this_thread::sleep_for(std::chrono::milliseconds(20));
					continue;
				}
				try
				{
					drv = make(false);
					drv->initialize();
					std::lock_guard<std::mutex> lk(mtx);
					stats.driver_starts++;
				}
				catch (const std::exception& e)
				{
					{
						std::lock_guard<std::mutex> lk(mtx);
						stats.start_failures++;
					}
					if (!linkClosedWhileWriting())
						retryLater("cannot start " + where + ": " + mrptErrorLine(e.what()));
					continue;
				}
				if (linkClosedWhileWriting()) continue;
				quietSince = steady::now();
			}
			try
			{
				drv->doProcess();
			}
			catch (const std::exception& e)
			{
				if (!linkClosedWhileWriting())
					retryLater(where + " failed: " + mrptErrorLine(e.what()));
				continue;
			}
			bool got = false;
			for (auto& kv : drv->getObservations())
			{
				auto scan = std::dynamic_pointer_cast<mrpt::obs::CObservation2DRangeScan>(
					kv.second);
				if (!scan)
				{
					std::lock_guard<std::mutex> lk(mtx);
					stats.other_observations++;
					continue;
				}
				got = true;
				LiveScan ls;
				ls.scan = scan;
				ls.received = steady::now();
				ls.seq = seq++;
				if (recorder && !recorder->append(*scan))
				{
					// Recording stopped (disk full...): said once, mapping goes on.
					std::lock_guard<std::mutex> lk(mtx);
					if (rec_error.empty()) rec_error = recorder->error();
				}
				queue->push(std::move(ls));
				last_scan_ns = steady::now().time_since_epoch().count();
				std::lock_guard<std::mutex> lk(mtx);
				stats.scans++;
			}
			if (linkClosedWhileWriting()) continue;	 // after queuing what did come
			const auto now = steady::now();
			if (got)
			{
				backoff = opts.backoff_min_s;
				quietSince = now;
				continue;
			}
			if (std::chrono::duration<double>(now - quietSince).count() > opts.no_scan_timeout_s)
			{
				retryLater(
					"no scan from " + where + " for " +
					std::to_string(static_cast<int>(
						1000 * std::chrono::duration<double>(now - quietSince).count())) +
					" ms: re-creating the driver");
				continue;
			}
			std::this_thread::sleep_for(std::chrono::duration<double>(period_s));
		}
		drv.reset();  // CHokuyoURG's destructor switches the laser off (QT)
		std::lock_guard<std::mutex> lk(mtx);
		done = true;
		done_cv.notify_all();
	}
};

LidarSensor::LidarSensor(
	const mrpt::config::CConfigFileBase& ini, const std::string& iniName, LidarSensorOptions opts,
	std::shared_ptr<ScanQueue> queue, std::shared_ptr<RawlogRecorder> recorder)
	: st_(std::make_shared<State>())
{
	auto& s = *st_;
	s.iniName = iniName;
	s.opts = opts;
	s.queue = std::move(queue);
	s.recorder = std::move(recorder);
	const std::string sec = opts.section;
	std::vector<std::string> keys;
	ini.getAllKeys(sec, keys);
	for (const auto& k : keys) s.ini.write(sec, k, ini.read_string(sec, k, ""));
	if (keys.empty()) throw std::runtime_error(iniName + ": no [" + sec + "] section");
	s.driverClass = ini.read_string(sec, "driver", "");
	if (s.driverClass.empty())
		throw std::runtime_error(
			iniName + ": [" + sec + "] driver: missing (e.g. driver = CHokuyoURG)");
	double rate = 0;
	try
	{
		rate = mrpt_gbaram::options::readNumber(ini, sec, "process_rate", 80.0);
	}
	catch (const std::invalid_argument& e)
	{
		throw std::runtime_error(iniName + ": " + e.what());
	}
	if (!(rate > 0) || rate > 10000)
		throw std::runtime_error(
			iniName + ": [" + sec + "] process_rate: must be in (0, 10000] Hz");
	s.period_s = 1.0 / rate;
	const std::string ip = ini.read_string(sec, "IP_DIR", ""),
					  com = ini.read_string(sec, "COM_port_LIN", "");
	s.where = s.driverClass +
		(ip.empty() ? (com.empty() ? std::string() : " on " + com)
					: " at " + ip + ":" + ini.read_string(sec, "PORT_DIR", "10940"));
	try
	{
		s.make(true);  // the driver's own checks of the section, no connection
	}
	catch (const std::runtime_error& e)
	{
		if (std::string(e.what()).rfind(iniName, 0) == 0) throw;
		throw std::runtime_error(iniName + ": [" + sec + "] " + mrptErrorLine(e.what()));
	}
	catch (const std::exception& e)
	{
		throw std::runtime_error(iniName + ": [" + sec + "] " + mrptErrorLine(e.what()));
	}
	s.last_scan_ns = steady::now().time_since_epoch().count();
}

LidarSensor::~LidarSensor()
{
	if (!st_->stop) stop(std::chrono::milliseconds(3000));	// stopped already: do not wait twice
}

void LidarSensor::start()
{
	auto st = st_;
	if (st->started) return;
	st->started = true;
	st->last_scan_ns = steady::now().time_since_epoch().count();
	std::thread([st] { st->run(); }).detach();
}

bool LidarSensor::stop(std::chrono::milliseconds timeout)
{
	st_->stop = true;
	if (!st_->started) return true;
	std::unique_lock<std::mutex> lk(st_->mtx);
	return st_->done_cv.wait_for(lk, timeout, [&] { return st_->done; });
}

std::vector<std::string> LidarSensor::takeMessages()
{
	std::lock_guard<std::mutex> lk(st_->mtx);
	std::vector<std::string> m;
	m.swap(st_->messages);
	return m;
}

std::chrono::steady_clock::time_point LidarSensor::lastScanTime() const
{
	return steady::time_point(steady::duration(st_->last_scan_ns.load()));
}

LidarSensorStats LidarSensor::stats() const
{
	std::lock_guard<std::mutex> lk(st_->mtx);
	return st_->stats;
}

const std::string& LidarSensor::describe() const
{
	return st_->where;
}

std::string LidarSensor::recordingError() const
{
	std::lock_guard<std::mutex> lk(st_->mtx);
	return st_->rec_error;
}

}  // namespace gbaram_apps
