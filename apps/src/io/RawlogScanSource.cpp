/* gbaram_apps — 2D laser scans from an MRPT rawlog. See RawlogScanSource.h
 * for the odometry and error decisions. */

#include <gbaram_apps/io/RawlogScanSource.h>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/serialization/CArchive.h>

#include <cmath>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <stdexcept>

namespace gbaram_apps
{
namespace
{
/** A read-only archive over a gz/plain file that counts the bytes it hands
 * out, so that a failed ReadObject() can be told apart: zero bytes taken =
 * clean end of file; some bytes = the file ends inside an object. */
class CountingArchive : public mrpt::serialization::CArchive
{
   public:
	explicit CountingArchive(mrpt::io::CFileGZInputStream& in) : in_(in) {}
	std::uint64_t bytesRead() const { return bytes_; }
	/** True once a read returned less than asked (end of the data). */
	bool hitEnd() const { return hitEnd_; }
	std::string getArchiveDescription() const override { return in_.getStreamDescription(); }

   protected:
	size_t write(const void*, size_t) override
	{
		throw std::logic_error("CountingArchive is read-only");
	}
	size_t read(void* buf, size_t len) override
	{
		const size_t n = in_.Read(buf, len);
		bytes_ += n;
		if (n < len) hitEnd_ = true;
		return n;
	}

   private:
	mrpt::io::CFileGZInputStream& in_;
	std::uint64_t bytes_ = 0;
	bool hitEnd_ = false;
};

/** The "Message:" line of an MRPT exception text (they span many lines with
 * a backtrace), else its first line; for one-line warnings. */
std::string shortMessage(const std::exception& e)
{
	const std::string s = e.what();
	std::string first;
	std::size_t b = 0;
	while (b < s.size())
	{
		std::size_t nl = s.find('\n', b);
		if (nl == std::string::npos) nl = s.size();
		std::string line = s.substr(b, nl - b);
		if (line.rfind("Message:", 0) == 0)
		{
			line = line.substr(8);
			const auto p = line.find_first_not_of(' ');
			return p == std::string::npos ? std::string() : line.substr(p);
		}
		if (first.empty() && line.find_first_not_of(" =") != std::string::npos &&
			line.find("MRPT exception") == std::string::npos)
			first = line;
		b = nl + 1;
	}
	return first;
}

}  // namespace

struct RawlogScanSource::Impl
{
	std::string path;
	std::optional<std::string> label;
	mrpt::io::CFileGZInputStream file;
	std::unique_ptr<CountingArchive> arch;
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
};

mrpt::serialization::CSerializable::Ptr RawlogScanSource::Impl::readObject(ScanSourceStats& st)
{
	const std::uint64_t before = arch->bytesRead();
	try
	{
		auto obj = arch->ReadObject();
		++entry;
		return obj;
	}
	catch (const std::exception& e)
	{
		done = true;
		if (arch->bytesRead() == before) return nullptr;  // clean end
		if (entry == 0)
		{
			// MRPT's "Exception while parsing typed object ..." says nothing
			// more than our own message; other reasons (e.g. a class that is
			// not registered) are worth showing.
			const std::string why = shortMessage(e);
			const bool useful = !why.empty() && why.rfind("Exception while parsing", 0) != 0;
			throw std::runtime_error(
				path + ": not a CARMEN log or rawlog" +
				(useful ? " (" + why + ")" : std::string()));
		}
		st.truncated = true;
		st.warnings.push_back(
			path + ":#" + std::to_string(entry) +
			(arch->hitEnd() ? ": file ends in the middle of this entry"
							: ": cannot read this entry (" + shortMessage(e) + ")") +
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
			odo = odo + mv->poseChange->getMeanVal();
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
	if (!std::filesystem::is_regular_file(path) || !d.file.open(path))
		throw std::runtime_error("cannot open '" + path + "': no such file");
	d.arch = std::make_unique<CountingArchive>(d.file);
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
