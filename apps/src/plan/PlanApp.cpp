/* gbaram_apps — gbaram-plan. See PlanApp.h. */
#include <gbaram_apps/io/OutputFolder.h>
#include <gbaram_apps/plan/PlanApp.h>
#include <gbaram_apps/run/CliOptions.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace gbaram_apps
{
namespace fs = std::filesystem;

namespace
{
double parseNumber(const std::string& tok, const std::string& opt, const std::string& whole)
{
	errno = 0;
	char* end = nullptr;
	const double v = std::strtod(tok.c_str(), &end);
	if (tok.empty() || end == tok.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
		throw std::invalid_argument(
			opt + ": expected X,Y (two numbers in metres), got '" + whole + "'");
	return v;
}

long parseId(const std::string& tok, const std::string& opt)
{
	errno = 0;
	char* end = nullptr;
	const long v = std::strtol(tok.c_str(), &end, 10);
	if (tok.empty() || end == tok.c_str() || *end != '\0' || errno == ERANGE)
		throw std::invalid_argument(opt + ": expected a place id (integer), got '" + tok + "'");
	return v;
}

std::string fmt(const char* f, double a, double b)
{
	char buf[128];
	std::snprintf(buf, sizeof(buf), f, a, b);
	return buf;
}

std::string fmt1(const char* f, double a)
{
	char buf[128];
	std::snprintf(buf, sizeof(buf), f, a);
	return buf;
}
}  // namespace

mrpt::math::TPoint2D parsePoint(const std::string& text, const std::string& opt)
{
	const auto comma = text.find(',');
	if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos)
		throw std::invalid_argument(
			opt + ": expected X,Y (two numbers in metres), got '" + text + "'");
	return {
		parseNumber(text.substr(0, comma), opt, text),
		parseNumber(text.substr(comma + 1), opt, text)};
}

namespace
{
AppHelp planHelp()
{
	AppHelp h;
	h.synopsis =
		"gbaram-plan MAPDIR --from X,Y --to X,Y [--out FILE.png]\n"
		"gbaram-plan MAPDIR --from-place ID --to-place ID [--out FILE.png]";
	h.description =
		"Shortest route between two places of a hybrid map (A* on the topological\n"
		"map, Euclidean heuristic).";
	h.footer = R"(MAPDIR is a folder written by gbaram-slam: it needs grid.gridmap.gz,
topology.graphml and trajectory.txt. Prints the snapped places and their
distances, the place sequence and the route length (sum of the link
lengths), and writes the picture of the route.
Exit code: 0 route found; 1 bad input (missing folder or file) or no
route (goal unreachable, no such place id); 2 bad command line (unknown
option, malformed X,Y or id).)";
	return h;
}
}  // namespace

PlanApp::PlanApp(std::ostream& out, std::ostream& err)
	: AppBase("gbaram-plan", planHelp(), out), err_(err)
{
}

void PlanApp::addOptions(CLI::App& cli)
{
	auto& a = args_;
	cli.add_option("MAPDIR", a.map_dir, "a gbaram-slam map folder")->required()->type_name("");
	auto point = [](const std::string& opt) {
		return [opt](const std::string& v) { return parsePoint(v, opt); };
	};
	auto id = [](const std::string& opt) {
		return [opt](const std::string& v) { return parseId(v, opt); };
	};
	addParsedOption(
		cli, "--from", a.from_xy, "X,Y", "start point [m, map frame]: snapped to the nearest place",
		point("--from"));
	addParsedOption(
		cli, "--to", a.to_xy, "X,Y", "goal point [m]: snapped to the nearest place", point("--to"));
	addParsedOption(
		cli, "--from-place", a.from_place, "ID",
		"start place id (as in topology.graphml, \"n<ID>\")", id("--from-place"));
	addParsedOption(cli, "--to-place", a.to_place, "ID", "goal place id", id("--to-place"));
	addTextOption(
		cli, "--out", a.out_file, "FILE.png",
		"picture of the route (default MAPDIR/route.png): hybrid.png's\n"
		"picture with the route in thick orange, the start place green,\n"
		"the goal red, and a legend");
}

void PlanApp::configure()
{
	const auto& a = args_;
	if (a.from_xy && a.from_place) throw UsageError("give --from or --from-place, not both");
	if (a.to_xy && a.to_place) throw UsageError("give --to or --to-place, not both");
	if (!a.from_xy && !a.from_place)
		throw UsageError("missing start: --from X,Y or --from-place ID");
	if (!a.to_xy && !a.to_place) throw UsageError("missing goal: --to X,Y or --to-place ID");
	map_ = loadHybridMap(a.map_dir);
}

