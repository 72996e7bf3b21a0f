/* gbaram-localize and gbaram-slam --continue end to end: a map folder made
 * by gbaram-slam on part of the simulated loop, a later pass over the same
 * stretch localized on it (with and without --initial-pose) or mapped on,
 * and the bad inputs of issue 13 (missing or incomplete MAPDIR, bad
 * --initial-pose, another laser): one-line errors, exit 1 or 2, and the
 * map folder never modified. */
#include <gbaram_apps/localize/LocalizeApp.h>
#include <gbaram_apps/run/SlamApp.h>
#include <gtest/gtest.h>
#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/serialization/CArchive.h>
#include <nlohmann/json.hpp>

#include <Files.h>
#include <Program.h>
#include <SimWorld.h>
#include <TempDir.h>

#include <filesystem>
#include <functional>
#include <sstream>

namespace
{
namespace fs = std::filesystem;
using gbaram_test::TempDir;

const char* kIni =
	"[GBARAM]\n"
	"seed = 5\n"
	"[SSGA]\n"
	"population = 60\n";

/** Scans [from, to) of the simulated loop's second and first lap. */
struct Sim
{
	mrpt_gbaram::Trajectory gt;
	std::vector<mrpt::obs::CObservation2DRangeScan::Ptr> scans;
	std::size_t lap = 0;  //!< scans in one lap
};

const Sim& sim()
{
	static const Sim s = [] {
		Sim r;
		gbaram_test::TrajectoryOptions to;
		to.loops = 2;
		to.t0 = 100.0;
		r.gt = gbaram_test::makeLoopTrajectory(to);
		r.lap = r.gt.size() / 2;
		gbaram_test::ScanSimOptions so;
		so.beams = 241;
		so.rangeNoiseStd = 0.01;
		const auto world = gbaram_test::makeCorridorLoopWorld();
		// Only the stretches the tests use: the first 400 scans of each lap.
		mrpt_gbaram::Trajectory part;
		for (std::size_t i = 0; i < r.gt.size(); i++)
			if (i % r.lap < 400) part.push_back(r.gt[i]);
		r.gt = part;
		r.scans = gbaram_test::simulateScans(world, r.gt, so);
		r.lap = 400;
		return r;
	}();
	return s;
}

/** An observations-only MRPT rawlog of scans [from, to). */
void writeRawlog(const std::string& path, std::size_t from, std::size_t to, std::size_t beams = 0)
{
	mrpt::io::CFileGZOutputStream f(path);
	auto a = mrpt::serialization::archiveFrom(f);
	for (std::size_t i = from; i < to; i++)
	{
		auto s = mrpt::obs::CObservation2DRangeScan::Create(*sim().scans[i]);
		if (beams) s->resizeScan(beams);
		a << *s;
	}
}

/** Names and contents of every file under `dir`. */
std::size_t folderHash(const fs::path& dir)
{
	std::string all;
	for (const auto& e : fs::recursive_directory_iterator(dir))
		if (e.is_regular_file())
			all += e.path().string() + "\n" + gbaram_test::readFile(e.path().string());
	return std::hash<std::string>()(all);
}

template <class App>
bool init(App& app, std::vector<std::string> args)
{
	args.insert(args.begin(), "prog");
	std::vector<const char*> argv;
	for (const auto& a : args) argv.push_back(a.c_str());
	return app.initialize(static_cast<int>(argv.size()), argv.data());
}

/** The map folder, made once: gbaram-slam on the first lap's stretch. */
struct Fixture
{
	TempDir tmp{"localize_app"};
	std::string ini, map, second, firstLap;
	Fixture()
	{
		ini = tmp.write("run.ini", kIni);
		firstLap = tmp.path("first.rawlog");
		second = tmp.path("second.rawlog");
		writeRawlog(firstLap, 0, sim().lap);
		// The second lap over the first 300 scans of the mapped stretch.
		writeRawlog(second, sim().lap + 20, sim().lap + 320);
		map = tmp.path("map");
		gbaram_apps::SlamApp app;
		if (!init(app, {"--quiet", "--out", map, ini, firstLap}) || app.run() != 0)
			throw std::runtime_error("mapping failed");
	}
};

const Fixture& fixture()
{
	static const Fixture f;
	return f;
}

std::size_t lines(const std::string& path)
{
	std::istringstream in(gbaram_test::readFile(path));
	std::string l;
	std::size_t n = 0;
	while (std::getline(in, l)) n += (!l.empty() && l[0] != '#') ? 1 : 0;
	return n;
}

std::size_t countLines(const std::string& s)
{
	std::size_t n = 0;
	for (const char c : s) n += c == '\n' ? 1 : 0;
	return n;
}

}  // namespace

