/* The command line every app shares (gbaram_apps::AppBase on CLI11): each
 * built program answers --help and --version, rejects an unknown option
 * with exit code 2 and one line "<name>: error: ..." (the name once), takes
 * `--opt=value`, and tells a usage error (2) from bad input (1). Then
 * AppBase itself: runApp()'s exit codes and messages, and the unknown-key
 * warnings of an app's own INI sections. */
#include <ErrorOf.h>
#include <Program.h>
#include <TempDir.h>
#include <gbaram_apps/run/AppBase.h>
#include <gbaram_apps/run/CliOptions.h>
#include <gbaram_apps/run/LocalizationConfig.h>
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt_gbaram/version.h>

#include <algorithm>
#include <string>
#include <vector>

using gbaram_test::ProgramResult;
using gbaram_test::TempDir;

namespace
{
/** Program name -> path under the build folder. */
const std::vector<std::pair<std::string, std::string>> kPrograms = {
	{"gbaram-slam", "apps/gbaram-slam"},
	{"gbaram-slam-live", "apps/gbaram-slam-live"},
	{"gbaram-plan", "apps/gbaram-plan"},
	{"gbaram-eval", "apps/gbaram-eval"},
	{"gbaram-export", "apps/gbaram-export"},
	{"gbaram-bench", "apps/gbaram-bench"},
	{"scip-emulator", "tools/scip-emulator/scip-emulator"},
	{"gbaram-live-lag", "tools/live-lag/gbaram-live-lag"},
};

/** Runs the program `name` with `args` (skips the test if it is not built). */
ProgramResult run(const TempDir& tmp, const std::string& name, const std::vector<std::string>& args)
{
	for (const auto& [n, rel] : kPrograms)
		if (n == name)
			return gbaram_test::runProgram(gbaram_test::programPath(rel), args, tmp.dir.string());
	ADD_FAILURE() << "unknown program " << name;
	return {};
}

bool built(const std::string& rel)
{
	return gbaram_test::fileExists(gbaram_test::programPath(rel));
}
}  // namespace

TEST(AppCli, EveryProgramAnswersHelpAndVersion)
{
	TempDir tmp("appcli");
	for (const auto& [name, rel] : kPrograms)
	{
		SCOPED_TRACE(name);
		if (!built(rel)) continue;
		auto r = run(tmp, name, {"--help"});
		EXPECT_EQ(r.code, 0) << r.err;
		EXPECT_EQ(r.out.rfind("Usage: " + name, 0), 0u) << r.out;
		EXPECT_NE(r.out.find("--version"), std::string::npos) << r.out;
		EXPECT_NE(r.out.find("Exit code"), std::string::npos) << r.out;
		EXPECT_EQ(r.err, "");
		r = run(tmp, name, {"--version"});
		EXPECT_EQ(r.code, 0) << r.err;
		EXPECT_EQ(r.out, name + " " + MRPT_GBARAM_VERSION + "\n");
	}
}

TEST(AppCli, UnknownOptionIsAUsageErrorWithTheNameOnce)
{
	TempDir tmp("appcli");
	for (const auto& [name, rel] : kPrograms)
	{
		SCOPED_TRACE(name);
		if (!built(rel)) continue;
		for (const char* opt : {"--no-such-option", "--no-such-option=3"})
		{
			const auto r = run(tmp, name, {opt, "x.ini"});
			EXPECT_EQ(r.code, 2) << r.out << r.err;
			EXPECT_EQ(r.err, name + ": error: unknown option --no-such-option (see --help)\n");
			EXPECT_EQ(r.out, "");
		}
	}
}

