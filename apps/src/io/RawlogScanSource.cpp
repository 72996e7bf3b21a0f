/* gbaram_apps — 2D laser scans from an MRPT rawlog. See RawlogScanSource.h
 * for the odometry and error decisions. */

#include "RawlogBuffer.h"
#include "ScanLimits.h"

#include <gbaram_apps/io/ErrorText.h>
#include <gbaram_apps/io/RawlogScanSource.h>
#include <mrpt/core/format.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/serialization/CArchive.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <deque>
#include <filesystem>
#include <stdexcept>

namespace gbaram_apps
{
namespace
{
/** Skipped scans named one by one in the warnings; the rest are counted. */
constexpr std::size_t kMaxNamedRawlogSkips = 20;

/** What is unusable in a scan's numbers (ScanLimits.h), or "". */
std::string badScan(const mrpt::obs::CObservation2DRangeScan& s)
{
	using namespace limits;
	if (s.getScanSize() > kMaxBeams)
		return mrpt::format("%zu beams, over %zu", s.getScanSize(), kMaxBeams);
	if (auto w = badAperture(s.aperture); !w.empty()) return "aperture: " + w;
	if (auto w = badMaxRange(s.maxRange); !w.empty()) return "maxRange: " + w;
	const auto& p = s.sensorPose;
	for (const double v : {p.x(), p.y(), p.z()})
		if (auto w = badCoordinate(v); !w.empty()) return "sensorPose: " + w;
	for (const double v : {p.yaw(), p.pitch(), p.roll()})
		if (auto w = badAngle(v); !w.empty()) return "sensorPose: " + w;
	if (s.timestamp != INVALID_TIMESTAMP)
		if (auto w = badTimestamp(mrpt::Clock::toDouble(s.timestamp)); !w.empty())
			return "timestamp: " + w;
	return {};
}

/** What is unusable in an odometry pose, or "". */
std::string badPose(const mrpt::poses::CPose2D& p)
{
	using namespace limits;
	for (const auto& w : {badCoordinate(p.x()), badCoordinate(p.y()), badAngle(p.phi())})
		if (!w.empty()) return w;
	return {};
}
}  // namespace

struct RawlogScanSource::Impl
{
	std::string path;
	std::optional<std::string> label;
	std::vector<std::uint8_t> data;	 //!< the decompressed file
	std::unique_ptr<rawlog::GuardedArchive> arch;
	std::size_t badScans = 0, badOdometry = 0;
	bool countsGiven = false;
	std::size_t entry = 0;	//!< index of the next object to read
	bool done = false;
	Format format = Format::Unknown;
	/** First object, read by the constructor to validate the file. */
	mrpt::serialization::CSerializable::Ptr first;
	std::deque<ScanRecord> pending;
	mrpt::poses::CPose2D odo;
	bool haveOdo = false;

