/* gbaram_apps — a rawlog in memory and its guarded archive. See
 * RawlogBuffer.h. */
#include "RawlogBuffer.h"

#include <mrpt/core/format.h>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/obs/CAction.h>
#include <mrpt/rtti/CObject.h>

#include <algorithm>
#include <cstring>
#include <string_view>

namespace gbaram_apps::rawlog
{
namespace
{
/** MRPT's end-of-object byte. */
constexpr std::uint8_t kEndFlag = 0x88;
/** The lengths a header may declare before it is taken as corrupt. Below
 * them MRPT may allocate (9 MB for a scan, at most), and a length the bytes
 * left cannot hold is a truncated file, which MRPT reports. The reader then
 * skips scans of more than ScanLimits.h's kMaxBeams. */
constexpr std::uint32_t kMaxDeclaredBeams = 1000000;
constexpr std::uint32_t kMaxLabel = 1 << 20;
constexpr double kMaxMatrixBytes = 64 << 20;
constexpr std::uint32_t kMaxFrameObservations = 1000000;
constexpr std::uint32_t kMaxParticles = 1000000;

/** A cursor over the data for the header checks: every step fails (false)
 * rather than go past the end. */
struct Cursor
{
	const std::vector<std::uint8_t>& d;
	std::size_t p;
	std::size_t left() const { return d.size() - p; }
	bool skip(std::size_t n)
	{
		if (left() < n) return false;
		p += n;
		return true;
	}
	bool u8(std::uint8_t& v)
	{
		if (left() < 1) return false;
		v = d[p++];
		return true;
	}
	bool u16(std::uint16_t& v)
	{
		if (left() < 2) return false;
		v = static_cast<std::uint16_t>(d[p] | d[p + 1] << 8);
		p += 2;
		return true;
	}
	bool u32(std::uint32_t& v)
	{
		if (left() < 4) return false;
		v = std::uint32_t(d[p]) | std::uint32_t(d[p + 1]) << 8 | std::uint32_t(d[p + 2]) << 16 |
			std::uint32_t(d[p + 3]) << 24;
		p += 4;
		return true;
	}
	/** An object header: (0x80 | length) name version; the name without
	 * its "mrpt::<module>::" prefix. */
	bool header(std::string& name, std::uint8_t& version)
	{
		std::uint8_t m = 0;
		if (!u8(m) || !(m & 0x80) || left() < (m & 0x7fu)) return false;
		name.assign(reinterpret_cast<const char*>(&d[p]), m & 0x7fu);
		p += m & 0x7fu;
		if (const auto c = name.rfind("::"); c != std::string::npos) name = name.substr(c + 2);
		return u8(version);
	}
};

using Marks = std::map<std::size_t, std::string>;

/** A CMatrix/CMatrixF/CMatrixD object (rows, cols, data, end flag). */
bool skipMatrix(Cursor& c, Marks& bad)
{
	std::string name;
	std::uint8_t v = 0;
	if (!c.header(name, v) || name.rfind("CMatrix", 0) != 0) return false;
	const std::size_t at = c.p;
	std::uint32_t rows = 0, cols = 0;
	if (!c.u32(rows) || !c.u32(cols)) return false;
	const double bytes = double(rows) * cols * (name == "CMatrixD" ? 8 : 4);
	if (bytes > kMaxMatrixBytes)
	{
		bad[at] = mrpt::format("a %u x %u matrix", rows, cols);
		return false;
	}
	std::uint8_t end = 0;
	return c.skip(std::size_t(bytes)) && c.u8(end) && end == kEndFlag;
}

/** The sensor pose of a scan: a CPose3D object, versions 0 to 3. */
bool skipPose3D(Cursor& c, Marks& bad)
{
	std::string name;
	std::uint8_t v = 0;
	if (!c.header(name, v) || name != "CPose3D") return false;
	bool ok = false;
	if (v == 3)
		ok = c.skip(12 * 8);
	else if (v == 2)
		ok = c.skip(7 * 8);
	else if (v <= 1)
		ok = skipMatrix(c, bad);
	std::uint8_t end = 0;
	return ok && c.u8(end) && end == kEndFlag;
}

/** A CObservation2DRangeScan body from its version byte on (versions 0 to
 * 7, as MRPT 2.5 reads them). */
void checkScan(Cursor c, Marks& bad)
{
	std::uint8_t v = 0;
	if (!c.u8(v) || v > 7 || !c.skip(4 + 1 + 4) || !skipPose3D(c, bad)) return;
	if (v < 6 && !skipMatrix(c, bad)) return;
	const std::size_t at = c.p;
	std::uint32_t n = 0;
	if (!c.u32(n)) return;
	const std::size_t perBeam = v >= 1 ? 5 : 4;
	if (n > kMaxDeclaredBeams)
	{
		bad[at] = mrpt::format("a scan of %u beams, over %u", n, kMaxDeclaredBeams);
		return;
	}
	if (v < 5 || !c.skip(std::size_t(n) * perBeam + 4 + 8 + 4)) return;
	const std::size_t labelAt = c.p;
	std::uint32_t len = 0;
	if (c.u32(len) && len > kMaxLabel)
		bad[labelAt] = mrpt::format("a sensor label of %u bytes, over %u", len, kMaxLabel);
}

/** A std::string (u32 length, bytes) whose length the bytes left hold. */
bool skipString(Cursor& c, const char* what, Marks& bad)
{
	const std::size_t at = c.p;
	std::uint32_t len = 0;
	if (!c.u32(len)) return false;
	if (len > c.left())
	{
		bad[at] = mrpt::format("a %s of %u bytes, more than the %zu left", what, len, c.left());
		return false;
	}
	return c.skip(len);
}

/** An image as CObservationRotatingScan writes it: u16 columns, u16 rows,
 * then rows x cols values of `elem` bytes, which the bytes left must hold
 * (MRPT sizes the matrix before it reads them). */
bool skipImage(Cursor& c, std::size_t elem, const char* what, Marks& bad)
{
	const std::size_t at = c.p;
	std::uint16_t cols = 0, rows = 0;
	if (!c.u16(cols) || !c.u16(rows)) return false;
	const std::size_t bytes = std::size_t(rows) * cols * elem;
	if (bytes > c.left())
	{
		bad[at] = mrpt::format(
			"a %u x %u %s, more than the %zu bytes left", rows, cols, what, c.left());
		return false;
	}
	return c.skip(bytes);
}

/** A CObservationRotatingScan body (version 0, MRPT 2.5): the reader does
 * not use these scans, but MRPT deserializes them to skip them, and its
 * range and intensity images and label strings are sized from the header.
 * Every declared size must fit in the bytes left. */
void checkRotatingScan(Cursor c, Marks& bad)
{
	std::uint8_t v = 0;
	// timestamp, label, rowCount, columnCount, 4 doubles, lidarModel,
	// minRange, maxRange, sensorPose, originalReceivedTimestamp, a bool.
	if (!c.u8(v) || v != 0 || !c.skip(8) || !skipString(c, "sensor label", bad) ||
		!c.skip(2 + 2 + 4 * 8) || !skipString(c, "lidar model name", bad) || !c.skip(2 * 8) ||
		!skipPose3D(c, bad) || !c.skip(8 + 1))
		return;
	const std::size_t dimsAt = c.p;
	std::uint16_t cols = 0, rows = 0;
	if (!c.u16(cols) || !c.u16(rows)) return;
	c.p = dimsAt;
	if (!skipImage(c, 2, "range image", bad) || !skipImage(c, 1, "intensity image", bad)) return;
	std::uint16_t layers = 0;
	if (!c.u16(layers)) return;
	const std::size_t layerBytes = std::size_t(rows) * cols * 2;
	for (std::uint16_t i = 0; i < layers; ++i)
		if (!skipString(c, "layer name", bad) || !c.skip(layerBytes)) return;
}

/** The object at the cursor must be a pose PDF: MRPT reads it as a
 * CPosePDF and uses it unchecked (a null pointer otherwise). */
void checkPosePdf(Cursor c, Marks& bad)
{
	const std::size_t at = c.p;
	std::string name;
	std::uint8_t v = 0;
	if (c.header(name, v) && name.rfind("CPosePDF", 0) != 0)
		bad[at] = mrpt::format("a %s where a pose PDF belongs", name.c_str());
}

/** A CActionRobotMovement2D body (versions 0 to 7): the estimation method
 * (odometry 0 or scan matching 1) decides what follows; MRPT takes any
 * other as scan matching. With the odometry method and Thrun's motion
 * model, MRPT draws the declared number of particles while it
 * deserializes (an hour for 4e9). */
void checkMovement2D(Cursor c, Marks& bad)
{
	std::uint8_t v = 0, poseVersion = 0, end = 0;
	std::uint32_t method = 0, model = 0, n = 0;
	std::string name;
	if (!c.u8(v) || v > 7) return;
	if (v <= 1) return checkPosePdf(c, bad);  // the PDF first
	const std::size_t methodAt = c.p;
	if (!c.u32(method)) return;
	if (method > 1)
	{
		bad[methodAt] = mrpt::format("an odometry action of estimation method %u", method);
		return;
	}
	if (method == 1) return checkPosePdf(c, bad);
	if (v < 3 || !c.header(name, poseVersion) || name != "CPose2D") return;
	if (!c.skip(poseVersion == 0 ? 3 * 4 : 3 * 8) || !c.u8(end) || end != kEndFlag) return;
	// The model, the Gaussian model's 6 floats (5 in version 3), the count.
	if (!c.u32(model) || !c.skip(v == 3 ? 5 * 4 : 6 * 4)) return;
	const std::size_t at = c.p;
	if (c.u32(n) && model != 0 && n > kMaxParticles)
		bad[at] = mrpt::format("a motion model of %u particles, over %u", n, kMaxParticles);
}

/** A CSensoryFrame body: the observation count first (version 2), after
 * a 4-byte ID (version 1), or after the ID and an 8-byte timestamp
 * (version 0); MRPT resizes to it before reading any observation. */
void checkFrame(Cursor c, Marks& bad)
{
	std::uint8_t v = 0;
	std::uint32_t n = 0;
	if (!c.u8(v) || v > 2 || !c.skip(v == 2 ? 0 : v == 1 ? 4 : 4 + 8)) return;
	const std::size_t at = c.p;
	if (c.u32(n) && n > kMaxFrameObservations)
		bad[at] = mrpt::format(
			"a sensory frame of %u observations, over %u", n, kMaxFrameObservations);
}

/** A CActionCollection body (version 0: the action count first, then the
 * actions). MRPT copies each action it reads through a deep-copy pointer,
 * which dereferences it: an element that is not an action (another class,
 * or MRPT's "nullptr") crashes it. The first element's class is checked. */
void checkActions(Cursor c, Marks& bad)
{
	std::uint8_t v = 0;
	std::uint32_t n = 0;
	const std::size_t at = c.p + 1;
	if (!c.u8(v) || v != 0 || !c.u32(n)) return;
	if (n > kMaxFrameObservations)
	{
		bad[at] = mrpt::format(
			"an action collection of %u actions, over %u", n, kMaxFrameObservations);
		return;
	}
	std::uint8_t h = 0;
	const std::size_t first = c.p;
	if (n == 0 || !c.u8(h) || !(h & 0x80) || c.left() < (h & 0x7fu)) return;
	const std::string name(reinterpret_cast<const char*>(&c.d[c.p]), h & 0x7fu);
	const auto* id = mrpt::rtti::findRegisteredClass(name);
	if (!id || !id->derivedFrom(CLASS_ID(mrpt::obs::CAction)))
		bad[first] = "an action collection holding a '" + name + "', not an action";
}

/** The length of a class name in the header byte at `at` whose name
 * begins `skip` bytes before `i` and holds `name` (at `i`), or 0. MRPT reads
 * the name as a C string: a longer declared name whose extra bytes follow a
 * NUL is the same class. */
std::size_t headerNameLength(
	const std::vector<std::uint8_t>& d, std::size_t i, std::size_t skip, std::size_t len)
{
	if (i < skip + 1) return 0;
	const std::uint8_t h = d[i - skip - 1];
	const std::size_t declared = h & 0x7fu;
	if (!(h & 0x80) || declared < skip + len) return 0;
	if (declared > skip + len && (i + len >= d.size() || d[i + len] != 0)) return 0;
	return declared;
}

/** Calls f(cursor after the name) at each object header named `name`, bare
 * or after any namespace ("mrpt::obs::", "::", "x::y::"): MRPT looks a name
 * up without its namespace when the whole name is not registered. */
template <typename F>
void eachHeader(const std::vector<std::uint8_t>& d, std::string_view name, F f)
{
	const std::string_view all(reinterpret_cast<const char*>(d.data()), d.size());
	const std::size_t len = name.size();
	for (std::size_t i = all.find(name); i != std::string_view::npos; i = all.find(name, i + 1))
	{
		std::size_t skip = 0, declared = headerNameLength(d, i, 0, len);
		if (!declared && i >= 3 && all.substr(i - 2, 2) == "::")
			for (skip = 2; skip < i && skip + len <= 0x7f && d[i - skip] != 0; skip++)
				if ((declared = headerNameLength(d, i, skip, len)) != 0) break;
		if (declared && i - skip + declared <= d.size()) f(Cursor{d, i - skip + declared});
	}
}
}  // namespace

namespace
{
/** Reads `path` (decompressed) into `out`, or only counts its bytes when
 * `out` is null; stops at kMaxRawlogBytes + 1 or at a corrupt gz stream. */
std::uint64_t decompress(const std::string& path, std::uint8_t* out, std::uint64_t room)
{
	mrpt::io::CFileGZInputStream in;
	if (!in.open(path)) throw std::runtime_error("cannot open '" + path + "': no such file");
	constexpr std::size_t kChunk = 1 << 20;
	std::vector<std::uint8_t> scratch(out ? 0 : kChunk);
	std::uint64_t total = 0;
	while (total <= room)
	{
		const std::size_t want = static_cast<std::size_t>(
			std::min<std::uint64_t>(kChunk, out ? room - total : kChunk));
		if (want == 0) break;
		std::size_t n = 0;
		try
		{
			n = in.Read(out ? out + total : scratch.data(), want);
		}
		catch (const std::exception&)
		{
			n = 0;	// a corrupt gz stream: what was read so far
		}
		if (n == 0) break;
		total += n;
	}
	return total;
}
}  // namespace

std::vector<std::uint8_t> readAll(const std::string& path)
{
	// Twice: once to size the buffer exactly (a growing vector would hold
	// two copies while it moves), once to fill it.
	const std::uint64_t size = decompress(path, nullptr, kMaxRawlogBytes);
	if (size > kMaxRawlogBytes)
		throw std::runtime_error(mrpt::format(
			"%s: more than %llu MiB uncompressed: too large for a rawlog", path.c_str(),
			static_cast<unsigned long long>(kMaxRawlogBytes >> 20)));
	std::vector<std::uint8_t> data(static_cast<std::size_t>(size));
	data.resize(static_cast<std::size_t>(decompress(path, data.data(), size)));
	return data;
}

std::map<std::size_t, std::string> findImplausibleHeaders(const std::vector<std::uint8_t>& data)
{
	Marks bad;
	eachHeader(data, "CObservation2DRangeScan", [&](Cursor c) { checkScan(c, bad); });
	eachHeader(data, "CSensoryFrame", [&](Cursor c) { checkFrame(c, bad); });
	eachHeader(data, "CActionCollection", [&](Cursor c) { checkActions(c, bad); });
	eachHeader(data, "CObservationRotatingScan", [&](Cursor c) { checkRotatingScan(c, bad); });
	eachHeader(data, "CActionRobotMovement2D", [&](Cursor c) { checkMovement2D(c, bad); });
	return bad;
}

GuardedArchive::GuardedArchive(const std::vector<std::uint8_t>& data, std::string description)
	: data_(data), guards_(findImplausibleHeaders(data)), description_(std::move(description))
{
}

size_t GuardedArchive::write(const void*, size_t)
{
	throw std::logic_error("GuardedArchive is read-only");
}

size_t GuardedArchive::read(void* buf, size_t len)
{
	if (const auto g = guards_.lower_bound(pos_); g != guards_.end() && g->first < pos_ + len)
	{
		corruption_ = g->second;
		throw CorruptEntry(g->second);
	}
	const std::size_t n = std::min(len, data_.size() - pos_);
	if (n > 0) std::memcpy(buf, data_.data() + pos_, n);
	pos_ += n;
	if (n < len) hitEnd_ = true;
	return n;
}

}  // namespace gbaram_apps::rawlog
