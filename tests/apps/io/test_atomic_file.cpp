/* The atomic writers (AtomicFile.h, saveImageAtomically) on a "full disk":
 * RLIMIT_FSIZE (FileSizeLimit.h) makes the kernel fail the writes past a
 * size, whatever library writes. A failed write must leave the old file
 * untouched (or none), no temporary file, and an error naming the target;
 * the PNG check must catch every cut; the output folder check must fail
 * up front with one line naming the folder. */
#include <ErrorOf.h>
#include <FileSizeLimit.h>
#include <MapFiles.h>
#include <TempDir.h>
#include <gbaram_apps/io/AtomicFile.h>
#include <gbaram_apps/io/HybridMap.h>
#include <gbaram_apps/io/OutputFolder.h>
#include <gbaram_apps/io/PngCheck.h>
#include <gtest/gtest.h>
#include <mrpt/io/zip.h>

#include <sys/stat.h>
#include <unistd.h>

#include <random>

namespace fs = std::filesystem;
using gbaram_test::errorOf;
using gbaram_test::FileSizeLimit;
using gbaram_test::readFile;
using gbaram_test::TempDir;

namespace
{
/** Files in `dir` whose name starts with ".tmp.". */
std::vector<std::string> tempFiles(const fs::path& dir)
{
	std::vector<std::string> t;
	for (const auto& n : gbaram_test::filesIn(dir))
		if (n.rfind(".tmp.", 0) == 0) t.push_back(n);
	return t;
}

/** A picture that does not compress (random pixels): its PNG is large. */
mrpt::img::CImage noiseImage(int w, int h, unsigned seed)
{
	mrpt::img::CImage img(w, h, mrpt::img::CH_RGB);
	std::mt19937 rng(seed);
	for (int y = 0; y < h; y++)
		for (int x = 0; x < w; x++)
			img.setPixel(x, y, mrpt::img::TColor(rng() & 255, rng() & 255, rng() & 255));
	return img;
}

mrpt::maps::COccupancyGridMap2D someGrid()
{
	mrpt::maps::COccupancyGridMap2D g(-20, 20, -20, 20, 0.05f);
	std::mt19937 rng(3);
	for (unsigned y = 0; y < g.getSizeY(); y++)
		for (unsigned x = 0; x < g.getSizeX(); x++)
			if (rng() % 3 == 0) g.setCell(x, y, static_cast<float>(rng() % 100) / 100.0f);
	return g;
}
}  // namespace

TEST(AtomicFile, WritesAndReplacesWholeFiles)
{
	TempDir t("atomic");
	const std::string p = t.path("a.txt");
	gbaram_apps::writeTextAtomically(p, "first\n");
	gbaram_apps::writeTextAtomically(p, "second\n");
	EXPECT_EQ(readFile(p), "second\n");
	const std::string bin("a\0b\xff", 4);
	gbaram_apps::writeBytesAtomically(t.path("b.bin"), bin);
	EXPECT_EQ(readFile(t.path("b.bin")), bin);
	EXPECT_TRUE(tempFiles(t.dir).empty());
	// A relative path: the folder is the current one.
	const auto cwd = fs::current_path();
	fs::current_path(t.dir);
	gbaram_apps::writeTextAtomically("rel.txt", "x");
	fs::current_path(cwd);
	EXPECT_EQ(readFile(t.path("rel.txt")), "x");
}

TEST(AtomicFile, FailedTextWriteKeepsTheOldFileAndNamesIt)
{
	TempDir t("atomic");
	const std::string p = t.path("summary.json");
	gbaram_apps::writeTextAtomically(p, "old");
	std::string msg;
	{
		FileSizeLimit full(1000);
		msg = errorOf([&] { gbaram_apps::writeTextAtomically(p, std::string(5000, 'a')); });
	}
	EXPECT_EQ(msg.rfind("cannot write '" + p + "': write failed after 1000 of 5000 bytes", 0), 0u)
		<< msg;
	EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
	EXPECT_EQ(readFile(p), "old");
	EXPECT_TRUE(tempFiles(t.dir).empty());
	// No old file: none afterwards either.
	{
		FileSizeLimit full(10);
		errorOf([&] { gbaram_apps::writeTextAtomically(t.path("new.txt"), "0123456789ab"); });
	}
	EXPECT_FALSE(fs::exists(t.path("new.txt")));
	EXPECT_TRUE(tempFiles(t.dir).empty());
}

TEST(AtomicFile, GzipReadsBackAndAFailedOneKeepsTheOldFile)
{
	TempDir t("atomic");
	std::string bytes;
	std::mt19937 rng(5);
	for (int i = 0; i < 100000; i++) bytes += static_cast<char>(rng() % 7 == 0 ? rng() : 'a');
	const std::string gz = gbaram_apps::gzipBytes(bytes.data(), bytes.size());
	std::vector<uint8_t> in(gz.begin(), gz.end()), out;
	ASSERT_TRUE(mrpt::io::zip::decompress_gz_data_block(in, out));
	EXPECT_EQ(std::string(out.begin(), out.end()), bytes);
	EXPECT_EQ(static_cast<unsigned char>(gz[0]), 0x1f);	 // a gzip header
	EXPECT_EQ(static_cast<unsigned char>(gz[1]), 0x8b);

	const auto grid = someGrid();
	const std::string p = t.path("grid.gridmap.gz");
	gbaram_apps::writeGzAtomically(p, grid);
	const auto size = fs::file_size(p);
	const auto back = gbaram_apps::loadGridFile(p);
	ASSERT_EQ(back.getSizeX(), grid.getSizeX());
	ASSERT_EQ(back.getSizeY(), grid.getSizeY());
	for (unsigned i = 0; i < grid.getSizeX(); i += 7)
		EXPECT_EQ(back.getCell(i, i), grid.getCell(i, i));
	std::string msg;
	{
		// One byte short: the last bytes go out when the file is closed.
		FileSizeLimit full(size - 1);
		msg = errorOf([&] { gbaram_apps::writeGzAtomically(p, someGrid()); });
	}
	EXPECT_EQ(msg.rfind("cannot write '" + p + "': write failed", 0), 0u) << msg;
	EXPECT_EQ(gbaram_apps::loadGridFile(p).getSizeX(), grid.getSizeX()) << "the old file";
	EXPECT_TRUE(tempFiles(t.dir).empty());
}