	/** Reads object #entry; nullptr at the end (clean or truncated). */
	mrpt::serialization::CSerializable::Ptr readObject(ScanSourceStats& st);
	/** Turns one object into pending records. */
	void process(
		const mrpt::serialization::CSerializable::Ptr& obj, std::size_t idx, ScanSourceStats& st);
	void processObservation(
		const mrpt::obs::CObservation::Ptr& obs, std::size_t idx, ScanSourceStats& st);
	/** Skips an unusable scan or odometry with a warning naming the entry. */
	void skipUnusable(
		std::size_t& counter, const std::string& what, std::size_t idx, ScanSourceStats& st);
};

void RawlogScanSource::Impl::skipUnusable(
	std::size_t& counter, const std::string& what, std::size_t idx, ScanSourceStats& st)
{
	++st.skipped_records;
	if (++counter <= kMaxNamedRawlogSkips)
		st.warnings.push_back(path + ":#" + std::to_string(idx) + ": " + what + " (skipped)");
}

mrpt::serialization::CSerializable::Ptr RawlogScanSource::Impl::readObject(ScanSourceStats& st)
{
	const std::size_t before = arch->position();
	try
	{
		auto obj = arch->ReadObject();
		++entry;
		return obj;
	}
	catch (const std::bad_alloc&)
	{
		throw std::runtime_error(
			path + ": corrupt entry " + std::to_string(entry) + ": a size too large to allocate");
	}
	catch (const std::length_error&)
	{
		throw std::runtime_error(
			path + ": corrupt entry " + std::to_string(entry) + ": a size too large to allocate");
	}
	catch (const std::exception& e)
	{
		done = true;
		if (!arch->corruption().empty())
			throw std::runtime_error(
				path + ": corrupt entry " + std::to_string(entry) + ": " + arch->corruption());
		if (arch->position() == before) return nullptr;	 // clean end
		if (entry == 0)
		{
			// MRPT's "Exception while parsing typed object ..." says nothing
			// more than our own message; other reasons (e.g. a class that is
			// not registered) are worth showing.
			const std::string why = oneLineError(e);
			const bool useful = !why.empty() &&
				why.find("Exception while parsing") == std::string::npos;
			throw std::runtime_error(
				path + ": not a CARMEN log or rawlog" +
				(useful ? " (" + why + ")" : std::string()));
		}
		st.truncated = true;
		st.warnings.push_back(
			path + ":#" + std::to_string(entry) +
			(arch->hitEnd() ? ": file ends in the middle of this entry"
							: ": cannot read this entry (" + oneLineError(e) + ")") +
			"; input ends here");
		return nullptr;
	}
}

void RawlogScanSource::Impl::process(
	const mrpt::serialization::CSerializable::Ptr& obj, std::size_t idx, ScanSourceStats& st)
{
	using namespace mrpt::obs;
	if (auto acts = std::dynamic_pointer_cast<CActionCollection>(obj))
	{
		format = Format::ActionsSensoryFrames;
		haveOdo = true;	 // this format's odometry starts at the origin
		if (auto mv = acts->getBestMovementEstimation(); mv && mv->poseChange)
		{
			const auto step = mv->poseChange->getMeanVal();
			if (const auto w = badPose(step); !w.empty())
				skipUnusable(badOdometry, "odometry increment: " + w, idx, st);
			else
				odo = odo + step;
		}
		return;
	}
	if (auto sf = std::dynamic_pointer_cast<CSensoryFrame>(obj))
	{
		format = Format::ActionsSensoryFrames;
		haveOdo = true;
		for (const auto& o : *sf) processObservation(o, idx, st);
		return;
	}
	if (auto o = std::dynamic_pointer_cast<CObservation>(obj))
	{
		if (format == Format::Unknown) format = Format::Observations;
		processObservation(o, idx, st);
		return;
	}
	++st.skipped_records;  // some other serialized object
}

void RawlogScanSource::Impl::processObservation(
	const mrpt::obs::CObservation::Ptr& obs, std::size_t idx, ScanSourceStats& st)
{
	using namespace mrpt::obs;
	if (auto od = std::dynamic_pointer_cast<CObservationOdometry>(obs))
	{
		if (const auto w = badPose(od->odometry); !w.empty())
			return skipUnusable(badOdometry, "odometry: " + w, idx, st);
		odo = od->odometry;
		haveOdo = true;
		return;
	}
	auto scan = std::dynamic_pointer_cast<CObservation2DRangeScan>(obs);
	if (!scan)
	{
		++st.skipped_records;
		return;
	}
	if (!label) label = scan->sensorLabel;
	if (scan->sensorLabel != *label)
	{
		++st.skipped_records;
		return;
	}
	if (const auto w = badScan(*scan); !w.empty())
		return skipUnusable(badScans, "2D scan: " + w, idx, st);
	// MRPT reads `rightToLeft` as a raw byte: any byte but 0 or 1 is no
	// valid bool, and using it is undefined. Read its byte, store 0 or 1.
	unsigned char rtl = 0;
	std::memcpy(&rtl, &scan->rightToLeft, 1);
	scan->rightToLeft = rtl != 0;
	for (std::size_t i = 0; i < scan->getScanSize(); ++i)
	{
		const float r = scan->getScanRange(i);
		if (scan->getScanRangeValidity(i) && !(std::isfinite(r) && r > 0 && r < scan->maxRange))
			scan->setScanRangeValidity(i, false);
		if (!scan->getScanRangeValidity(i)) ++st.invalid_ranges;
	}
	ScanRecord rec;
	rec.scan = scan;
	if (haveOdo) rec.odometry = odo;
	rec.where = path + ":#" + std::to_string(idx);
	pending.push_back(std::move(rec));
}

RawlogScanSource::RawlogScanSource(const std::string& path, const std::string& sensorLabel)
	: impl_(std::make_unique<Impl>())
{
	Impl& d = *impl_;
	d.path = path;
	if (!sensorLabel.empty()) d.label = sensorLabel;
	if (!std::filesystem::is_regular_file(path))
		throw std::runtime_error("cannot open '" + path + "': no such file");
	d.data = rawlog::readAll(path);
	d.arch = std::make_unique<rawlog::GuardedArchive>(d.data, path);
	// Read the first object now: a file that is not a rawlog fails here.
	ScanSourceStats dummy;
	d.first = d.readObject(dummy);
}

RawlogScanSource::~RawlogScanSource() = default;

bool RawlogScanSource::next(ScanRecord& out)
{
	Impl& d = *impl_;
	while (d.pending.empty())
	{
		mrpt::serialization::CSerializable::Ptr obj;
		std::size_t idx = 0;
		if (d.first)
		{
			obj = std::move(d.first);
			d.first.reset();
			idx = 0;
		}
		else if (!d.done)
		{
			idx = d.entry;
			obj = d.readObject(stats_);
		}
		if (!obj)
		{
			if (d.badScans + d.badOdometry > 0 && !d.countsGiven)
			{
				d.countsGiven = true;
				stats_.warnings.push_back(mrpt::format(
					"%s: %zu scans and %zu odometry readings skipped for unusable numbers",
					d.path.c_str(), d.badScans, d.badOdometry));
			}
			if (stats_.records_read == 0)
				throw std::runtime_error(
					d.path + ": no 2D laser scans (label '" + d.label.value_or("") + "')");
			return false;
		}
		d.process(obj, idx, stats_);
	}
	out = std::move(d.pending.front());
	d.pending.pop_front();
	++stats_.records_read;
	return true;
}

std::string RawlogScanSource::describe() const
{
	const char* fmt = impl_->format == Format::Observations
		? "observations"
		: (impl_->format == Format::ActionsSensoryFrames ? "actions/sensory frames"
														 : "format not known yet");
	return impl_->path + " (MRPT rawlog, " + fmt + ", label '" + impl_->label.value_or("") + "')";
}

std::optional<std::string> RawlogScanSource::sensorLabel() const
{
	return impl_->label;
}

RawlogScanSource::Format RawlogScanSource::format() const
{
	return impl_->format;
}

}  // namespace gbaram_apps
