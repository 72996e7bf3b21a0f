#include <gbaram_apps/run/CliOptions.h>
#include <gbaram_apps/run/DisplayCheck.h>
#include <gbaram_apps/view/ExploreSession.h>
#include <gbaram_apps/view/ReplaySession.h>
#include <gbaram_apps/view/ViewApp.h>

#include <filesystem>
#include <stdexcept>

namespace gbaram_apps
{
namespace fs = std::filesystem;

namespace
{
AppHelp viewHelp()
{
	AppHelp h;
	h.synopsis =
		"gbaram-view [options] CONFIG.ini [DATASET]   (replay a log)\n"
		"       gbaram-view [options] MAPDIR                (explore a saved map)";
	h.description =
		"Watch the map being built scan by scan (the same builder and configuration\n"
		"as gbaram-slam, so the same trajectory), or explore a gbaram-slam map folder\n"
		"and plan routes between places (click two places).";
	h.footer = R"(Window: the grid, the path, the current scan's endpoints (red), the SSGA's
final population (blue = worst .. red = best fitness), the motion prior's
prediction (magenta cross), the estimate (green arrow), places with ids,
links, the route (orange), and loop-closure searches from the new keyframe
to the old one (dark green accepted, yellow waiting for confirmation, thin
crimson rejected, grey-blue switched off by the robust back end; the panel
counts them). Mouse: wheel or right drag zooms,
middle drag or Shift + left drag pans, left drag rotates; a left click on a
place selects it. Panel: play / pause, step, speed, jump to scan N (a
backward jump replays the log from its start), layers, fit, save picture.
Keys: space play / pause, n step, f fit, s save picture
(gbaram-view-<scan>.png in the current folder).
Needs a display (X11; xvfb-run for headless use).
Exit code: 0 done, 1 bad input or no display, 2 bad command line.)";
	return h;
}

bool isPng(const std::string& p)
{
	const std::string ext = fs::path(p).extension().string();
	return ext == ".png" || ext == ".PNG";
}
}  // namespace

std::pair<std::size_t, std::size_t> parsePlacePair(const std::string& text, const std::string& opt)
{
	const auto comma = text.find(',');
	const auto bad = [&]() {
		return std::invalid_argument(opt + ": expected A,B (two place ids), got '" + text + "'");
	};
	if (comma == std::string::npos) throw bad();
	try
	{
		return {
			static_cast<std::size_t>(parseUnsignedArg(text.substr(0, comma), opt)),
			static_cast<std::size_t>(parseUnsignedArg(text.substr(comma + 1), opt))};
	}
	catch (const std::invalid_argument&)
	{
		throw bad();
	}
}

ViewApp::ViewApp(std::ostream& err) : AppBase("gbaram-view", viewHelp()), err_(err) {}

void ViewApp::addOptions(CLI::App& cli)
{
	auto& a = args_;
	cli.add_option("INPUT", a.inputs, "CONFIG.ini [DATASET] (replay) or MAPDIR (explore)")
		->required()
		->expected(1, 2)
		->type_name("");
	addUnsignedOption(cli, "--seed", a.overrides.seed, "GA seed (default: [GBARAM] seed)");
	addOnOffOption(
		cli, "--odometry", a.overrides.odometry,
		"use the log's odometry as motion prior (default: [GBARAM]\nuse_odometry)");
	addTextOption(
		cli, "--screenshot", a.screenshot, "FILE.png",
		"replay (all scans or --after-scans N), write the picture and exit");
	addUnsignedOption(cli, "--after-scans", a.after_scans, "with --screenshot: stop after N scans");
	addTextOption(
		cli, "--hide", a.hide, "LAYER,...",
		"layers to start switched off: grid, path, scan, population,\n"
		"prediction, places, links, loops, route");
	addParsedOption(
		cli, "--route", a.route, "A,B", "explore: select places A and B (plans the route)",
		[](const std::string& v) { return parsePlacePair(v, "--route"); });
	addLogOptions(cli, a.quiet, nullptr, "warnings only");
}

void ViewApp::configure()
{
	const auto& a = args_;
	if (!a.screenshot.empty() && !isPng(a.screenshot))
		throw UsageError(
			"--screenshot: the file name must end in .png, got '" + a.screenshot + "'");
	if (a.after_scans && a.screenshot.empty()) throw UsageError("--after-scans needs --screenshot");
	try
	{
		hideLayers(win_.layers, a.hide);
	}
	catch (const std::invalid_argument& e)
	{
		throw UsageError(e.what());
	}
	win_.screenshot = a.screenshot;
	if (a.after_scans) win_.after_scans = static_cast<std::size_t>(*a.after_scans);
	explore_ = a.inputs.size() == 1 && fs::is_directory(a.inputs[0]);
	if (explore_)
		configureExplore();
	else
		configureReplay();
}

void ViewApp::configureExplore()
{
	const auto& a = args_;
	if (a.overrides.seed || a.overrides.odometry)
		throw UsageError(
			"--seed and --odometry are for a replay (CONFIG.ini [DATASET]), not MAPDIR");
	if (a.after_scans) throw UsageError("--after-scans is for a replay, not MAPDIR");
	auto ex = std::make_unique<ExploreSession>(a.inputs[0]);
	if (a.route)
		for (const std::size_t id : {a.route->first, a.route->second})
			if (!ex->select(id))
				throw std::runtime_error(
					"--route: no place " + std::to_string(id) + " in " + a.inputs[0] + " (" +
					std::to_string(ex->map().topology.numPlaces()) + " places)");
	source_ = std::move(ex);
}

void ViewApp::configureReplay()
{
	const auto& a = args_;
	if (a.route) throw UsageError("--route is for MAPDIR, not a replay");
	std::vector<std::string> argv = {"gbaram-slam", "-q"};
	if (a.overrides.seed)
	{
		argv.push_back("--seed");
		argv.push_back(std::to_string(*a.overrides.seed));
	}
	if (a.overrides.odometry)
	{
		argv.push_back("--odometry");
		argv.push_back(*a.overrides.odometry ? "on" : "off");
	}
	argv.push_back("--");
	for (const auto& in : a.inputs) argv.push_back(in);
	std::vector<const char*> cargv;
	for (const auto& s : argv) cargv.push_back(s.c_str());
	slam_ = std::make_unique<SlamApp>();
	slam_->initialize(static_cast<int>(cargv.size()), cargv.data());
	source_ = std::make_unique<ReplaySession>(*slam_);
}

int ViewApp::run()
{
	std::string why;
	if (!displayAvailable(why))
	{
		err_ << "gbaram-view: no display (" << why
			 << "; run it in an X11 session, or under xvfb-run for --screenshot)" << std::endl;
		return kExitError;
	}
	return runViewWindow(*source_, win_, err_);
}

}  // namespace gbaram_apps
