/* gbaram-slam's command line (the app base, CLI11): --help, --version,
 * `--opt value` and `--opt=value`, usage errors (UsageError, exit 2) apart
 * from bad input (std::runtime_error, exit 1), and the binary's one-line
 * errors with the program name once. */
#include <ErrorOf.h>
#include <Program.h>
#include <TempDir.h>
#include <gbaram_apps/run/SlamApp.h>
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFile.h>
#include <mrpt_gbaram/version.h>

#include <algorithm>
#include <string>
#include <vector>

using gbaram_apps::SlamApp;
using gbaram_apps::UsageError;
using gbaram_test::errorOf;
using gbaram_test::TempDir;

namespace
{
const char* kIni =
	"[GBARAM]\n"
	"seed = 5\n"
	"[SSGA]\n"
	"population = 40\n";

/** Runs initialize() with these arguments (argv[0] added). */
bool init(SlamApp& app, std::vector<std::string> args)
{
	args.insert(args.begin(), "gbaram-slam");
	std::vector<const char*> argv;
	for (const auto& a : args) argv.push_back(a.c_str());
	return app.initialize(static_cast<int>(argv.size()), argv.data());
}

/** The UsageError message of initialize() with these arguments. */
std::string usageError(const std::vector<std::string>& args)
{
	SlamApp app;
	return errorOf<UsageError>([&] { init(app, args); });
}

/** What initialize() printed to stdout, and its result. */
std::pair<bool, std::string> printed(const std::vector<std::string>& args)
{
	SlamApp app;
	testing::internal::CaptureStdout();
	const bool r = init(app, args);
	return {r, testing::internal::GetCapturedStdout()};
}
}  // namespace

TEST(SlamAppCli, HelpShowsOptionsSectionsOutputsAndExitCodes)
{
	for (const char* h : {"--help", "-h"})
	{
		const auto [run, text] = printed({h});
		EXPECT_FALSE(run);
		EXPECT_EQ(text.rfind("Usage: gbaram-slam [options] CONFIG.ini [DATASET]\n", 0), 0u) << text;
		for (const char* part :
			 {"--out DIR",
			  "--seed N",
			  "--odometry on|off",
			  "--max-scans N",
			  "--out-rawlog FILE",
			  "--quiet",
			  "--verbose",
			  "[MappingApplication_occupancyGrid_00_creationOpts]",
			  "[SSGA]",
			  "[MATCHER]",
			  "[TOPOLOGY]",
			  "[ARAM]",
			  "[GRID]",
			  "--version",
			  "[MappingApplication]",
			  "[GBARAM]",
			  "[LOOP_CLOSURE]",
			  "trajectory.txt",
			  "summary.json",
			  "Exit code: 0 done, 1 bad "
			  "input, 2 bad command line, 130 interrupted"})
			EXPECT_NE(text.find(part), std::string::npos) << "no '" << part << "' in\n" << text;
	}
}

TEST(SlamAppCli, VersionPrintsNameAndVersion)
{
	const auto [run, text] = printed({"--version"});
	EXPECT_FALSE(run);
	EXPECT_EQ(text, std::string("gbaram-slam ") + MRPT_GBARAM_VERSION + "\n");
}