mrpt_gbaram::MapPicture routePicture(
	const HybridMap& map, const mrpt_gbaram::PlanResult& route, const RouteEnd& from,
	const RouteEnd& to)
{
	using mrpt_gbaram::MapPicture;
	const auto& topo = map.topology;
	auto valid = [&](const RouteEnd& e) {
		return e.place >= 0 && static_cast<std::size_t>(e.place) < topo.numPlaces();
	};
	std::vector<mrpt::math::TPoint2D> queries;
	for (const auto* e : {&from, &to})
		if (e->query) queries.push_back(*e->query);
	mrpt_gbaram::MapPictureOptions o;
	o.title = "route: " + std::to_string(route.places.size()) + " places, " +
		fmt1("%.1f m", route.length);
	auto pic = hybridPicture(map.grid, topo, nullptr, queries, o);
	std::vector<mrpt::math::TPoint2D> pts;
	for (const auto id : route.places) pts.push_back({topo.place(id).x, topo.place(id).y});
	std::vector<std::pair<std::size_t, std::size_t>> legs;
	for (std::size_t k = 1; k < pts.size(); k++) legs.emplace_back(k - 1, k);
	pic.drawLinks(pts, legs, MapPicture::kRoute, "route", 5);
	pic.drawPlaces(pts, "places (id)", false);
	for (const auto* e : {&from, &to})
	{
		if (!valid(*e)) continue;
		const bool start = (e == &from);
		const auto& color = start ? MapPicture::kStart : MapPicture::kEnd;
		const auto& p = topo.place(static_cast<std::size_t>(e->place));
		const std::string what = start ? "from" : "to";
		if (e->query) pic.drawSnap(*e->query, {p.x, p.y}, color, what + " X,Y (snapped)");
		pic.drawDisc({p.x, p.y}, color, what + ": place " + std::to_string(e->place), 8);
	}
	return pic;
}

mrpt::img::CImage routeImage(
	const HybridMap& map, const mrpt_gbaram::PlanResult& route, const RouteEnd& from,
	const RouteEnd& to)
{
	return routePicture(map, route, from, to).image();
}

bool PlanApp::resolve(
	const std::optional<mrpt::math::TPoint2D>& xy, const std::optional<long>& id, RouteEnd& end)
{
	const auto& topo = map_.topology;
	end = RouteEnd();
	if (topo.numPlaces() == 0)
	{
		message_ = "no route: the map has no places";
		return false;
	}
	if (xy)
	{
		end.query = *xy;
		end.place = static_cast<long>(*topo.nearestPlace(xy->x, xy->y));
		const auto& p = topo.place(static_cast<std::size_t>(end.place));
		end.snap_distance = std::hypot(p.x - xy->x, p.y - xy->y);
		return true;
	}
	end.place = *id;
	if (end.place < 0 || static_cast<std::size_t>(end.place) >= topo.numPlaces())
	{
		message_ = "no place " + std::to_string(end.place) + ": the map has " +
			std::to_string(topo.numPlaces()) + " places (ids 0.." +
			std::to_string(topo.numPlaces() - 1) + ")";
		return false;
	}
	return true;
}

int PlanApp::run()
{
	message_.clear();
	image_file_.clear();
	route_ = mrpt_gbaram::PlanResult();
	const std::string image = args_.out_file.empty()
		? (fs::path(args_.map_dir) / "route.png").string()
		: args_.out_file;
	checkOutputFolder(fs::path(image).parent_path().string());	// before any work
	if (!resolve(args_.from_xy, args_.from_place, from_) ||
		!resolve(args_.to_xy, args_.to_place, to_))
	{
		err_ << name() << ": " << message_ << "\n";
		return kExitNoRoute;
	}
	const auto& topo = map_.topology;
	auto describe = [&](const char* label, const RouteEnd& e) {
		const auto& p = topo.place(static_cast<std::size_t>(e.place));
		out_ << label;
		if (e.query) out_ << fmt("(%.3f, %.3f) snapped to ", e.query->x, e.query->y);
		out_ << "place " << e.place << fmt(" at (%.3f, %.3f)", p.x, p.y);
		if (e.query) out_ << fmt1(", %.3f m away", e.snap_distance);
		out_ << "\n";
	};
	describe("from: ", from_);
	describe("to:   ", to_);

	route_ = topo.shortestPath(
		static_cast<std::size_t>(from_.place), static_cast<std::size_t>(to_.place));
	if (!route_.found)
	{
		message_ = route_.message;
		err_ << name() << ": " << message_ << "\n";
		return kExitNoRoute;
	}
	out_ << "route:";
	for (const auto id : route_.places) out_ << " " << id;
	out_ << " (" << route_.places.size() << " places, " << route_.places.size() - 1 << " links)\n";
	out_ << fmt1("length: %.3f m\n", route_.length);

	image_file_ = image;
	saveImageAtomically(image_file_, routeImage(map_, route_, from_, to_));
	out_ << "picture: " << image_file_ << "\n";
	return 0;
}

}  // namespace gbaram_apps
