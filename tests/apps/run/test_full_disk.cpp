/* gbaram-slam (the real program) writing its map folder onto a full disk:
 * a tiny tmpfs in a private mount namespace (unshare; skipped where that
 * is not allowed), and always a file size limit (RLIMIT_FSIZE: the kernel
 * fails the writes past it, as ENOSPC does). Each run must exit 1 with one
 * line naming the file that failed, leave every file before it complete
 * (each one loads) and nothing after it, and no temporary file. The output
 * folder is also checked before the first scan (a folder under a regular
 * file: exit 1, one line naming it, no scan processed). */
#include <ErrorOf.h>
#include <MapFiles.h>
#include <Program.h>
#include <SimWorld.h>
#include <TempDir.h>
#include <gbaram_apps/run/SlamApp.h>
#include <gtest/gtest.h>
#include <mrpt/io/CFileOutputStream.h>
#include <mrpt/serialization/CArchive.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <map>
#include <set>

namespace fs = std::filesystem;
using gbaram_test::ProgramResult;
using gbaram_test::TempDir;

namespace
{
const char* kIni = "[GBARAM]\nseed = 5\n[SSGA]\npopulation = 40\n";

/** The simulated corridor loop, 150 scans of 181 beams, as a rawlog. */
std::string writeRawlog(const std::string& path)
{
	const auto world = gbaram_test::makeCorridorLoopWorld();
	auto gt = gbaram_test::makeLoopTrajectory(gbaram_test::TrajectoryOptions());
	gt.resize(150);
	gbaram_test::ScanSimOptions so;
	so.beams = 181;
	mrpt::io::CFileOutputStream f(path);
	auto ar = mrpt::serialization::archiveFrom(f);
	for (const auto& s : gbaram_test::simulateScans(world, gt, so)) ar << *s;
	return path;
}

/** The program, its stdout and stderr to files in `scratch`, with no file
 * allowed past `maxFileBytes` (SIGXFSZ ignored: writes fail with EFBIG). */
ProgramResult runWithFileLimit(
	const std::vector<std::string>& args, const std::string& scratch, rlim_t maxFileBytes)
{
	const std::string out = scratch + "/program.out", err = scratch + "/program.err";
	std::vector<char*> argv;
	for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
	argv.push_back(nullptr);
	const pid_t pid = ::fork();
	if (pid == 0)
	{
		::dup2(::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644), 1);
		::dup2(::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644), 2);
		::dup2(::open("/dev/null", O_RDONLY), 0);
		::signal(SIGXFSZ, SIG_IGN);	 // ignored across exec
		rlimit r;
		::getrlimit(RLIMIT_FSIZE, &r);
		r.rlim_cur = maxFileBytes;
		::setrlimit(RLIMIT_FSIZE, &r);
		::execv(argv[0], argv.data());
		::_exit(127);
	}
	int st = 0;
	::waitpid(pid, &st, 0);
	ProgramResult r;
	r.code = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
	r.out = gbaram_test::readFile(out);
	r.err = gbaram_test::readFile(err);
	return r;
}

/** What a run left in `out`, checked against the order the files are
 * written in: on failure, the file named by the error is missing and
 * exactly the files before it are there, each complete. Returns the file
 * that failed ("" when the run succeeded). */
std::string checkFolder(
	const ProgramResult& r, const fs::path& out, const std::vector<std::string>& order)
{
	std::string failed;
	const std::string prefix = "gbaram-slam: error: cannot write '" + out.string() + "/";
	// libpng (under CImage::saveToFile) prints its own "libpng error: Write
	// Error" when a write fails inside the image data; the app's line follows.
	std::string err = r.err;
	if (err.rfind("libpng error: ", 0) == 0) err.erase(0, err.find('\n') + 1);
	if (r.code != 0)
	{
		EXPECT_EQ(r.code, 1) << r.err;
		EXPECT_EQ(err.rfind(prefix, 0), 0u) << r.err;
		EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << "one line: " << r.err;
		failed = err.substr(prefix.size(), err.find('\'', prefix.size()) - prefix.size());
		EXPECT_NE(std::find(order.begin(), order.end(), failed), order.end()) << r.err;
	}
	std::vector<std::string> expected;
	for (const auto& f : order)
	{
		if (f == failed) break;
		expected.push_back(f);
	}
	std::sort(expected.begin(), expected.end());
	EXPECT_EQ(gbaram_test::filesIn(out), expected) << "failed: '" << failed << "' " << r.err;
	for (const auto& f : gbaram_test::filesIn(out))
		EXPECT_EQ(gbaram_test::mapFileProblem(out / f), "") << f << " (failed: " << failed << ")";
	return failed;
}

