#include <gbaram_apps/bench/BenchRbpf.h>
#include <gbaram_apps/bench/BenchRun.h>
#include <gbaram_apps/run/GbaramConfig.h>
#include <mrpt/config/CConfigFile.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/poses/CPose3DPDF.h>
#include <mrpt/slam/CMetricMapBuilderICP.h>
#include <mrpt_gbaram/CMetricMapBuilderGBARAM.h>

#include <chrono>
#include <fstream>
#include <stdexcept>

namespace gbaram_apps
{
namespace
{
using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0)
{
	return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

mrpt::config::CConfigFile openIni(const std::string& file)
{
	if (!std::ifstream(file).good())
		throw std::runtime_error("cannot open config '" + file + "': no such file");
	return mrpt::config::CConfigFile(file);
}

BenchRunOutput runGbaram(const std::vector<ScanRecord>& scans, const BenchRunSpec& spec)
{
	auto params = loadGbaramParams(openIni(spec.config_file), spec.config_file);
	params.builder.seed = spec.seed;
	params.builder.use_odometry = spec.odometry;
	validateGbaramParams(params, spec.config_file);
	mrpt_gbaram::CMetricMapBuilderGBARAM builder(params);
	builder.setMinLoggingLevel(mrpt::system::LVL_ERROR);

	BenchRunOutput out;
	out.scan_ms.reserve(scans.size());
	for (const auto& rec : scans)
	{
		const auto t0 = Clock::now();
		builder.processScan(*rec.scan, rec.odometry);
		out.scan_ms.push_back(msSince(t0));
	}
	out.trajectory = builder.trajectory();
	out.nodes = builder.places().topology().numPlaces();
	out.edges = builder.places().topology().numEdges();
	out.grid = builder.grid();
	finishBenchTiming(out);
	return out;
}

BenchRunOutput runIcpSlam(const std::vector<ScanRecord>& scans, const BenchRunSpec& spec)
{
	const auto ini = openIni(spec.config_file);
	mrpt::slam::CMetricMapBuilderICP icp;
	try
	{
		icp.ICP_options.loadFromConfigFile(ini, "MappingApplication");
		icp.ICP_params.loadFromConfigFile(ini, "ICP");
	}
	catch (const std::exception& e)
	{
		throw std::runtime_error(spec.config_file + ": " + e.what());
	}
	icp.setMinLoggingLevel(mrpt::system::LVL_ERROR);
	icp.ICP_options.verbosity_level = mrpt::system::LVL_ERROR;
	icp.initialize();

	BenchRunOutput out;
	out.scan_ms.reserve(scans.size());
	out.trajectory.reserve(scans.size());
	for (const auto& rec : scans)
	{
		const auto t0 = Clock::now();
		if (spec.odometry && rec.odometry)
		{
			auto odo = mrpt::obs::CObservationOdometry::Create();
			odo->odometry = *rec.odometry;
			odo->timestamp = rec.scan->timestamp;
			odo->sensorLabel = "ODOMETRY";
			icp.processObservation(odo);
		}
		icp.processObservation(rec.scan);
		out.scan_ms.push_back(msSince(t0));	 // reading the pose back is not ICP-SLAM's work
		const auto pose = icp.getCurrentPoseEstimation()->getMeanVal();
		out.trajectory.push_back(
			{mrpt::Clock::toDouble(rec.scan->timestamp),
			 mrpt::math::TPose2D(pose.x(), pose.y(), pose.yaw())});
	}
	finishBenchTiming(out);
	return out;
}
}  // namespace

void finishBenchTiming(BenchRunOutput& out)
{
	double total = 0;
	for (double ms : out.scan_ms) total += ms;
	out.wall_s = total / 1000.0;
	if (!out.trajectory.empty()) out.data_s = out.trajectory.back().t - out.trajectory.front().t;
}

std::vector<ScanRecord> loadScans(
	const std::string& file, const std::string& sensorLabel, std::size_t maxScans)
{
	auto src = openScanSource(file, sensorLabel);
	std::vector<ScanRecord> scans;
	ScanRecord rec;
	while ((maxScans == 0 || scans.size() < maxScans) && src->next(rec)) scans.push_back(rec);
	if (scans.empty()) throw std::runtime_error(file + ": no laser scans to process");
	return scans;
}

BenchRunOutput runBench(const std::vector<ScanRecord>& scans, const BenchRunSpec& spec)
{
	if (spec.method == "gbaram") return runGbaram(scans, spec);
	if (spec.method == "icp-slam") return runIcpSlam(scans, spec);
	if (spec.method == "rbpf-slam") return runRbpfSlam(scans, spec);
	throw std::invalid_argument("unknown method '" + spec.method + "'");
}

}  // namespace gbaram_apps