TEST(LocalizeApp, SecondPassIsLocalizedWithoutInitialPoseAndTheMapIsUntouched)
{
	const auto& f = fixture();
	const std::size_t before = folderHash(f.map);
	TempDir tmp("localize_out");
	const std::string out = tmp.path("out");
	gbaram_apps::LocalizeApp app;
	ASSERT_TRUE(init(app, {"--quiet", "--out", out, f.ini, f.map, f.second}));
	ASSERT_EQ(app.run(), 0);
	EXPECT_EQ(folderHash(f.map), before);

	const auto j = nlohmann::json::parse(gbaram_test::readFile(out + "/localization.json"));
	EXPECT_EQ(j.at("scans").get<std::size_t>(), 300u);
	const auto posed = j.at("localized_scans").get<std::size_t>();
	// A fix needs [LOCALIZATION] fix_distance (1 m) of travel confirmed: 2 s
	// (20 scans) at 0.5 m/s, plus the first search's scans.
	EXPECT_GE(posed, 270u);
	EXPECT_EQ(lines(out + "/trajectory.txt"), posed);
	ASSERT_FALSE(j.at("first_fix_s").is_null());
	EXPECT_LE(j.at("first_fix_s").get<double>(), 5.0);
	EXPECT_GE(j.at("relocalizations").get<int>(), 1);
	for (const char* k : {"lost_episodes", "realtime_factor", "config", "seed"})
		EXPECT_TRUE(j.contains(k)) << k;
	EXPECT_EQ(j.at("seed").get<int>(), 5);
	EXPECT_TRUE(fs::is_regular_file(out + "/trajectory.png"));
	// Poses in the map's frame (the map starts at the truth's first pose).
	const auto& traj = app.builder().trajectory();
	ASSERT_FALSE(traj.empty());
	const auto& gt0 = sim().gt[0].pose;
	for (const auto& e : traj)
	{
		const std::size_t i = sim().lap + 20 +
			static_cast<std::size_t>(std::lround((e.t - sim().gt[sim().lap + 20].t) * 10.0));
		ASSERT_LT(i, sim().gt.size());
		const auto& g = sim().gt[i].pose;
		// The map frame is the first scan's pose (heading +x, as the truth's).
		EXPECT_LT(std::hypot(e.pose.x - (g.x - gt0.x), e.pose.y - (g.y - gt0.y)), 0.5) << e.t;
	}
}

TEST(LocalizeApp, InitialPoseGivesAFixOnTheFirstScan)
{
	const auto& f = fixture();
	TempDir tmp("localize_pose");
	const std::string out = tmp.path("out");
	const auto& g = sim().gt[sim().lap + 20].pose;
	const auto& gt0 = sim().gt[0].pose;
	std::ostringstream pose;
	pose << (g.x - gt0.x) << "," << (g.y - gt0.y) << "," << mrpt::RAD2DEG(g.phi - gt0.phi);
	gbaram_apps::LocalizeApp app;
	ASSERT_TRUE(
		init(app, {"--quiet", "--initial-pose", pose.str(), "--out", out, f.ini, f.map, f.second}));
	ASSERT_EQ(app.run(), 0);
	const auto j = nlohmann::json::parse(gbaram_test::readFile(out + "/localization.json"));
	EXPECT_EQ(j.at("first_fix_s").get<double>(), 0.0);
	EXPECT_GE(j.at("localized_scans").get<std::size_t>(), 297u);
	EXPECT_EQ(j.at("relocalizations").get<int>(), 0);
}

