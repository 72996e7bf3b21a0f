/* Hostile configurations and logs through the real gbaram-slam (issue 12,
 * items 1, 3 and 4): values that passed validation but exhausted the
 * machine or overflowed are refused at start-up with one line naming the
 * key; a map that would outgrow [GBARAM] memory_limit_mb stops the run
 * with one line, the outputs for the scans before written. Each run is in
 * a shell limited to 2 GiB of address space and 120 s: it must neither die
 * of allocation nor hang. */
#include <AddressLimit.h>
#include <Program.h>
#include <TempDir.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

using gbaram_test::TempDir;

namespace
{
/** Range from (x, y) along `a` to the walls of the room [-4, 4] x [-3, 3]. */
double rangeInRoom(double x, double y, double a)
{
	const double c = std::cos(a), s = std::sin(a);
	double r = 1e9;
	if (c > 1e-9) r = std::min(r, (4 - x) / c);
	if (c < -1e-9) r = std::min(r, (-4 - x) / c);
	if (s > 1e-9) r = std::min(r, (3 - y) / s);
	if (s < -1e-9) r = std::min(r, (-3 - y) / s);
	return r;
}

/** A ROBOTLASER1 line (181 beams over 180 degrees) seen from (x, y, th),
 * with the robot pose written as (ox, oy, th). */
std::string scanLine(double t, double x, double y, double th, double ox, double oy)
{
	std::string l = "ROBOTLASER1 0 -1.570796 3.141593 0.017453 20 0.01 0 181";
	for (int i = 0; i < 181; i++)
		l += " " + std::to_string(rangeInRoom(x, y, th - M_PI / 2 + i * M_PI / 180));
	const std::string pose = std::to_string(ox) + " " + std::to_string(oy) + " " +
		std::to_string(th);
	return l + " 0 " + pose + " " + pose + " 0 0 0 0 0 " + std::to_string(t) + " h " +
		std::to_string(t) + "\n";
}

/** 30 scans along x, at 5 cm per scan; `extra(i)` may replace line i. */
std::string roomLog(const std::function<std::string(int)>& extra = {})
{
	std::string log;
	for (int i = 0; i < 30; i++)
	{
		const std::string e = extra ? extra(i) : std::string();
		log += e.empty() ? scanLine(100 + 0.2 * i, -1 + 0.05 * i, 0, 0, -1 + 0.05 * i, 0) : e;
	}
	return log;
}

struct SlamRun
{
	gbaram_test::ProgramResult r;
	std::string out;
};

/** gbaram-slam with `ini` on `log`, in a shell limited to 2 GiB of address
 * space and 120 s. */
SlamRun slam(
	const TempDir& tmp, const std::string& ini, const std::string& log,
	const std::vector<std::string>& extraArgs = {})
{
	const std::string bin = gbaram_test::programPath("apps/gbaram-slam");
	const std::string iniPath = tmp.write("run.ini", ini), logPath = tmp.write("log.clf", log);
	SlamRun run;
	run.out = tmp.path("out");
	std::string cmd = gbaram_test::addressLimitShellPrefix(2ull << 30) + "exec timeout 120 " +
		gbaram_test::shellQuoted(bin) + " --quiet --out " + gbaram_test::shellQuoted(run.out);
	for (const auto& a : extraArgs) cmd += " " + gbaram_test::shellQuoted(a);
	cmd += " " + gbaram_test::shellQuoted(iniPath) + " " + gbaram_test::shellQuoted(logPath);
	run.r = gbaram_test::runProgram("/bin/sh", {"-c", cmd}, tmp.dir.string());
	return run;
}

bool built()
{
	return gbaram_test::fileExists(gbaram_test::programPath("apps/gbaram-slam"));
}

/** Lines of a text file that are not comments. */
std::size_t dataLines(const std::string& text)
{
	std::size_t n = 0;
	for (std::size_t b = 0, e; b < text.size(); b = e + 1)
	{
		e = text.find('\n', b);
		if (e == std::string::npos) e = text.size();
		if (e > b && text[b] != '#') n++;
	}
	return n;
}

void expectOneLineError(const gbaram_test::ProgramResult& r, const std::string& part)
{
	EXPECT_EQ(r.code, 1) << r.err;
	EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
	EXPECT_EQ(r.err.rfind("gbaram-slam: error: ", 0), 0u) << r.err;
	EXPECT_NE(r.err.find(part), std::string::npos) << "no '" << part << "' in: " << r.err;
}
}  // namespace

