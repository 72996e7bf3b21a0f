/* gbaram_apps — the rbpf-slam peer. See BenchRbpf.h. */
#include <gbaram_apps/bench/BenchRbpf.h>
#include <mrpt/config/CConfigFile.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/random/RandomGenerators.h>
#include <mrpt/slam/CMetricMapBuilderRBPF.h>

#include <chrono>
#include <deque>
#include <fstream>
#include <memory>
#include <stdexcept>

namespace gbaram_apps
{
namespace
{
using Clock = std::chrono::steady_clock;

/** Where each scan's pose comes from: the filter's path entry `key` (the
 * last update at or before the scan), composed with `offset`, the odometry
 * from that update's scan to this one. */
struct ScanAnchor
{
	std::size_t key = 0;
	mrpt::poses::CPose2D offset;
};

std::unique_ptr<mrpt::slam::CMetricMapBuilderRBPF> makeBuilder(const std::string& file)
{
	if (!std::ifstream(file).good())
		throw std::runtime_error("cannot open config '" + file + "': no such file");
	const mrpt::config::CConfigFile ini(file);
	if (!ini.sectionExists("MappingApplication"))
		throw std::runtime_error(file + ": [MappingApplication]: section missing");
	mrpt::slam::CMetricMapBuilderRBPF::TConstructionOptions opts;
	try
	{
		opts.loadFromConfigFile(ini, "MappingApplication");
	}
	catch (const std::exception& e)
	{
		throw std::runtime_error(file + ": " + e.what());
	}
	if (opts.mapsInitializers.size() == 0)
		throw std::runtime_error(file + ": [MappingApplication]: no maps (occupancyGrid_count)");
	opts.verbosity_level = mrpt::system::LVL_ERROR;
	auto b = std::make_unique<mrpt::slam::CMetricMapBuilderRBPF>(opts);
	b->setVerbosityLevel(mrpt::system::LVL_ERROR);
	b->mapPDF.setVerbosityLevel(mrpt::system::LVL_ERROR);  // its PF warnings
	b->options.enableMapUpdating = true;  // as rbpf-slam sets them
	b->options.debugForceInsertion = false;
	return b;
}

std::size_t pathLength(const mrpt::slam::CMetricMapBuilderRBPF& b)
{
	const auto& parts = b.mapPDF.m_particles;
	return parts.empty() ? 0 : parts.front().d->robotPath.size();
}

/** The most likely particle's path, one pose per scan. */
mrpt_gbaram::Trajectory finalTrajectory(
	const mrpt::slam::CMetricMapBuilderRBPF& b, const std::vector<ScanRecord>& scans,
	const std::vector<ScanAnchor>& anchors)
{
	std::deque<mrpt::math::TPose3D> path;
	b.getCurrentMostLikelyPath(path);
	mrpt_gbaram::Trajectory traj;
	traj.reserve(scans.size());
	for (std::size_t i = 0; i < scans.size(); i++)
	{
		const auto& a = anchors[i];
		if (a.key >= path.size())
			throw std::runtime_error("rbpf-slam: the filter's path is shorter than its updates");
		const mrpt::poses::CPose2D p = mrpt::poses::CPose2D(mrpt::poses::CPose3D(path[a.key])) +
			a.offset;
		traj.push_back({mrpt::Clock::toDouble(scans[i].scan->timestamp), p.asTPose()});
	}
	return traj;
}
}  // namespace

BenchRunOutput runRbpfSlam(const std::vector<ScanRecord>& scans, const BenchRunSpec& spec)
{
	if (!spec.odometry)
		throw std::runtime_error("rbpf-slam runs with odometry only (its motion model)");
	auto builder = makeBuilder(spec.config_file);
	mrpt::random::getRandomGenerator().randomize(static_cast<uint32_t>(spec.seed));

	BenchRunOutput out;
	out.scan_ms.reserve(scans.size());
	std::vector<ScanAnchor> anchors;
	anchors.reserve(scans.size());
	std::size_t lastLen = pathLength(*builder), updates = 0;
	mrpt::poses::CPose2D prevOdo, keyOdo;
	const mrpt::obs::CActionRobotMovement2D::TMotionModelOptions motionModel;
	for (std::size_t i = 0; i < scans.size(); i++)
	{
		const auto& rec = scans[i];
		if (!rec.odometry)
			throw std::runtime_error(
				rec.where + ": no odometry with this scan (rbpf-slam needs odometry)");
		const auto t0 = Clock::now();
		mrpt::obs::CActionRobotMovement2D move;
		move.computeFromOdometry(i ? *rec.odometry - prevOdo : mrpt::poses::CPose2D(), motionModel);
		move.timestamp = rec.scan->timestamp;
		mrpt::obs::CActionCollection acts;
		acts.insert(move);
		mrpt::obs::CSensoryFrame sf;
		sf.insert(rec.scan);
		builder->processActionObservation(acts, sf);
		out.scan_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());

		prevOdo = *rec.odometry;
		if (const std::size_t len = pathLength(*builder); len != lastLen || i == 0)
		{
			lastLen = len;
			keyOdo = *rec.odometry;
			updates += i ? 1 : 0;
		}
		anchors.push_back({lastLen ? lastLen - 1 : 0, *rec.odometry - keyOdo});
	}
	out.trajectory = finalTrajectory(*builder, scans, anchors);
	out.note = "the most likely of " + std::to_string(builder->mapPDF.particlesCount()) +
		" particles' path; " + std::to_string(updates + 1) + " filter updates";
	finishBenchTiming(out);
	return out;
}

}  // namespace gbaram_apps