struct Reference
{
	TempDir t{"fulldisk"};
	std::string ini, data;
	std::vector<std::string> order;	 //!< file names, in the order written
	std::map<std::string, uintmax_t> sizes;
};

/** The dataset, and a run of the in-process app with room enough: the
 * files in the order they are written, and their sizes. */
const Reference& reference()
{
	static Reference* ref = [] {
		auto* r = new Reference;
		r->ini = r->t.write("run.ini", kIni);
		r->data = writeRawlog(r->t.path("sim.rawlog"));
		gbaram_apps::SlamApp app;
		const std::string out = r->t.path("ref");
		const char* argv[] = {"gbaram-slam", "--quiet",		 "--out",
							  out.c_str(),	 r->ini.c_str(), r->data.c_str()};
		EXPECT_TRUE(app.initialize(6, argv));
		EXPECT_EQ(app.run(), 0);
		for (const auto& p : app.writtenFiles())
		{
			r->order.push_back(fs::path(p).filename().string());
			r->sizes[r->order.back()] = fs::file_size(p);
		}
		return r;
	}();
	return *ref;
}

std::string slamBinary()
{
	return gbaram_test::programPath("apps/gbaram-slam");
}
}  // namespace

TEST(FullDisk, FileSizeLimitFailsTheRightFileAndLeavesTheRestComplete)
{
	const auto& ref = reference();
	ASSERT_GE(ref.order.size(), 10u);
	// One limit below each large file: the first file written that is
	// larger than the limit must be the one that fails.
	std::set<std::string> failedFiles;
	int run = 0;
	for (const auto& [name, size] : ref.sizes)
	{
		if (size < 4096) continue;	// the small files vary (times, paths)
		const rlim_t limit = size - 1;
		std::string expected;
		for (const auto& f : ref.order)
			if (ref.sizes.at(f) > limit)
			{
				expected = f;
				break;
			}
		TempDir t("fulldisk-run");
		const fs::path out = t.dir / ("out" + std::to_string(run++));
		const auto r = runWithFileLimit(
			{slamBinary(), "--quiet", "--out", out.string(), ref.ini, ref.data}, t.dir.string(),
			limit);
		SCOPED_TRACE("limit " + std::to_string(limit) + " bytes (below " + name + ")");
		EXPECT_EQ(checkFolder(r, out, ref.order), expected) << r.err;
		failedFiles.insert(expected);
	}
	// The text and PNG writers met the limit (a limit per file reaches only
	// the files larger than every one before them; TinyTmpfsFailsCleanly
	// and test_atomic_file reach the gzip files).
	for (const char* f : {"topology.graphml", "hybrid.png"})
		EXPECT_TRUE(failedFiles.count(f)) << f << " never failed: the test did not reach it";
}

