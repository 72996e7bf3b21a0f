/* gbaram_apps — the route planner behind `gbaram-plan`: a hybrid map folder
 * in, the shortest place sequence (A* on the topological map) and a picture
 * of it out. A class with initialize(argc, argv) and run(), like SlamApp, so
 * a test can drive the whole app and look at its results.
 *
 * Exit codes: 0 route found; 1 bad input (missing folder or file:
 * initialize() throws std::runtime_error, main prints one line); 2 bad
 * command line (unknown option, missing or malformed X,Y or id:
 * UsageError); 1 also for no route (unreachable goal, a place id not in the map, an
 * empty map: run() prints one line). */
#pragma once

#include <gbaram_apps/io/HybridMap.h>
#include <gbaram_apps/run/AppBase.h>
#include <mrpt/img/CImage.h>
#include <mrpt/math/TPoint2D.h>
#include <mrpt_gbaram/topology/TopologicalMap.h>

#include <iostream>
#include <optional>
#include <string>

namespace gbaram_apps
{
/** gbaram-plan's exit code when there is no route. */
constexpr int kExitNoRoute = 1;

/** What the command line asked for. Exactly one of from_xy / from_place is
 * set after a successful initialize() (same for to). */
struct PlanAppArgs
{
	std::string map_dir;
	std::string out_file;  //!< empty: MAPDIR/route.png
	std::optional<mrpt::math::TPoint2D> from_xy, to_xy;
	std::optional<long> from_place, to_place;
};

/** Parses "X,Y" (two finite numbers, one comma); throws
 * std::invalid_argument naming `opt` otherwise. */
mrpt::math::TPoint2D parsePoint(const std::string& text, const std::string& opt);

/** One end of the route. */
struct RouteEnd
{
	std::optional<mrpt::math::TPoint2D> query;	//!< X,Y asked for (none: by id)
	long place = -1;  //!< the place (snapped, or as given)
	double snap_distance = 0;  //!< |query - place| [m] (0 when by id)
};

/** route.png's picture: hybridPicture() (cropped to keep the queries too)
 * with the route's links thick in MapPicture::kRoute, the start place a
 * green disc, the goal a red one, and the X,Y queries (when given) as
 * crosses joined to their places; the legend names them. */
mrpt_gbaram::MapPicture routePicture(
	const HybridMap& map, const mrpt_gbaram::PlanResult& route, const RouteEnd& from,
	const RouteEnd& to);

/** routePicture(...).image(). */
mrpt::img::CImage routeImage(
	const HybridMap& map, const mrpt_gbaram::PlanResult& route, const RouteEnd& from,
	const RouteEnd& to);

/** initialize() (AppBase) parses the arguments and loads the hybrid map:
 * UsageError on a bad command line, std::runtime_error (one line) on bad
 * input; false after --help / --version. */
class PlanApp : public AppBase
{
   public:
	/** Results, --help and --version go to `out`; the no-route message to `err`. */
	explicit PlanApp(std::ostream& out = std::cout, std::ostream& err = std::cerr);

	/** Snaps, plans, prints and writes the picture; returns the exit code
	 * (0 found, kExitNoRoute). Throws std::runtime_error if the picture
	 * cannot be written. */
	int run() override;

	// ---- results, for tests and for callers ----
	const PlanAppArgs& args() const { return args_; }
	const HybridMap& map() const { return map_; }
	const RouteEnd& from() const { return from_; }
	const RouteEnd& to() const { return to_; }
	const mrpt_gbaram::PlanResult& route() const { return route_; }
	/** The picture written (empty until run() found a route). */
	const std::string& routeImageFile() const { return image_file_; }
	/** Why there is no route (empty when there is one). */
	const std::string& message() const { return message_; }

   private:
	void addOptions(CLI::App& cli) override;
	void configure() override;
	/** Fills `end` from a point (snapped) or an id; false + message_ when
	 * the id is not a place or the map is empty. */
	bool resolve(
		const std::optional<mrpt::math::TPoint2D>& xy, const std::optional<long>& id,
		RouteEnd& end);

	std::ostream& err_;
	PlanAppArgs args_;
	HybridMap map_;
	RouteEnd from_, to_;
	mrpt_gbaram::PlanResult route_;
	std::string image_file_, message_;
};

}  // namespace gbaram_apps