TEST(HostileConfig, ValuesThatWouldExhaustTheMachineAreRefusedNamingTheKey)
{
	if (!built()) GTEST_SKIP() << "gbaram-slam not built";
	TempDir tmp("hostile_cfg");
	const std::vector<std::pair<std::string, std::string>> cases = {
		{"[SSGA]\npopulation = 1e9\n", "[SSGA] population"},
		{"[SSGA]\npopulation = -1\n", "[SSGA] population"},
		{"[SSGA]\nmax_offspring = 1e12\n", "[SSGA] max_offspring"},
		{"[GRID]\nresolution = 1e-9\n", "[GRID] resolution"},
		{"[GRID]\nresolution = 1e-4\n", "[GRID] resolution"},
		{"[GRID]\nresolution = 0.05abc\n", "[GRID] resolution: '0.05abc' is not a number"},
		{"[GRID]\ngrid_update = table1\nalpha_res = 1e6\n", "[GRID] alpha_res"},
		{"[GRID]\nresolution = 0.005\nfield_sigma = 2\n", "[GRID] field_sigma"},
		{"[MATCHER]\nseed_rotation_step_deg = 1e-9\n", "[MATCHER] seed_rotation_step_deg"},
		{"[ARAM]\nlaser.dim = 1e9\n", "[ARAM] laser.dim"},
		{"[GBARAM]\nseed = -1\n", "[GBARAM] seed"},
		{"[GBARAM]\ncv_max_speed = inf\n", "[GBARAM] cv_max_speed"},
		{"[LOOP_CLOSURE]\nsearch_radius = 1e300\n", "[LOOP_CLOSURE] search_radius"},
		// MRPT's read_int() would read these as 12 and as a wrapped value.
		{"[MappingApplication]\nmax_scans = 12abc\n",
		 "[MappingApplication] max_scans: '12abc' is not a number"},
		{"[MappingApplication]\nrawlog_offset = -1\n", "[MappingApplication] rawlog_offset"},
		{"[MappingApplication]\nrawlog_offset = 1e30\n", "[MappingApplication] rawlog_offset"},
		// Allowed alone, but the first grid (2000 x 2000 cells) is over a
		// 16 MiB budget.
		{"[GBARAM]\nmemory_limit_mb = 16\n[GRID]\nresolution = 0.005\n",
		 "[GRID] resolution: the options need about"}};
	for (const auto& [ini, key] : cases)
	{
		SCOPED_TRACE(ini);
		const SlamRun run = slam(tmp, ini, roomLog());
		expectOneLineError(run.r, key);
		EXPECT_NE(run.r.err.find("run.ini"), std::string::npos) << run.r.err;
	}
}

TEST(HostileConfig, AMapOutgrowingTheMemoryLimitStopsWithOutputsWritten)
{
	if (!built()) GTEST_SKIP() << "gbaram-slam not built";
	TempDir tmp("hostile_cfg");
	// Scan 20's odometry jumps 90 km (inside the readers' 100 km bound):
	// with odometry on, the map would grow to 90 km x 20 m. The odometry
	// recheck would let the laser overrule the jump, so it is off here.
	const std::string log = roomLog(
		[](int i) { return i >= 20 ? scanLine(100 + 0.2 * i, 0, 0, 0, 90000, 0) : std::string(); });
	const SlamRun run = slam(
		tmp, "[GBARAM]\nseed = 3\nodometry_recheck_drop = 0\n", log, {"--odometry", "on"});
	expectOneLineError(run.r, "log.clf:21: the map would grow to ");
	EXPECT_NE(run.r.err.find("memory_limit_mb = 2048"), std::string::npos) << run.r.err;
	const std::string traj = gbaram_test::readFile(run.out + "/trajectory.txt");
	EXPECT_FALSE(traj.empty()) << "the outputs for the scans before must be written";
	EXPECT_EQ(dataLines(traj), 20u) << traj;
}

TEST(HostileConfig, HostileLogNumbersGiveNoNonFiniteOutput)
{
	if (!built()) GTEST_SKIP() << "gbaram-slam not built";
	TempDir tmp("hostile_cfg");
	const std::vector<std::string> values = {"nan", "inf", "-inf", "3.4e38", "4294967296"};
	std::size_t k = 0;
	const std::string log = roomLog([&](int i) -> std::string {
		if (i < 3 || i % 2) return {};
		// Every other line from 4 on has one hostile number somewhere.
		std::string l = scanLine(100 + 0.2 * i, -1 + 0.05 * i, 0, 0, -1 + 0.05 * i, 0);
		std::vector<std::string> tok;
		for (std::size_t b = 0, e; b < l.size(); b = e + 1)
		{
			e = l.find_first_of(" \n", b);
			tok.push_back(l.substr(b, e - b));
		}
		// start angle, resolution, max range, a pose field, ipc_timestamp.
		const std::size_t fields[] = {2, 4, 5, 191, 193, 195, 202};
		tok[fields[k % 7]] = values[k % values.size()];
		k++;
		std::string out;
		for (const auto& t : tok) out += (out.empty() ? "" : " ") + t;
		return out + "\n";
	});
	const SlamRun run = slam(tmp, "[GBARAM]\nseed = 3\n", log);
	EXPECT_EQ(run.r.code, 0) << run.r.err;
	const std::string traj = gbaram_test::readFile(run.out + "/trajectory.txt");
	ASSERT_FALSE(traj.empty());
	for (const char* bad : {"nan", "inf", "922337203685"})
		EXPECT_EQ(traj.find(bad), std::string::npos) << bad << " in\n" << traj;
	const std::string printed = run.r.out + run.r.err;
	EXPECT_NE(printed.find("records skipped for unusable numbers"), std::string::npos) << printed;
}