TEST(LocalizeApp, BadInputIsOneLineExitOneOrTwoAndTheMapIsUntouched)
{
	const auto& f = fixture();
	const std::size_t before = folderHash(f.map);
	TempDir tmp("localize_bad");
	const std::string prog = gbaram_test::programPath("apps/gbaram-localize");
	auto run = [&](const std::vector<std::string>& args) {
		return gbaram_test::runProgram(prog, args, tmp.dir.string());
	};
	const std::string out = tmp.path("out");
	struct Case
	{
		std::vector<std::string> args;
		int code;
		std::string names;
	};
	// A map folder without its keyframes.
	const std::string partial = tmp.path("partial");
	fs::copy(f.map, partial);
	fs::remove(partial + "/map.simplemap");
	const std::string otherLaser = tmp.path("other.rawlog");
	writeRawlog(otherLaser, sim().lap + 20, sim().lap + 40, 181);
	const std::vector<Case> cases = {
		{{"--out", out, f.ini, tmp.path("nomap"), f.second}, 1, "nomap"},
		{{"--out", out, f.ini, partial, f.second}, 1, "map.simplemap"},
		{{"--initial-pose", "1,2", "--out", out, f.ini, f.map, f.second}, 2, "--initial-pose"},
		{{"--initial-pose", "1,2,x", "--out", out, f.ini, f.map, f.second}, 2, "--initial-pose"},
		{{"--initial-pose", "900,2,0", "--out", out, f.ini, f.map, f.second}, 2, "--initial-pose"},
		{{"--out", out, f.ini, f.map, otherLaser}, 1, "laser differs"},
		{{"--out", f.map, f.ini, f.map, f.second}, 2, "--out"},
	};
	for (const auto& c : cases)
	{
		auto args = c.args;
		args.insert(args.begin(), "--quiet");
		const auto r = run(args);
		EXPECT_EQ(r.code, c.code) << c.names << ": " << r.err;
		EXPECT_EQ(countLines(r.err), 1u) << r.err;
		EXPECT_NE(r.err.find(c.names), std::string::npos) << r.err;
		EXPECT_EQ(folderHash(f.map), before) << c.names;
	}
}

TEST(LocalizeApp, ContinueMergesBothSessionsKeepingPlaceIds)
{
	const auto& f = fixture();
	const std::size_t before = folderHash(f.map);
	TempDir tmp("localize_continue");
	const std::string out = tmp.path("out");
	gbaram_apps::SlamApp app;
	ASSERT_TRUE(init(app, {"--quiet", "--continue", f.map, "--out", out, f.ini, f.second}));
	ASSERT_EQ(app.run(), 0);
	EXPECT_EQ(folderHash(f.map), before);
	const auto saved = gbaram_apps::loadHybridMap(f.map);
	const auto merged = gbaram_apps::loadHybridMap(out);
	ASSERT_GE(merged.topology.numPlaces(), saved.topology.numPlaces());
	for (std::size_t j = 0; j < saved.topology.numPlaces(); j++)
		EXPECT_EQ(merged.topology.place(j).first_seen, saved.topology.place(j).first_seen);
	EXPECT_LE(
		merged.topology.numPlaces() - saved.topology.numPlaces(), saved.topology.numPlaces() / 2);
	ASSERT_GT(merged.trajectory.size(), saved.trajectory.size() + 250);
	for (std::size_t i = 0; i < saved.trajectory.size(); i++)
		EXPECT_EQ(merged.trajectory[i].t, saved.trajectory[i].t);
	// An earlier session cannot continue a later map.
	TempDir tmp2("localize_continue_early");
	gbaram_apps::SlamApp early;
	ASSERT_TRUE(
		init(early, {"--quiet", "--continue", out, "--out", tmp2.path("o"), f.ini, f.firstLap}));
	EXPECT_THROW(early.run(), std::runtime_error);
}