TEST(SlamAppCli, OptionValueWithOrWithoutEquals)
{
	TempDir tmp("slamcli");
	const std::string ini = tmp.write("run.ini", kIni), clf = tmp.path("log.clf");
	for (const bool equals : {false, true})
	{
		SCOPED_TRACE(equals ? "--opt=value" : "--opt value");
		const std::string out = tmp.path(equals ? "eq" : "sep");
		const std::vector<std::string> args = equals
			? std::vector<std::string>{"--quiet",
									   "--out=" + out,
									   "--seed=42",
									   "--odometry=on",
									   "--max-scans=7",
									   ini,
									   clf}
			: std::vector<std::string>{"--quiet", "--out",		 out, "--seed", "42", "--odometry",
									   "on",	  "--max-scans", "7", ini,		clf};
		SlamApp app;
		ASSERT_TRUE(init(app, args));
		EXPECT_EQ(app.outDir(), out);
		EXPECT_EQ(app.args().config_file, ini);
		EXPECT_EQ(app.args().dataset, clf);
		EXPECT_EQ(app.args().max_scans, std::optional<uint64_t>(7));
		EXPECT_TRUE(app.args().quiet);
		EXPECT_EQ(app.builder().params().builder.seed, 42u);
		EXPECT_TRUE(app.builder().params().builder.use_odometry);
	}
	// Given twice, the last one counts (as the hand-written parsers did).
	SlamApp app;
	ASSERT_TRUE(init(app, {"--seed", "1", "--seed=9", ini, clf}));
	EXPECT_EQ(app.builder().params().builder.seed, 9u);
}

TEST(SlamAppCli, QuietAndVerboseSetTheLogLevel)
{
	TempDir tmp("slamcli");
	const std::string ini = tmp.write("run.ini", kIni);
	SlamApp quiet, verbose, both;
	ASSERT_TRUE(init(quiet, {"-q", ini, "x.clf"}));
	ASSERT_TRUE(init(verbose, {"--verbose", ini, "x.clf"}));
	ASSERT_TRUE(init(both, {"--verbose", "--quiet", ini, "x.clf"}));
	EXPECT_EQ(quiet.getMinLoggingLevel(), mrpt::system::LVL_WARN);
	EXPECT_EQ(verbose.getMinLoggingLevel(), mrpt::system::LVL_DEBUG);
	EXPECT_EQ(both.getMinLoggingLevel(), mrpt::system::LVL_DEBUG);	// --verbose wins
	EXPECT_EQ(both.builder().getMinLoggingLevel(), mrpt::system::LVL_DEBUG);
}

TEST(SlamAppCli, UsageErrorsAreOneLineNamingTheOption)
{
	TempDir tmp("slamcli");
	const std::string ini = tmp.write("run.ini", kIni);
	EXPECT_EQ(usageError({"--foo", ini}), "unknown option --foo (see --help)");
	EXPECT_EQ(usageError({ini, "--foo=3"}), "unknown option --foo (see --help)");
	EXPECT_EQ(usageError({"-x"}), "unknown option -x (see --help)");
	EXPECT_EQ(usageError({}), "missing CONFIG.ini (see --help)");
	EXPECT_EQ(usageError({"--quiet"}), "missing CONFIG.ini (see --help)");
	EXPECT_EQ(usageError({ini, "a.clf", "b.clf"}), "unexpected argument 'b.clf' (see --help)");
	EXPECT_EQ(usageError({ini, "--out"}), "--out: missing value");
	EXPECT_EQ(usageError({ini, "--out="}), "--out: missing value");
	EXPECT_EQ(usageError({"--seed", "x", ini}), "--seed: expected a non-negative integer, got 'x'");
	EXPECT_EQ(usageError({"--seed=-1", ini}), "--seed: expected a non-negative integer, got '-1'");
	EXPECT_EQ(
		usageError({"--seed=99999999999999999999", ini}),
		"--seed: integer out of range, got '99999999999999999999'");
	EXPECT_EQ(
		usageError({"--max-scans", "2.5", ini}),
		"--max-scans: expected a non-negative integer, got '2.5'");
	EXPECT_EQ(
		usageError({"--odometry=maybe", ini}), "--odometry: expected 'on' or 'off', got 'maybe'");
	// Bad input is not a usage error.
	SlamApp app;
	const std::string missing = tmp.path("nope.ini");
	const std::string msg = errorOf([&] {
		try
		{
			init(app, {missing});
		}
		catch (const UsageError& e)
		{
			ADD_FAILURE() << "a missing file is bad input, not a usage error: " << e.what();
		}
	});
	EXPECT_EQ(msg, "cannot open config '" + missing + "': no such file");
}