TEST(AtomicFile, CutPngIsNotRenamedIntoPlace)
{
	TempDir t("atomic");
	const std::string p = t.path("hybrid.png");
	gbaram_apps::saveImageAtomically(p, noiseImage(60, 40, 1));
	const std::string old = readFile(p);
	ASSERT_EQ(gbaram_apps::pngProblem(old), "");
	EXPECT_EQ(gbaram_test::mapFileProblem(p), "");
	std::string msg;
	{
		FileSizeLimit full(20000);	// the new picture is ~300 kB
		msg = errorOf([&] { gbaram_apps::saveImageAtomically(p, noiseImage(300, 300, 2)); });
	}
	EXPECT_EQ(msg.rfind("cannot write '" + p + "': ", 0), 0u) << msg;
	EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
	EXPECT_EQ(readFile(p), old) << "the old picture stays";
	EXPECT_TRUE(tempFiles(t.dir).empty());
	gbaram_apps::saveImageAtomically(p, noiseImage(300, 300, 2));  // room again
	const auto size = fs::file_size(p);
	EXPECT_GT(size, 200000u);
	EXPECT_EQ(gbaram_test::mapFileProblem(p), "");
	// One byte short: libpng's last bytes are flushed at fclose, whose
	// failure OpenCV does not report; the read-back check catches it.
	const std::string before = readFile(p);
	{
		FileSizeLimit full(size - 1);
		msg = errorOf([&] { gbaram_apps::saveImageAtomically(p, noiseImage(300, 300, 2)); });
	}
	EXPECT_EQ(msg.rfind("cannot write '" + p + "': ", 0), 0u) << msg;
	EXPECT_EQ(readFile(p), before);
	EXPECT_TRUE(tempFiles(t.dir).empty());
}

TEST(PngCheck, EveryCutAndEveryBitErrorIsFound)
{
	TempDir t("png");
	gbaram_apps::saveImageAtomically(t.path("a.png"), noiseImage(20, 10, 3));
	const std::string png = readFile(t.path("a.png"));
	ASSERT_GT(png.size(), 100u);
	ASSERT_EQ(gbaram_apps::pngProblem(png), "");
	for (std::size_t n = 0; n < png.size(); n++)
		EXPECT_NE(gbaram_apps::pngProblem(png.substr(0, n)), "") << "cut at " << n;
	for (std::size_t i = 8; i < png.size(); i += 13)
	{
		std::string bad = png;
		bad[i] = static_cast<char>(bad[i] ^ 0x10);
		EXPECT_NE(gbaram_apps::pngProblem(bad), "") << "byte " << i << " changed";
	}
	EXPECT_EQ(gbaram_apps::pngProblem(png + "x"), "data after IEND");
	EXPECT_EQ(gbaram_apps::pngProblem(""), "empty file");
	EXPECT_EQ(gbaram_apps::pngProblem(std::string(png.size(), '\0')), "no PNG signature");
}

TEST(OutputFolder, CheckedForWritingUpFront)
{
	TempDir t("outcheck");
	const std::string fresh = t.path("a/b/out");
	EXPECT_NO_THROW(gbaram_apps::checkOutputFolder(fresh));
	EXPECT_TRUE(fs::is_directory(fresh));
	EXPECT_TRUE(gbaram_test::filesIn(fresh).empty()) << "no probe file left";

	const std::string file = t.write("file", "x");
	const std::string under = file + "/sub";
	const std::string msg = errorOf([&] { gbaram_apps::checkOutputFolder(under); });
	EXPECT_EQ(msg.rfind("output folder '" + under + "': cannot create it: ", 0), 0u) << msg;
	EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
	EXPECT_EQ(
		errorOf([&] {
			gbaram_apps::checkOutputFolder(file);
		}).rfind("output folder '" + file + "': cannot create it: ", 0),
		0u);
	// /proc takes no folders, also for root.
	EXPECT_EQ(
		errorOf([&] {
			gbaram_apps::checkOutputFolder("/proc/gbaram-out");
		}).rfind("output folder '/proc/gbaram-out': cannot create it: ", 0),
		0u);
}

TEST(OutputFolder, ReadOnlyFolderIsRefused)
{
	if (::geteuid() == 0) GTEST_SKIP() << "root writes into a 0500 folder (CI runs as root)";
	TempDir t("outcheck");
	const std::string ro = t.path("ro");
	fs::create_directory(ro);
	::chmod(ro.c_str(), 0500);
	EXPECT_EQ(
		errorOf([&] { gbaram_apps::checkOutputFolder(ro); }),
		"output folder '" + ro + "': cannot write in it: Permission denied");
	::chmod(ro.c_str(), 0700);
}
