#include "LiveRig.h"

#include <SimWorld.h>
#include <mrpt/system/datetime.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <sstream>
#include <thread>

namespace gbaram_test
{
gbaram_scip::ScipDeviceInfo smallDevice(uint32_t steps)
{
	return gbaram_scip::ScipDeviceInfo::ofSteps(steps);
}

std::vector<std::string> lines(const std::string& s)
{
	std::vector<std::string> out;
	std::size_t a = 0, b;
	while ((b = s.find('\n', a)) != std::string::npos)
	{
		out.push_back(s.substr(a, b - a));
		a = b + 1;
	}
	return out;
}

gbaram_scip::ScipScan rampScan(const gbaram_scip::ScipDeviceInfo& d)
{
	gbaram_scip::ScipScan s;
	for (uint32_t i = 0; i < d.steps(); i++) s.ranges_mm.push_back(100 + 7 * i);
	s.timestamp_ms = 123456;
	return s;
}

SimLog corridorLog(const gbaram_scip::ScipDeviceInfo& device, double seconds, double v, double hz)
{
	SimLog log;
	log.device = device;
	static const auto world = makeCorridorLoopWorld();
	TrajectoryOptions to;
	to.v = v;
	to.hz = hz;
	log.gt = makeLoopTrajectory(to);
	if (seconds > 0 && log.gt.size() > static_cast<std::size_t>(seconds * hz))
		log.gt.resize(static_cast<std::size_t>(seconds * hz));
	ScanSimOptions so;
	so.beams = device.steps();
	so.aperture = device.driverAperture();
	so.maxRange = device.dmax_mm / 1000.0;
	so.rangeNoiseStd = 0.01;
	so.seed = 7;
	for (const auto& s : simulateScans(world, log.gt, so))
		log.scans.push_back(gbaram_scip::toScipRanges(*s, device));
	return log;
}

mrpt::obs::CObservation2DRangeScan::Ptr driverScan(
	const std::vector<uint32_t>& ranges, const gbaram_scip::ScipDeviceInfo& device, double t)
{
	auto s = mrpt::obs::CObservation2DRangeScan::Create();
	s->sensorLabel = "LIDAR";
	s->timestamp = mrpt::Clock::fromDouble(t);
	s->rightToLeft = true;
	s->aperture = static_cast<float>(device.driverAperture());
	s->maxRange = static_cast<float>(device.dmax_mm * 0.001);
	s->stdError = 0.01f;
	s->resizeScan(ranges.size());
	for (std::size_t i = 0; i < ranges.size(); i++)
	{
		s->setScanRange(i, static_cast<float>(ranges[i] * 0.001f));
		s->setScanRangeValidity(i, ranges[i] >= 20 && s->getScanRange(i) <= s->maxRange);
	}
	return s;
}

std::string liveIni(uint16_t port, const std::string& extra)
{
	std::ostringstream o;
	o << "[LIDAR_SENSOR]\ndriver = CHokuyoURG\nsensorLabel = LIDAR\nIP_DIR = 127.0.0.1\nPORT_DIR = "
	  << port << "\nprocess_rate = 200\n\n[LIVE]\nstatus_period_s = 0\n"
	  << extra << "\n";
	return o.str();
}

bool waitFor(const std::function<bool()>& pred, std::chrono::milliseconds deadline)
{
	const auto end = std::chrono::steady_clock::now() + deadline;
	while (std::chrono::steady_clock::now() < end)
	{
		if (pred()) return true;
		std::this_thread::sleep_for(std::chrono::milliseconds(20));
	}
	return pred();
}

std::string binary(const std::string& rel)
{
	return std::string(GBARAM_BINARY_DIR) + "/" + rel;
}

int spawn(const std::vector<std::string>& argv, const std::string& logFile)
{
	std::vector<char*> args;
	for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
	args.push_back(nullptr);
	const pid_t pid = ::fork();
	if (pid == 0)
	{
		const int fd = ::open(logFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
		if (fd >= 0)
		{
			::dup2(fd, 1);
			::dup2(fd, 2);
		}
		::execv(args[0], args.data());
		::_exit(127);
	}
	return pid;
}

int waitChild(int pid, std::chrono::milliseconds deadline)
{
	const auto end = std::chrono::steady_clock::now() + deadline;
	int status = 0;
	while (std::chrono::steady_clock::now() < end)
	{
		const pid_t r = ::waitpid(pid, &status, WNOHANG);
		if (r == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
		std::this_thread::sleep_for(std::chrono::milliseconds(20));
	}
	::kill(pid, SIGKILL);
	::waitpid(pid, &status, 0);
	return -1;
}

}  // namespace gbaram_test
