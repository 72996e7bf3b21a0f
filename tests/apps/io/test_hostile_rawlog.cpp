/* Hostile rawlogs (issue 12, items 1 and 2): a corrupt length in a scan
 * header (a few flipped bytes) must not make MRPT allocate gigabytes, and
 * scans whose numbers are unusable are skipped with a warning naming the
 * entry. The allocation bound is proved in a child process limited to
 * 2 GiB of address space: the reader must end with its one-line error, not
 * die of allocation. */
#include <AddressLimit.h>
#include <TempDir.h>
#include <TestData.h>
#include <gbaram_apps/io/RawlogScanSource.h>
#include <gtest/gtest.h>
#include <mrpt/core/Clock.h>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CObservationRotatingScan.h>
#include <mrpt/serialization/CArchive.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <sys/resource.h>

using gbaram_apps::RawlogScanSource;
using gbaram_apps::ScanRecord;
using gbaram_test::TempDir;

namespace
{
using Bytes = std::vector<std::uint8_t>;
using Tweak = std::function<void(mrpt::obs::CObservation2DRangeScan&)>;

mrpt::obs::CObservation2DRangeScan::Ptr makeScan(int i)
{
	auto s = mrpt::obs::CObservation2DRangeScan::Create();
	s->sensorLabel = "LASER";
	s->aperture = static_cast<float>(M_PI);
	s->maxRange = 30;
	s->resizeScan(10);
	for (std::size_t k = 0; k < 10; k++)
	{
		s->setScanRange(k, 2.0f + 0.1f * static_cast<float>(k));
		s->setScanRangeValidity(k, true);
	}
	s->timestamp = mrpt::Clock::fromDouble(1000.0 + i);
	return s;
}

/** The uncompressed bytes of an observations-format rawlog of `n` scans;
 * `tweak` changes scan `which`. */
Bytes rawlogBytes(int n, int which = -1, const Tweak& tweak = {})
{
	mrpt::io::CMemoryStream m;
	auto a = mrpt::serialization::archiveFrom(m);
	for (int i = 0; i < n; i++)
	{
		auto s = makeScan(i);
		if (i == which && tweak) tweak(*s);
		a << *s;
	}
	const auto* p = static_cast<const std::uint8_t*>(m.getRawBufferData());
	return Bytes(p, p + m.getTotalBytesCount());
}

std::string writeGz(const TempDir& tmp, const std::string& name, const Bytes& b)
{
	const std::string path = tmp.path(name);
	mrpt::io::CFileGZOutputStream f(path);
	f.Write(b.data(), b.size());
	return path;
}

/** Offset of the beam count of the k-th scan (MRPT 2.5 layout: the count
 * follows the sensor pose, a CPose3D object of version 3). */
std::size_t beamCountOffset(const Bytes& b, int k)
{
	const std::string all(b.begin(), b.end());
	std::size_t p = 0;
	for (int i = 0; i <= k; i++) p = all.find("CPose3D", p + 1);
	return p + 7 + 1 + 12 * 8 + 1;
}

void putU32(Bytes& b, std::size_t at, std::uint32_t v)
{
	for (int i = 0; i < 4; i++) b[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}

/** Reads the whole file; the std::runtime_error's message, or "". */
std::string readError(
	const std::string& path, std::vector<ScanRecord>* got = nullptr,
	gbaram_apps::ScanSourceStats* stats = nullptr)
{
	try
	{
		RawlogScanSource src(path);
		ScanRecord r;
		while (src.next(r))
			if (got) got->push_back(r);
		if (stats) *stats = src.stats();
	}
	catch (const std::runtime_error& e)
	{
		return e.what();
	}
	return {};
}

/** Limits this (child) process to 2 GiB of address space (AddressLimit.h:
 * under ASan, env.sh's max_allocation_size_mb does it). */
void limitTo2GiB()
{
	gbaram_test::limitAddressSpace(2ull << 30);
}
/** The decompressed bytes of the SENA rawlog (sensory frames and actions,
 * MRPT of 2006); empty if it is not installed. */
Bytes senaBytes()
{
	const std::string sena = gbaram_test::senaRawlog();
	if (!gbaram_test::fileExists(sena)) return {};
	mrpt::io::CFileGZInputStream in(sena);
	Bytes b(4 << 20);
	b.resize(in.Read(b.data(), b.size()));
	return b;
}
/** Where the first serialized class name `name` starts in b (npos: none). */
std::size_t classAt(const Bytes& b, const std::string& name)
{
	return std::string(b.begin(), b.end()).find(name);
}
}  // namespace

TEST(HostileRawlog, CorruptBeamCountIsACorruptEntryNotAnAllocation)
{
	TempDir tmp("hostile_rawlog");
	Bytes b = rawlogBytes(5);
	putU32(b, beamCountOffset(b, 2), 4283172260u);	// the count the probe found
	const std::string p = writeGz(tmp, "bad.rawlog", b);
	std::vector<ScanRecord> got;
	const std::string msg = readError(p, &got);
	EXPECT_EQ(msg.rfind(p + ": corrupt entry 2: a scan of 4283172260 beams", 0), 0u) << msg;
	EXPECT_EQ(msg.find('\n'), std::string::npos);
	EXPECT_EQ(got.size(), 2u);	// the entries before it were read
	// The same in a process limited to 2 GiB: it must not die.
	EXPECT_EXIT(
		{
			limitTo2GiB();
			const std::string m = readError(p);
			std::exit(m.find("corrupt entry 2") != std::string::npos ? 0 : 3);
		},
		::testing::ExitedWithCode(0), "");
}

TEST(HostileRawlog, CorruptLabelLengthIsACorruptEntry)
{
	TempDir tmp("hostile_rawlog");
	Bytes b = rawlogBytes(3);
	// The label's length follows the beams (10 x 5 bytes), stdError,
	// timestamp and beamAperture.
	putU32(b, beamCountOffset(b, 1) + 4 + 50 + 4 + 8 + 4, 0xfffffff0u);
	const std::string p = writeGz(tmp, "label.rawlog", b);
	const std::string msg = readError(p);
	EXPECT_EQ(msg.rfind(p + ": corrupt entry 1: a sensor label of 4294967280 bytes", 0), 0u) << msg;
}

TEST(HostileRawlog, CorruptFrameCountIsACorruptEntry)
{
	TempDir tmp("hostile_rawlog");
	// The SENA rawlog: the count of observations of its first sensory frame
	// set to 4e9.
	Bytes b = senaBytes();
	if (b.empty()) GTEST_SKIP() << "no " << gbaram_test::senaRawlog();
	const std::size_t at = classAt(b, "CSensoryFrame");
	ASSERT_NE(at, std::string::npos);
	ASSERT_EQ(b[at + 13], 2) << "SENA's frames are of version 2";
	putU32(b, at + 14, 4000000000u);
	const std::string p = writeGz(tmp, "frame.rawlog", b);
	const std::string msg = readError(p);
	EXPECT_NE(msg.find(": corrupt entry "), std::string::npos) << msg;
	EXPECT_NE(msg.find("a sensory frame of 4000000000 observations"), std::string::npos) << msg;
}

TEST(HostileRawlog, CorruptFrameCountOfOlderVersionsIsACorruptEntry)
{
	// Versions 1 and 0 of CSensoryFrame put a 4-byte ID (and, in version 0,
	// an 8-byte timestamp) before the count: a frame whose version byte
	// reads 1 made MRPT resize to 1.65e9 observations (fuzz_rawlog, out of
	// memory).
	TempDir tmp("hostile_rawlog");
	const Bytes orig = senaBytes();
	if (orig.empty()) GTEST_SKIP() << "no " << gbaram_test::senaRawlog();
	const std::size_t at = classAt(orig, "CSensoryFrame");
	ASSERT_NE(at, std::string::npos);
	for (const std::uint8_t version : {1, 0})
	{
		Bytes b = orig;
		b[at + 13] = version;
		putU32(b, at + 14 + (version == 1 ? 4 : 12), 3000000000u);
		const std::string p = writeGz(tmp, "frame_v" + std::to_string(version) + ".rawlog", b);
		const std::string msg = readError(p);
		EXPECT_NE(msg.find(": corrupt entry "), std::string::npos) << version << ": " << msg;
		EXPECT_NE(msg.find("a sensory frame of 3000000000 observations"), std::string::npos)
			<< version << ": " << msg;
		EXPECT_EQ(msg.find('\n'), std::string::npos);
	}
}

TEST(HostileRawlog, ActionCollectionOfANonActionIsACorruptEntry)
{
	// MRPT deep-copies each action of a CActionCollection as it reads it:
	// an element that is not an action (here MRPT's "nullptr" object, put
	// before SENA's first action) crashed it (fuzz_rawlog, SEGV).
	TempDir tmp("hostile_rawlog");
	Bytes b = senaBytes();
	if (b.empty()) GTEST_SKIP() << "no " << gbaram_test::senaRawlog();
	const std::size_t at = classAt(b, "CActionCollection");
	ASSERT_NE(at, std::string::npos);
	ASSERT_EQ(b[at + 17], 0) << "SENA's action collections are of version 0";
	const std::size_t element = at + 17 + 1 + 4;  // name, version, count
	ASSERT_EQ(classAt(b, "CActionRobotMovement"), element + 1);
	const std::string nullObject = "\x87nullptr";
	b.insert(
		b.begin() + static_cast<std::ptrdiff_t>(element), nullObject.begin(), nullObject.end());
	const std::string p = writeGz(tmp, "actions.rawlog", b);
	const std::string msg = readError(p);
	EXPECT_NE(msg.find(": corrupt entry "), std::string::npos) << msg;
	EXPECT_NE(
		msg.find("an action collection holding a 'nullptr', not an action"), std::string::npos)
		<< msg;
}

namespace
{
/** The reader's error on SENA's log whose first CActionCollection is
 * renamed `prefix` + "CActionCollection", declared `extra` bytes longer,
 * with version 0 and a count of 2^31-1 after the declared name; "" when
 * the log is missing. */
std::string hugeActionCountError(const std::string& prefix, std::size_t extra)
{
	TempDir tmp("hostile_rawlog");
	Bytes b = senaBytes();
	if (b.empty()) return "";
	const std::size_t at = classAt(b, "CActionCollection");
	EXPECT_NE(at, std::string::npos);
	if (at == std::string::npos || b[at - 1] != (0x80 | 17)) return "(no CActionCollection header)";
	b[at - 1] = static_cast<std::uint8_t>(0x80 | (17 + prefix.size() + extra));
	b.insert(b.begin() + static_cast<std::ptrdiff_t>(at), prefix.begin(), prefix.end());
	const std::string tail = std::string("\0\xff\xff\xff\x7f", 5);	// version 0, count 2^31-1
	const std::size_t after = at + prefix.size() + 17 + extra;
	b.insert(b.begin() + static_cast<std::ptrdiff_t>(after), tail.begin(), tail.end());
	return readError(writeGz(tmp, "actions.rawlog", b));
}
}  // namespace

TEST(HostileRawlog, ClassNameWithANulStillHasItsCountChecked)
{
	// MRPT reads a class name as a C string: "CActionCollection\0\x01\0\0"
	// declared 21 bytes long is a CActionCollection, and the bytes after
	// the 21 are its version and count. A huge count there made MRPT grow
	// a deque to 2 GB (fuzz_rawlog, out of memory).
	const std::string msg = hugeActionCountError("", 4);
	if (msg.empty()) GTEST_SKIP() << "no " << gbaram_test::senaRawlog();
	EXPECT_NE(msg.find(": corrupt entry "), std::string::npos) << msg;
	EXPECT_NE(msg.find("an action collection of 2147483647 actions"), std::string::npos) << msg;
}

TEST(HostileRawlog, ClassNameWithANamespaceStillHasItsCountChecked)
{
	// MRPT looks a class up without its namespace when the whole name is
	// not registered: "::CActionCollection" or "x::y::CActionCollection" is
	// a CActionCollection. fuzz_rawlog found such a file of 854 bytes that
	// made gbaram-slam take 71 s and 18 GB before its error.
	for (const std::string prefix : {"::", "evil::", "a::b::", "mrpt::obs::"})
	{
		const std::string msg = hugeActionCountError(prefix, 0);
		if (msg.empty()) GTEST_SKIP() << "no " << gbaram_test::senaRawlog();
		EXPECT_NE(msg.find(": corrupt entry "), std::string::npos) << prefix << ": " << msg;
		EXPECT_NE(msg.find("an action collection of 2147483647 actions"), std::string::npos)
			<< prefix << ": " << msg;
	}
}

/** Two 2D scans, then a rotating scan made from a third (MRPT 2.5's
 * CObservationRotatingScan, which the reader skips), then a 2D scan. */
Bytes withRotatingScan()
{
	mrpt::io::CMemoryStream m;
	auto a = mrpt::serialization::archiveFrom(m);
	a << *makeScan(0) << *makeScan(1);
	mrpt::obs::CObservationRotatingScan rot;
	rot.fromScan2D(*makeScan(2));
	a << rot << *makeScan(3);
	const auto* p = static_cast<const std::uint8_t*>(m.getRawBufferData());
	return Bytes(p, p + m.getTotalBytesCount());
}

TEST(HostileRawlog, RotatingScanIsSkippedAndItsCorruptSizesAreACorruptEntry)
{
	TempDir tmp("hostile_rawlog");
	Bytes b = withRotatingScan();
	{
		std::vector<ScanRecord> got;
		gbaram_apps::ScanSourceStats st;
		EXPECT_EQ(readError(writeGz(tmp, "rot.rawlog", b), &got, &st), "");
		EXPECT_EQ(got.size(), 3u);
		EXPECT_EQ(st.skipped_records, 1u);
	}
	// The intensity image's dimensions (u16 columns, rows) follow the range
	// image: 10 columns x 1 row of u16 after its own dimensions.
	const std::string all(b.begin(), b.end());
	const std::size_t rot = all.find("CObservationRotatingScan");
	ASSERT_NE(rot, std::string::npos);
	const std::size_t range = all.find(std::string("\x0a\x00\x01\x00", 4), rot);
	ASSERT_NE(range, std::string::npos);
	const std::size_t intensity = range + 4 + 10 * 2;
	ASSERT_EQ(b[intensity], 10);
	b[intensity] = b[intensity + 1] = b[intensity + 2] = b[intensity + 3] = 0xff;
	const std::string p = writeGz(tmp, "rot-bad.rawlog", b);
	const std::string msg = readError(p);
	EXPECT_EQ(msg.rfind(p + ": corrupt entry 2: a 65535 x 65535 intensity image", 0), 0u) << msg;
	EXPECT_EQ(msg.find('\n'), std::string::npos);
	// The kept fuzzing input (a 2.9 GB image): refused before MRPT sizes it.
	const std::string kept = gbaram_test::configDir() +
		"/../tests/fuzz/regressions/rawlog/oom-rotating-scan-size";
	const std::string km = readError(kept);
	EXPECT_NE(km.find(": corrupt entry 0: a "), std::string::npos) << km;
	EXPECT_NE(km.find(" image, more than the "), std::string::npos) << km;
}

TEST(HostileRawlog, CorruptParticleCountIsACorruptEntry)
{
	// The seed rawlog's first odometry action (MRPT's localization demo):
	// Thrun's motion model with 4e9 particles, which MRPT would draw while
	// reading it (a fuzzing timeout).
	TempDir tmp("hostile_rawlog");
	const std::string seed = gbaram_test::configDir() +
		"/../tests/fuzz/corpus/rawlog/localization_demo_head.rawlog";
	mrpt::io::CFileGZInputStream in(seed);
	Bytes b(1 << 16);
	b.resize(in.Read(b.data(), b.size()));
	const std::string all(b.begin(), b.end());
	const std::size_t pose = all.find("CPose2D", all.find("CActionRobotMovement2D"));
	ASSERT_NE(pose, std::string::npos);
	// The pose (version 1: 3 doubles, end flag), the model, 6 floats, the count.
	const std::size_t model = pose + 7 + 1 + 24 + 1, count = model + 4 + 24;
	ASSERT_EQ(b[count] | b[count + 1] << 8, 300) << "MRPT's default count";
	putU32(b, model, 1);
	putU32(b, count, 4000000000u);
	const std::string p = writeGz(tmp, "particles.rawlog", b);
	const std::string msg = readError(p);
	EXPECT_EQ(msg.rfind(p + ": corrupt entry 0: a motion model of 4000000000 particles", 0), 0u)
		<< msg;
}

/** In a child limited to 2 GiB: `trials` copies of `good` with 1 to 4
 * random bytes changed; each is read or refused with one line. */
void expectFlipsAreHarmless(const TempDir& tmp, const Bytes& good, int trials, unsigned seed)
{
	EXPECT_EXIT(
		{
			limitTo2GiB();
			std::mt19937 rng(seed);
			for (int trial = 0; trial < trials; trial++)
			{
				Bytes b = good;
				const int flips = 1 + static_cast<int>(rng() % 4);
				for (int f = 0; f < flips; f++)
					b[rng() % b.size()] = static_cast<std::uint8_t>(rng());
				const std::string m = readError(writeGz(tmp, "flip.rawlog", b));
				if (m.find('\n') != std::string::npos) std::exit(4);
			}
			std::exit(0);
		},
		::testing::ExitedWithCode(0), "");
}

TEST(HostileRawlog, FlippedBytesNeverCrashOrExhaustMemory)
{
	TempDir tmp("hostile_rawlog");
	expectFlipsAreHarmless(tmp, rawlogBytes(6), 300, 12);
	// Sensory frames with MRPT 2006's scans (CPose3D as a 4 x 4 matrix).
	const std::string sena = gbaram_test::senaRawlog();
	if (!gbaram_test::fileExists(sena)) GTEST_SKIP() << "no " << sena;
	mrpt::io::CFileGZInputStream in(sena);
	Bytes b(40000);
	b.resize(in.Read(b.data(), b.size()));
	expectFlipsAreHarmless(tmp, b, 200, 13);
}

TEST(HostileRawlog, ScansWithUnusableNumbersAreSkippedNamingTheEntry)
{
	TempDir tmp("hostile_rawlog");
	const std::vector<std::pair<std::string, Tweak>> cases = {
		{"aperture", [](auto& s) { s.aperture = NAN; }},
		{"aperture", [](auto& s) { s.aperture = 100.0f; }},
		{"maxRange", [](auto& s) { s.maxRange = INFINITY; }},
		{"sensorPose", [](auto& s) { s.sensorPose = mrpt::poses::CPose3D(1e9, 0, 0, 0, 0, 0); }},
		{"timestamp", [](auto& s) { s.timestamp = mrpt::Clock::fromDouble(2e11); }},
		{"20000 beams", [](auto& s) { s.resizeScanAndAssign(20000, 1.0f, true); }}};
	for (const auto& [what, tweak] : cases)
	{
		SCOPED_TRACE(what);
		const std::string p = writeGz(tmp, "s.rawlog", rawlogBytes(4, 1, tweak));
		std::vector<ScanRecord> got;
		gbaram_apps::ScanSourceStats st;
		EXPECT_EQ(readError(p, &got, &st), "");
		EXPECT_EQ(got.size(), 3u);
		EXPECT_EQ(st.skipped_records, 1u);
		bool named = false;
		for (const auto& w : st.warnings) named |= w.rfind(p + ":#1: 2D scan: " + what, 0) == 0;
		EXPECT_TRUE(named) << (st.warnings.empty() ? "no warning" : st.warnings[0]);
	}
}