TEST(SlamAppCli, BinaryErrorsAreOneLineWithTheNameOnce)
{
	const std::string bin = gbaram_test::programPath("apps/gbaram-slam");
	if (!gbaram_test::fileExists(bin)) GTEST_SKIP() << "gbaram-slam not built: " << bin;
	TempDir tmp("slamcli");
	const std::string ini = tmp.write("run.ini", kIni);
	const std::string missing = tmp.path("missing.clf");
	auto once = [](const std::string& text) {
		std::size_t n = 0;
		for (auto p = text.find("gbaram-slam"); p != std::string::npos;
			 p = text.find("gbaram-slam", p + 1))
			n++;
		return n == 1;
	};

	// Bad input: exit 1, one line naming the file.
	auto r = gbaram_test::runProgram(
		bin, {"--quiet", ini, missing, "--out", tmp.path("out")}, tmp.dir.string());
	EXPECT_EQ(r.code, 1);
	EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
	EXPECT_EQ(r.err.rfind("gbaram-slam: error: ", 0), 0u) << r.err;
	EXPECT_NE(r.err.find(missing), std::string::npos) << r.err;
	EXPECT_TRUE(once(r.err)) << r.err;

	// A usage error: exit 2, the same one-line form, nothing on stdout.
	r = gbaram_test::runProgram(bin, {"--seed=x", ini}, tmp.dir.string());
	EXPECT_EQ(r.code, 2);
	EXPECT_EQ(r.err, "gbaram-slam: error: --seed: expected a non-negative integer, got 'x'\n");
	EXPECT_EQ(r.out, "");
	r = gbaram_test::runProgram(bin, {"--foo", ini}, tmp.dir.string());
	EXPECT_EQ(r.code, 2);
	EXPECT_EQ(r.err, "gbaram-slam: error: unknown option --foo (see --help)\n");
}

// The config.ini a run saves replays it: `gbaram-slam DIR/config.ini` with
// no DATASET and no option repeats the same scans (--max-scans), the same
// input, the same --seed and --odometry, and the same values (one given
// with more digits than the option dump prints, too).
TEST(SlamAppCli, SavedConfigReplaysTheRun)
{
	const std::string bin = gbaram_test::programPath("apps/gbaram-slam");
	const std::string sena = gbaram_test::senaRawlog();
	if (!gbaram_test::fileExists(sena)) GTEST_SKIP() << "no " << sena << " (mrpt-common)";
	TempDir tmp("slamcli");
	const std::string ini = tmp.write(
		"run.ini", std::string(kIni) + "[SSGA]\ninit_sigma_xy = 0.1234567891\n");
	const std::string a = tmp.path("a"), b = tmp.path("b");
	auto r = gbaram_test::runProgram(
		bin,
		{"--quiet", "--max-scans", "40", "--seed", "7", "--odometry", "on", "--out", a, ini, sena},
		tmp.dir.string());
	ASSERT_EQ(r.code, 0) << r.err;
	r = gbaram_test::runProgram(bin, {"--quiet", "--out", b, a + "/config.ini"}, tmp.dir.string());
	ASSERT_EQ(r.code, 0) << r.err;
	const std::string ta = gbaram_test::readFile(a + "/trajectory.txt");
	EXPECT_EQ(std::count(ta.begin(), ta.end(), '\n'), 40);
	EXPECT_EQ(gbaram_test::readFile(b + "/trajectory.txt"), ta);
	const mrpt::config::CConfigFile saved(a + "/config.ini");
	EXPECT_EQ(saved.read_int("MappingApplication", "max_scans", -1), 40);
	EXPECT_EQ(saved.read_int("GBARAM", "seed", -1), 7);
	EXPECT_TRUE(saved.read_bool("GBARAM", "use_odometry", false));
	EXPECT_EQ(saved.read_string("SSGA", "init_sigma_xy", ""), "0.1234567891");
	EXPECT_EQ(saved.read_string("MappingApplication", "rawlog_file", ""), sena);
}
