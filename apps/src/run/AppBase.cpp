#include <gbaram_apps/io/ErrorText.h>
#include <gbaram_apps/run/AppBase.h>
#include <gbaram_apps/run/CliOptions.h>
#include <gbaram_apps/run/GbaramConfig.h>
#include <gbaram_apps/run/IcpSlamConfig.h>
#include <gbaram_apps/run/StopSignals.h>
#include <mrpt_gbaram/version.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <regex>
#include <sstream>

namespace gbaram_apps
{
namespace
{
std::string lower(std::string s)
{
	std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) {
		return static_cast<char>(std::tolower(c));
	});
	return s;
}

// [MappingApplication] keys gbaram-slam uses.
const std::set<std::string> kAppKeys = {"rawlog_file",			"rawlog_offset",
										"logoutput_dir",		"insertionlindistance",
										"insertionangdistance", "max_scans"};
std::vector<std::string> keysOf(const mrpt::config::CConfigFileBase& c, const std::string& sec)
{
	std::vector<std::string> keys;
	c.getAllKeys(sec, keys);
	return keys;
}

/** The known keys of every section this plugin reads. */
KnownKeys knownKeys(const KnownKeys& extra)
{
	KnownKeys known = extra;
	mrpt::config::CConfigFileMemory defaults;
	mrpt_gbaram::TGBARAMParams().saveToConfigFile(defaults);
	for (const auto& sec : mrpt_gbaram::TGBARAMParams::sectionNames())
		for (const auto& k : keysOf(defaults, sec))
			known[sec].insert(lower(k.substr(0, k.find_last_not_of(" \t") + 1)));
	auto& app = known["MappingApplication"];
	app.insert(kAppKeys.begin(), kAppKeys.end());
	return known;
}

/** --help: the synopsis first, then what the app does, the options and
 * the footer (INI sections, outputs, exit codes). */
class HelpFormatter : public CLI::Formatter
{
   public:
	explicit HelpFormatter(std::string synopsis) : synopsis_(std::move(synopsis)) {}
	std::string make_help(const CLI::App* app, std::string, CLI::AppFormatMode mode) const override
	{
		std::ostringstream o;
		std::istringstream lines(synopsis_);
		std::string line;
		for (bool first = true; std::getline(lines, line); first = false)
			o << (first ? "Usage: " : "       ") << line << "\n";
		o << "\n" << make_description(app) << make_positionals(app) << make_groups(app, mode);
		o << "\n" << make_footer(app);
		return o.str();
	}

   private:
	std::string synopsis_;
};

/** CLI11's parse error as one line naming the option. */
std::string usageMessage(const CLI::App& cli, const CLI::ParseError& e)
{
	static const std::regex missingValue("^(\\S+): \\d+ required \\S* ?missing$");
	static const std::regex required("^(\\S+) is required$");
	const std::string what = e.what();
	std::smatch m;
	// An unknown option first: it is often why the rest went wrong.
	for (const auto& extra : cli.remaining())
		if (extra.size() > 1 && extra[0] == '-')
			return "unknown option " + extra.substr(0, extra.find('=')) + " (see --help)";
	if (dynamic_cast<const CLI::ExtrasError*>(&e) && !cli.remaining().empty())
		return "unexpected argument '" + cli.remaining().front() + "' (see --help)";
	if (std::regex_match(what, m, missingValue)) return m[1].str() + ": missing value";
	if (std::regex_match(what, m, required)) return "missing " + m[1].str() + " (see --help)";
	return what;
}
}  // namespace

std::vector<std::string> warnUnknownKeys(
	const mrpt::config::CConfigFileBase& ini, const std::string& iniName, const KnownKeys& extra)
{
	std::vector<std::string> warnings;
	std::vector<std::string> sections = mrpt_gbaram::TGBARAMParams::sectionNames();
	sections.push_back("MappingApplication");
	for (const auto& [sec, keys] : extra) sections.push_back(sec);
	const KnownKeys known = knownKeys(extra);
	for (const auto& sec : sections)
		for (const auto& k : keysOf(ini, sec))
			if (!known.at(sec).count(lower(k)) &&
				!(sec == "MappingApplication" && isIcpSlamAppKey(lower(k))))
				warnings.push_back(iniName + ": [" + sec + "] unknown key '" + k + "' (ignored)");
	return warnings;
}

void addConfigOptions(
	CLI::App& cli, std::string& configFile, std::string& outDir, ConfigOverrides& o,
	const std::string& outFallback)
{
	cli.add_option("CONFIG.ini", configFile, "the configuration (INI file, sections below)")
		->required()
		->type_name("");
	addTextOption(
		cli, "--out", outDir, "DIR",
		"output folder (default: [MappingApplication] logOutput_dir,\n"
		"else ./" +
			outFallback + ")");
	addUnsignedOption(
		cli, "--seed", o.seed, "random seed (overrides [GBARAM] seed): same seed, same map");
}