TEST(AppCli, BadOptionValuesExit2InEitherForm)
{
	TempDir tmp("appcli");
	struct Case
	{
		std::string name;
		std::vector<std::string> args;
		std::string error;
	};
	const std::vector<Case> cases = {
		{"gbaram-slam",
		 {"--odometry=maybe", "c.ini"},
		 "--odometry: expected 'on' or 'off', got 'maybe'"},
		{"gbaram-slam",
		 {"c.ini", "--max-scans", "-2"},
		 "--max-scans: expected a non-negative integer, got '-2'"},
		{"gbaram-slam-live",
		 {"c.ini", "--duration=0"},
		 "--duration: expected seconds > 0, got '0'"},
		{"gbaram-slam-live",
		 {"c.ini", "--seed", "x"},
		 "--seed: expected a non-negative integer, got 'x'"},
		{"gbaram-plan",
		 {"m", "--from-place=x", "--to-place=1"},
		 "--from-place: expected a place id (integer), got 'x'"},
		{"gbaram-export",
		 {"m", "--format=zip"},
		 "--format: expected ros, tum, 3dscene or all, got 'zip'"},
		{"gbaram-bench", {"--jobs=0", "s.ini"}, "--jobs: expected an integer 1..64, got '0'"},
		{"scip-emulator", {"--port=70000"}, "--port: expected an integer 0..65535, got '70000'"},
		{"scip-emulator",
		 {"--fault", "1:zap:2"},
		 "--fault: unknown fault 'zap' (disconnect, stall, garbage, checksum, short, cut, "
		 "hangup)"},
		{"scip-emulator",
		 {"--at-end=never"},
		 "--at-end: expected idle, close or reset, got 'never'"},
		{"gbaram-live-lag", {"--beams=5"}, "--beams: expected an integer 10..9999, got '5'"},
		{"gbaram-live-lag", {"--out"}, "--out: missing value"},
	};
	for (const auto& c : cases)
	{
		SCOPED_TRACE(c.name + " " + c.args.front());
		const auto r = run(tmp, c.name, c.args);
		EXPECT_EQ(r.code, 2) << r.err;
		EXPECT_EQ(r.err, c.name + ": error: " + c.error + "\n");
	}
}

TEST(AppCli, BadInputExits1)
{
	TempDir tmp("appcli");
	const std::string missing = tmp.path("missing.ini");
	for (const std::string name : {"gbaram-slam", "gbaram-slam-live", "gbaram-bench"})
	{
		SCOPED_TRACE(name);
		const auto r = run(tmp, name, {missing});
		EXPECT_EQ(r.code, 1) << r.err;
		EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
		EXPECT_EQ(r.err.rfind(name + ": error: ", 0), 0u) << r.err;
		EXPECT_NE(r.err.find(missing), std::string::npos) << r.err;
	}
}

TEST(AppCli, EvalNeedsBothArgumentsAndScores)
{
	if (!built("apps/gbaram-eval")) GTEST_SKIP() << "gbaram-eval not built";
	TempDir tmp("appcli");
	auto r = run(tmp, "gbaram-eval", {});
	EXPECT_EQ(r.code, 2);
	EXPECT_EQ(r.err, "gbaram-eval: error: missing TRAJECTORY.txt (see --help)\n");
	const std::string traj = tmp.write("t.txt", "1 0 0 0\n2 1 0 0\n3 2 0 0\n4 3 0 0\n");
	r = run(tmp, "gbaram-eval", {traj});
	EXPECT_EQ(r.code, 2);
	EXPECT_EQ(r.err, "gbaram-eval: error: missing REFERENCE (see --help)\n");
	r = run(tmp, "gbaram-eval", {traj, tmp.path("none.relations")});
	EXPECT_EQ(r.code, 1);
	EXPECT_NE(r.err.find(tmp.path("none.relations")), std::string::npos) << r.err;
	// The same path as ground truth: an ATE of zero.
	r = run(
		tmp, "gbaram-eval", {traj, tmp.write("gt.txt", "1 0 0 0\n2 1 0 0\n3 2 0 0\n4 3 0 0\n")});
	EXPECT_EQ(r.code, 0) << r.err;
	EXPECT_EQ(r.out.rfind("ATE rmse 0.0000 m", 0), 0u) << r.out;
}

