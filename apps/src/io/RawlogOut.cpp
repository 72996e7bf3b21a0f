/* gbaram_apps — the input log written back with the estimated poses. See
 * RawlogOut.h for the format decisions. */
#include <gbaram_apps/io/AtomicFile.h>
#include <gbaram_apps/io/RawlogOut.h>
#include <gbaram_apps/io/RawlogScanSource.h>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/serialization/CArchive.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

namespace gbaram_apps
{
namespace fs = std::filesystem;

mrpt::obs::CObservationRobotPose::Ptr makePoseObservation(
	const mrpt_gbaram::TimedPose2D& pose, const mrpt::math::CMatrixDouble33& cov,
	mrpt::Clock::time_point timestamp)
{
	auto o = mrpt::obs::CObservationRobotPose::Create();
	o->sensorLabel = "GBARAM";
	o->timestamp = timestamp;
	o->pose.mean = mrpt::poses::CPose3D(pose.pose.x, pose.pose.y, 0, pose.pose.phi, 0, 0);
	// CPose3DPDFGaussian order: x y z yaw pitch roll.
	o->pose.cov.setZero();
	const int idx[3] = {0, 1, 3};
	for (int a = 0; a < 3; a++)
		for (int b = 0; b < 3; b++) o->pose.cov(idx[a], idx[b]) = cov(a, b);
	for (int i : {2, 4, 5}) o->pose.cov(i, i) = 1e-8;
	return o;
}

void checkWritable(const std::string& path, const std::string& createdLater)
{
	const fs::path p(path);
	auto fail = [&](const std::string& why) {
		throw std::runtime_error("cannot write '" + path + "': " + why);
	};
	std::error_code ec;
	if (fs::is_directory(p, ec)) fail("it is a folder");
	const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
	if (!createdLater.empty() &&
		fs::weakly_canonical(dir, ec) == fs::weakly_canonical(fs::path(createdLater), ec))
		return;
	if (!fs::is_directory(dir, ec)) fail("no folder '" + dir.string() + "'");
	// Create a file there: the only test that holds for root and for
	// read-only mounts alike.
	const fs::path probe = dir / (".gbaram-write-check." + std::to_string(::getpid()));
	{
		std::ofstream f(probe);
		if (!f) fail("folder '" + dir.string() + "' is not writable");
	}
	fs::remove(probe, ec);
}

namespace
{
/** Which scans get which pose. */
class PoseFeed
{
   public:
	PoseFeed(const std::string& label, std::size_t offset, const EstimatedPoses& poses)
		: label_(label), offset_(offset), poses_(poses)
	{
	}
	/** True once every pose has been handed out. */
	bool done() const { return seen_ >= offset_ + poses_.trajectory.size(); }
	/** The pose for `o` if it is a selected scan within the run; nullptr for
	 * any other observation. Counts the selected scans. */
	mrpt::obs::CObservationRobotPose::Ptr poseFor(const mrpt::obs::CObservation& o)
	{
		const auto* scan = dynamic_cast<const mrpt::obs::CObservation2DRangeScan*>(&o);
		if (!scan || scan->sensorLabel != label_ || done()) return nullptr;
		const std::size_t n = seen_++;
		if (n < offset_) return nullptr;
		const auto& tp = poses_.trajectory[n - offset_];
		if (std::abs(mrpt::Clock::toDouble(scan->timestamp) - tp.t) > 1e-9)
			throw std::logic_error(
				"rawlog out: scan " + std::to_string(n) + " is not the scan of pose " +
				std::to_string(n - offset_) + " (times differ)");
		return makePoseObservation(tp, poses_.cov.at(n - offset_), scan->timestamp);
	}

   private:
	std::string label_;
	std::size_t offset_, seen_ = 0;
	const EstimatedPoses& poses_;
};

/** A pose an earlier --out-rawlog run wrote: replaced, not kept. */
bool isOldPose(const mrpt::obs::CObservation::Ptr& o)
{
	return o && o->sensorLabel == "GBARAM" &&
		std::dynamic_pointer_cast<mrpt::obs::CObservationRobotPose>(o);
}

/** Rawlog in, rawlog out: every object copied (but old GBARAM poses),
 * poses added. */
void copyRawlog(const std::string& input, mrpt::serialization::CArchive& out, PoseFeed& feed)
{
	mrpt::io::CFileGZInputStream in;
	if (!in.open(input)) throw std::runtime_error("cannot open '" + input + "'");
	auto ar = mrpt::serialization::archiveFrom(in);
	while (!feed.done())
	{
		mrpt::serialization::CSerializable::Ptr obj;
		try
		{
			obj = ar.ReadObject();
		}
		catch (const std::exception&)
		{
			break;	// the end (the run has read, and reported, as much)
		}
		if (auto sf = std::dynamic_pointer_cast<mrpt::obs::CSensoryFrame>(obj))
		{
			mrpt::obs::CSensoryFrame copy;
			std::vector<mrpt::obs::CObservation::Ptr> poses;
			for (const auto& o : *sf)
			{
				if (!o || isOldPose(o)) continue;
				copy.insert(o);
				if (auto p = feed.poseFor(*o)) poses.push_back(p);
			}
			for (const auto& p : poses) copy.insert(p);
			out << copy;
			continue;
		}
		if (isOldPose(std::dynamic_pointer_cast<mrpt::obs::CObservation>(obj))) continue;
		out << *obj;
		if (auto o = std::dynamic_pointer_cast<mrpt::obs::CObservation>(obj))
			if (auto p = feed.poseFor(*o)) out << *p;
	}
}

/** CARMEN in, observations-only rawlog out. */
void convertCarmen(ScanSource& source, mrpt::serialization::CArchive& out, PoseFeed& feed)
{
	ScanRecord rec;
	while (!feed.done() && source.next(rec))
	{
		if (rec.odometry)
		{
			auto odo = mrpt::obs::CObservationOdometry::Create();
			odo->sensorLabel = "ODOMETRY";
			odo->timestamp = rec.scan->timestamp;
			odo->odometry = *rec.odometry;
			out << *odo;
		}
		out << *rec.scan;
		if (auto p = feed.poseFor(*rec.scan)) out << *p;
	}
}
}  // namespace

void writeRawlogWithPoses(
	const std::string& path, const std::string& input, const std::string& sensorLabel,
	std::size_t offset, const EstimatedPoses& poses)
{
	if (poses.cov.size() != poses.trajectory.size())
		throw std::logic_error("rawlog out: one covariance per pose expected");
	auto source = openScanSource(input, sensorLabel);
	const bool rawlog = dynamic_cast<RawlogScanSource*>(source.get()) != nullptr;
	writeAtomically(path, [&](const std::string& tmp) {
		mrpt::io::CFileGZOutputStream f;
		if (!f.open(tmp)) throw std::runtime_error("cannot create '" + tmp + "'");
		auto out = mrpt::serialization::archiveFrom(f);
		PoseFeed feed(sensorLabel, offset, poses);
		if (rawlog)
			copyRawlog(input, out, feed);
		else
			convertCarmen(*source, out, feed);
		f.close();
	});
}

}  // namespace gbaram_apps