AppBase::AppBase(const std::string& name, AppHelp help, std::ostream& out)
	: mrpt::system::COutputLogger(name), out_(out), name_(name), help_(std::move(help))
{
}

AppBase::~AppBase() = default;

bool AppBase::initialize(int argc, const char* const* argv)
{
	ignoreBrokenPipe();	 // before any socket, pipe or thread (StopSignals.h)
	command_line_.assign(argv, argv + argc);
	CLI::App cli(help_.description, name_);
	cli.formatter(std::make_shared<HelpFormatter>(help_.synopsis));
	cli.footer(help_.footer);
	cli.set_version_flag("--version", name_ + " " + MRPT_GBARAM_VERSION, "print the version");
	cli.set_help_flag("-h,--help", "this text");
	cli.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
	addOptions(cli);
	try
	{
		cli.parse(argc, argv);
	}
	catch (const CLI::CallForHelp&)
	{
		out_ << cli.help();
		return false;
	}
	catch (const CLI::CallForVersion& e)
	{
		out_ << e.what() << "\n";
		return false;
	}
	catch (const CLI::ParseError& e)
	{
		throw UsageError(usageMessage(cli, e));
	}
	configure();
	return true;
}

void AppBase::addLogOptions(CLI::App& cli, bool& quiet, bool* verbose, const std::string& quietHelp)
{
	cli.add_flag_callback(
		"-q,--quiet",
		[this, &quiet] {
		quiet = true;
		setMinLoggingLevel(mrpt::system::LVL_WARN);
		},
		quietHelp);
	if (!verbose) return;
	cli.add_flag_callback(
		"-v,--verbose",
		[this, verbose] {
		*verbose = true;
		setMinLoggingLevel(mrpt::system::LVL_DEBUG);
		},
		"log every scan's match (score, evaluations)");
}

mrpt_gbaram::TGBARAMParams AppBase::readConfig(
	const std::string& path, const ConfigOverrides& o, const KnownKeys& extra)
{
	readIniFile(path, ini_);
	config_warnings_ = warnUnknownKeys(ini_, path, extra);
	for (const auto& w : icpSlamWarnings(ini_, path)) config_warnings_.push_back(w);
	for (const auto& w : config_warnings_) MRPT_LOG_WARN(w);
	auto params = loadGbaramParams(ini_, path, &icp_values_);
	if (o.seed) params.builder.seed = *o.seed;
	if (o.odometry) params.builder.use_odometry = *o.odometry;
	validateGbaramParams(params, path);
	return params;
}

std::string AppBase::outputDir(const std::string& given, const std::string& fallback) const
{
	if (!given.empty()) return given;
	return ini_.read_string("MappingApplication", "logOutput_dir", fallback);
}

std::unique_ptr<mrpt_gbaram::CMetricMapBuilderGBARAM> AppBase::makeBuilder(
	const mrpt_gbaram::TGBARAMParams& params) const
{
	auto b = std::make_unique<mrpt_gbaram::CMetricMapBuilderGBARAM>(params);
	b->setMinLoggingLevel(getMinLoggingLevel());
	return b;
}

bool AppBase::stopRequested() const
{
	return stop_requested_ || StopSignals::requested();
}

void AppBase::printSummary(const std::string& text) const
{
	out_ << text;
	out_.flush();
}

int runApp(AppBase& app, int argc, const char* const* argv)
{
	int rc = kExitError;
	auto report = [&](const std::exception& e) {
		// MRPT's exceptions span many lines (banner, location, call stack):
		// the user gets one.
		std::string what = oneLineError(e);
		const std::string own = app.name() + ": ";
		if (what.rfind(own, 0) == 0) what.erase(0, own.size());	 // the name once
		std::fprintf(stderr, "%s: error: %s\n", app.name().c_str(), what.c_str());
	};
	try
	{
		rc = app.initialize(argc, argv) ? app.run() : kExitOk;
	}
	catch (const UsageError& e)
	{
		report(e);
		rc = kExitUsage;
	}
	catch (const std::exception& e)
	{
		report(e);
		rc = kExitError;
	}
	catch (...)
	{
		std::fprintf(stderr, "%s: error: unknown exception\n", app.name().c_str());
		rc = kExitError;
	}
	std::cout.flush();
	std::fflush(nullptr);
	if (app.mustExitAtOnce()) std::_Exit(rc);
	return rc;
}

}  // namespace gbaram_apps
