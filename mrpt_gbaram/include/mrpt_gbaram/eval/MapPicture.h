/* mrpt_gbaram — the one picture style of every map image the programs
 * write (grid.png, trajectory.png, hybrid.png, route.png, gbaram-bench's
 * trajectories, the builder's saveCurrentEstimationToImage): rendering only,
 * in memory, on mrpt::img::CImage; saving is the caller's business.
 *
 * Layout: the map on the left, a white panel (panel_width_px) on the right.
 *  - The map is cropped to the mapped area (cells that are not unknown)
 *    plus the `extent` points given (trajectory, places), plus margin_m on
 *    every side, aligned to the grid's cells.
 *  - Scale: a crop wider than the room left (max_side_px minus the panel)
 *    or taller than max_side_px is scaled down to fit; a crop whose long
 *    side is under small_side_px is scaled up by the largest integer factor
 *    (at most max_upscale) that keeps it within small_side_px; otherwise one
 *    pixel per cell. Scaled down, a pixel shows the darkest of the cells
 *    it overlaps when that one is occupied (walls stay visible), else
 *    their mean.
 *  - Grey levels are MRPT's (COccupancyGridMap2D::getAsImage): white free,
 *    black occupied, grey unknown.
 *  - Panel, top to bottom: the title, the scale bar (a round length 1, 2, 5
 *    x 10^k m, at most scale_bar_max_px long) with its label, the
 *    resolution ("1 px = 0.05 m", "grid cell = 0.05 m"), the legend
 *    (free, occupied, unknown, then each layer drawn, in drawing order; a
 *    long label in a smaller font).
 * Every overlay goes through mapper() (world -> pixel of the map area,
 * which starts at pixel (0, 0) of image()). */
#pragma once

#include <mrpt/img/CImage.h>
#include <mrpt/img/TColor.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TPose2D.h>
#include <mrpt_gbaram/eval/PixelMapper.h>
#include <mrpt_gbaram/eval/Trajectory.h>

#include <string>
#include <utility>
#include <vector>

namespace mrpt_gbaram
{
/** Size and framing of a MapPicture (defaults: the files' pictures). */
struct MapPictureOptions
{
	int max_side_px = 2000;	 //!< the whole picture's long side, at most [px]
	int small_side_px = 800;  //!< smaller maps are scaled up towards this [px]
	int max_upscale = 8;  //!< largest scale-up factor (pixels per cell)
	double margin_m = 1.0;	//!< around the mapped area [m]
	int panel_width_px = 240;  //!< the legend panel on the right [px]
	int scale_bar_max_px = 200;	 //!< the scale bar's longest length [px]
	std::string title;	//!< first lines of the panel (wrapped; may be empty)
};

/** The scale bar as drawn: a black bar on row `y` of the picture, from
 * column x0 to x0 + length_px - 1, labelled `label` (length_m metres). */
struct ScaleBar
{
	double length_m = 0;
	int length_px = 0;
	int x0 = 0, y = 0;
	std::string label;
};

/** One legend row: a symbol in `color` and its label. */
struct LegendEntry
{
	enum class Symbol
	{
		Patch,	//!< filled square with a thin border (grid cell classes)
		Line,  //!< thick line (paths, links, routes)
		Disc  //!< filled disc (start, end, places)
	};
	Symbol symbol = Symbol::Patch;
	mrpt::img::TColor color;
	std::string label;
};

class MapPicture
{
   public:
	// The colours of the layers (the grid keeps MRPT's grey levels).
	static const mrpt::img::TColor kPath, kStart, kEnd, kPlace, kLink, kRoute, kText;

	/** Frames and renders the grid (see the file comment); `extent` points
	 * (e.g. the trajectory and the places) are kept inside the crop. */
	explicit MapPicture(
		const mrpt::maps::COccupancyGridMap2D& grid,
		const std::vector<mrpt::math::TPoint2D>& extent = {},
		const MapPictureOptions& options = MapPictureOptions());

	/** World -> pixel of the map area (and of image(): it starts at 0, 0). */
	const PixelMapper& mapper() const { return mapper_; }
	double metresPerPixel() const { return mapper_.metres_per_px; }
	/** Pixels per grid cell (< 1 when scaled down). */
	double cellScale() const { return scale_; }
	int mapWidth() const { return static_cast<int>(map_.getWidth()); }
	int mapHeight() const { return static_cast<int>(map_.getHeight()); }
	const ScaleBar& scaleBar() const { return bar_; }
	const std::vector<LegendEntry>& legend() const { return legend_; }

	// ---- layers, drawn in call order; each adds its legend row (once per label)
	/** A polyline through the poses. */
	void drawPath(
		const Trajectory& path, const mrpt::img::TColor& color, const std::string& label,
		unsigned width = 2);
	/** Green disc (radius 8 px) at the first pose ("start"); the end's
	 * disc is smaller, so an end drawn over it leaves a green ring. */
	void drawStart(const mrpt::math::TPose2D& pose, const std::string& label = "start");
	/** Red disc (radius 5 px) with a dark red heading tick at the last
	 * pose ("end"). */
	void drawEnd(const mrpt::math::TPose2D& pose, const std::string& label = "end");
	/** Segments between points[a] and points[b] for each (a, b); pairs
	 * naming a missing point are skipped. */
	void drawLinks(
		const std::vector<mrpt::math::TPoint2D>& points,
		const std::vector<std::pair<std::size_t, std::size_t>>& links,
		const mrpt::img::TColor& color, const std::string& label, unsigned width = 2);
	/** A disc per point, labelled with its index when `ids` (an id that
	 * would cover a place or an id already written is left out). */
	void drawPlaces(
		const std::vector<mrpt::math::TPoint2D>& points, const std::string& label = "places (id)",
		bool ids = true);
	/** A filled disc (radius in px) at a point, e.g. a route's ends. */
	void drawDisc(
		const mrpt::math::TPoint2D& p, const mrpt::img::TColor& color, const std::string& label,
		int radius_px);
	/** A cross at `p`, joined by a thin line to `to` (a query snapped to
	 * a place). */
	void drawSnap(
		const mrpt::math::TPoint2D& p, const mrpt::math::TPoint2D& to,
		const mrpt::img::TColor& color, const std::string& label);

	/** The picture: the map with its layers, and the panel. */
	mrpt::img::CImage image() const;

	/** The extent points of a trajectory (its positions). */
	static std::vector<mrpt::math::TPoint2D> pointsOf(const Trajectory& path);

   private:
	void addLegend(LegendEntry::Symbol s, const mrpt::img::TColor& c, const std::string& label);
	/** Title lines, the scale bar and where the legend starts. */
	void layoutPanel();
	void drawPanel(mrpt::img::CImage& img) const;

	MapPictureOptions options_;
	PixelMapper mapper_;
	double scale_ = 1;	//!< px per cell
	double resolution_ = 0.05;	//!< grid cell [m]
	mrpt::img::CImage map_;	 //!< the map area with its layers
	std::vector<std::string> title_lines_;
	ScaleBar bar_;
	int legend_y_ = 0;	//!< first legend row [px]
	std::vector<LegendEntry> legend_;
};

/** grid.png's picture: the grid alone. */
MapPicture gridPicture(
	const mrpt::maps::COccupancyGridMap2D& grid, const std::string& title = "occupancy grid");

/** trajectory.png's picture: the grid, the path (kPath) over it, its start
 * (green disc) and its end (red disc with a heading tick). */
MapPicture trajectoryPicture(
	const mrpt::maps::COccupancyGridMap2D& grid, const Trajectory& path,
	const std::string& title = "trajectory");

}  // namespace mrpt_gbaram