namespace
{
/** An app with one option, to look at the base alone. */
class ToyApp : public gbaram_apps::AppBase
{
   public:
	ToyApp() : AppBase("gbaram-toy", {"gbaram-toy [--fail WHAT]", "A toy.", "Exit code: 0."}) {}
	int run() override
	{
		if (fail_ == "input") throw std::runtime_error("gbaram-toy: bad input");
		if (fail_ == "usage") throw gbaram_apps::UsageError("bad usage");
		return fail_ == "stop" ? gbaram_apps::kExitInterrupted : gbaram_apps::kExitOk;
	}

   private:
	void addOptions(CLI::App& cli) override
	{
		gbaram_apps::addTextOption(cli, "--fail", fail_, "WHAT", "how to fail");
	}
	void configure() override {}
	std::string fail_;
};

/** runApp() on a ToyApp: the exit code and what went to stderr. */
std::pair<int, std::string> runToy(std::vector<const char*> argv)
{
	argv.insert(argv.begin(), "gbaram-toy");
	ToyApp app;
	testing::internal::CaptureStderr();
	testing::internal::CaptureStdout();
	const int rc = gbaram_apps::runApp(app, static_cast<int>(argv.size()), argv.data());
	testing::internal::GetCapturedStdout();
	return {rc, testing::internal::GetCapturedStderr()};
}
}  // namespace

TEST(AppBase, RunAppExitCodesAndOneLineErrors)
{
	EXPECT_EQ(runToy({}), std::make_pair(0, std::string()));
	EXPECT_EQ(runToy({"--help"}), std::make_pair(0, std::string()));
	EXPECT_EQ(runToy({"--fail=stop"}), std::make_pair(130, std::string()));
	// The name once, also when the message already starts with it.
	EXPECT_EQ(
		runToy({"--fail", "input"}),
		std::make_pair(1, std::string("gbaram-toy: error: bad input\n")));
	EXPECT_EQ(
		runToy({"--fail=usage"}), std::make_pair(2, std::string("gbaram-toy: error: bad usage\n")));
	EXPECT_EQ(
		runToy({"--fail"}),
		std::make_pair(2, std::string("gbaram-toy: error: --fail: missing value\n")));
	EXPECT_EQ(
		runToy({"extra"}),
		std::make_pair(
			2, std::string("gbaram-toy: error: unexpected argument 'extra' (see --help)\n")));
}

TEST(AppBase, LocalizationKeysAreKnownAndAMisspeltOneIsNot)
{
	mrpt::config::CConfigFileMemory ini;
	ini.setContent(
		std::string("[LOCALIZATION]\nsearch_budget = 16\nwhole_map_poses = 0\nFix_Scans = 4\n"
					"serch_budget = 3\n"));
	EXPECT_EQ(
		gbaram_apps::warnUnknownKeys(ini, "a.ini", gbaram_apps::localizationKnownKeys()),
		(std::vector<std::string>{"a.ini: [LOCALIZATION] unknown key 'serch_budget' (ignored)"}));
}

TEST(AppBase, UnknownKeysOfTheAppsOwnSections)
{
	mrpt::config::CConfigFileMemory ini;
	ini.setContent(
		std::string("[LIVE]\nsave_period_s = 1\nsave_perod_s = 2\n"
					"[SSGA]\npopulation = 10\n[MappingApplication]\nLOG_FREQUENCY = 5\n"
					"rawlog_fle = x\n[OTHER]\nanything = 1\n"));
	const auto w = gbaram_apps::warnUnknownKeys(ini, "a.ini", {{"LIVE", {"save_period_s"}}});
	EXPECT_EQ(
		w,
		(std::vector<std::string>{
			"a.ini: [MappingApplication] unknown key 'rawlog_fle' (ignored)",
			"a.ini: [LIVE] unknown key 'save_perod_s' (ignored)"}));
	EXPECT_TRUE(
		gbaram_apps::warnUnknownKeys(ini, "a.ini", {{"LIVE", {"save_period_s", "save_perod_s"}}})
			.size() == 1);
}