TEST(FullDisk, TinyTmpfsFailsCleanly)
{
	const auto& ref = reference();
	TempDir t("fulldisk-tmpfs");
	const auto probe = gbaram_test::runProgram(
		"unshare", {"-rm", "sh", "-c", "mount -t tmpfs -o size=16k tmpfs \"$0\"", t.dir.string()},
		t.dir.string());
	if (probe.code != 0)
		GTEST_SKIP() << "no private tmpfs here (unshare -rm + mount: " << probe.err
					 << "); FileSizeLimitFailsTheRightFileAndLeavesTheRestComplete covers it";
	// In the namespace: mount, run, keep the exit code and a copy of what
	// was left (the tmpfs goes away with the namespace).
	const char* script =
		"mount -t tmpfs -o size=$1 tmpfs \"$2\" || exit 99\n"
		"\"$3\" --quiet --out \"$2/out\" \"$4\" \"$5\" > \"$6/slam.out\" 2> \"$6/slam.err\"\n"
		"echo $? > \"$6/rc\"; mkdir -p \"$6/kept\"; cp -a \"$2/out/.\" \"$6/kept/\"\n";
	// From 8 kB up in steps of two pages: every file of two pages or more
	// is, at some size, the one that does not fit.
	std::vector<std::string> sizes;
	for (int kb = 8; kb <= 200; kb += 8) sizes.push_back(std::to_string(kb) + "k");
	sizes.push_back("4m");
	std::set<std::string> failedFiles;
	for (const std::string& size : sizes)
	{
		SCOPED_TRACE("tmpfs of " + size);
		const fs::path mnt = t.dir / ("mnt" + size), keep = t.dir / size;
		fs::create_directories(mnt);
		fs::create_directories(keep);
		const auto r = gbaram_test::runProgram(
			"unshare",
			{"-rm", "sh", "-c", script, "sh", size, mnt.string(), slamBinary(), ref.ini, ref.data,
			 keep.string()},
			t.dir.string());
		ASSERT_EQ(r.code, 0) << r.err;
		ProgramResult slam;
		slam.code = std::stoi(gbaram_test::readFile((keep / "rc").string()));
		// The messages name the folder as mounted; read them as if it were "kept".
		slam.err = gbaram_test::readFile((keep / "slam.err").string());
		for (auto p = slam.err.find((mnt / "out").string()); p != std::string::npos;
			 p = slam.err.find((mnt / "out").string()))
			slam.err.replace(p, (mnt / "out").string().size(), (keep / "kept").string());
		if (slam.err.find("output folder '") != std::string::npos)
		{
			EXPECT_EQ(slam.code, 1);  // too full even for the check before the first scan
			EXPECT_TRUE(gbaram_test::filesIn(keep / "kept").empty());
			continue;
		}
		failedFiles.insert(checkFolder(slam, keep / "kept", ref.order));
		if (size == "4m")
		{
			EXPECT_EQ(slam.code, 0) << "room enough: " << slam.err;
		}
	}
	for (const char* f : {"topology.graphml", "grid.gridmap.gz", "hybrid.png", "map.simplemap"})
		EXPECT_TRUE(failedFiles.count(f)) << f << " never failed: the test did not reach it";
}

TEST(OutputFolderCheck, UnwritableFolderFailsBeforeTheFirstScan)
{
	const auto& ref = reference();
	TempDir t("outcheck");
	const std::string file = t.write("file", "x"), out = file + "/sub";
	// In process: no scan was processed.
	gbaram_apps::SlamApp app;
	const char* argv[] = {"gbaram-slam", "--quiet",		  "--out",
						  out.c_str(),	 ref.ini.c_str(), ref.data.c_str()};
	ASSERT_TRUE(app.initialize(6, argv));
	const std::string msg = gbaram_test::errorOf([&] { app.run(); });
	EXPECT_EQ(msg.rfind("output folder '" + out + "': cannot create it: ", 0), 0u) << msg;
	EXPECT_TRUE(app.builder().trajectory().empty()) << "a scan was processed first";
	// The program: exit 1, one line naming the folder.
	const auto r = gbaram_test::runProgram(
		slamBinary(), {"--quiet", "--out", out, ref.ini, ref.data}, t.dir.string());
	EXPECT_EQ(r.code, 1);
	EXPECT_EQ(r.err, "gbaram-slam: error: " + msg + "\n");
	EXPECT_EQ(r.out, "");
}

TEST(OutputFolderCheck, ReadOnlyFolderFailsBeforeTheFirstScan)
{
	if (::geteuid() == 0) GTEST_SKIP() << "root writes into a 0500 folder (CI runs as root)";
	const auto& ref = reference();
	TempDir t("outcheck");
	const std::string ro = t.path("ro");
	fs::create_directory(ro);
	fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
	const auto r2 = gbaram_test::runProgram(
		slamBinary(), {"--quiet", "--out", ro, ref.ini, ref.data}, t.dir.string());
	fs::permissions(ro, fs::perms::owner_all);
	EXPECT_EQ(r2.code, 1);
	EXPECT_EQ(
		r2.err,
		"gbaram-slam: error: output folder '" + ro + "': cannot write in it: Permission denied\n");
}
