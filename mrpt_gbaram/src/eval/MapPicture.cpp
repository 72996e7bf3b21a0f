/* mrpt_gbaram — MapPicture: framing, the grid's raster and the layers. The
 * panel (title, scale bar, legend) is in MapPicturePanel.cpp. */
#include <mrpt_gbaram/eval/MapPicture.h>

#include "MapPictureDraw.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrpt_gbaram
{
using mrpt::img::TColor;
using mrpt::maps::COccupancyGridMap2D;

const TColor MapPicture::kPath(255, 110, 0), MapPicture::kStart(0, 170, 0),
	MapPicture::kEnd(220, 0, 0), MapPicture::kPlace(170, 0, 200), MapPicture::kLink(30, 90, 230),
	MapPicture::kRoute(255, 110, 0), MapPicture::kText(0, 0, 0);

namespace
{
/** The crop in cells: columns [cx0, cx1), rows [cy0, cy1) (may reach
 * outside the grid: those cells are drawn unknown). */
struct CellWindow
{
	int cx0 = 0, cx1 = 0, cy0 = 0, cy1 = 0;
	bool empty() const { return cx1 <= cx0 || cy1 <= cy0; }
	void add(int cx, int cy)
	{
		if (empty()) *this = {cx, cx + 1, cy, cy + 1};
		cx0 = std::min(cx0, cx), cx1 = std::max(cx1, cx + 1);
		cy0 = std::min(cy0, cy), cy1 = std::max(cy1, cy + 1);
	}
};

int cellOf(double v, double vmin, double res)
{
	const double c = std::floor((v - vmin) / res);
	constexpr double kFar = 1e7;  // a NaN or far point must not overflow
	return static_cast<int>(std::clamp(std::isfinite(c) ? c : 0.0, -kFar, kFar));
}

CellWindow mappedWindow(
	const COccupancyGridMap2D& g, const std::vector<mrpt::math::TPoint2D>& extent, double margin)
{
	CellWindow w;
	const int sx = static_cast<int>(g.getSizeX()), sy = static_cast<int>(g.getSizeY());
	for (int cy = 0; cy < sy; cy++)
	{
		const auto* row = g.getRow(cy);
		int a = 0, b = sx - 1;
		while (a < sx && row[a] == 0) a++;
		if (a == sx) continue;
		while (row[b] == 0) b--;
		w.add(a, cy);
		w.add(b, cy);
	}
	const double res = g.getResolution();
	for (const auto& p : extent)
		w.add(cellOf(p.x, g.getXMin(), res), cellOf(p.y, g.getYMin(), res));
	if (w.empty()) w = {0, std::max(sx, 1), 0, std::max(sy, 1)};
	const int m = static_cast<int>(std::ceil(std::max(0.0, margin) / res - 1e-9));
	return {w.cx0 - m, w.cx1 + m, w.cy0 - m, w.cy1 + m};
}

/** Pixels per cell for a crop of cw x ch cells (see the file comment). */
double chooseScale(int cw, int ch, const MapPictureOptions& o)
{
	const int availW = std::max(16, o.max_side_px - o.panel_width_px);
	const int availH = std::max(16, o.max_side_px);
	if (cw > availW || ch > availH)
		return std::min(static_cast<double>(availW) / cw, static_cast<double>(availH) / ch);
	const int k = o.small_side_px / std::max(cw, ch);
	return std::clamp(k, 1, std::max(1, o.max_upscale));
}

/** For each of n pixels, the first cell and one past the last it overlaps
 * (a cell on a pixel border counts for both pixels). */
std::vector<std::pair<int, int>> cellRanges(int n, int cells, double scale)
{
	std::vector<std::pair<int, int>> r(static_cast<std::size_t>(n));
	for (int i = 0; i < n; i++)
	{
		const int a = std::min(cells - 1, static_cast<int>(std::floor(i / scale)));
		const int b = std::min(cells, static_cast<int>(std::ceil((i + 1) / scale - 1e-9)));
		r[static_cast<std::size_t>(i)] = {a, std::max(a + 1, b)};
	}
	return r;
}

/** The grid's grey levels in the window: the darkest cell of a pixel's
 * block when it is occupied, else the block's mean. */
void rasterize(
	const COccupancyGridMap2D& g, const CellWindow& w, double scale, mrpt::img::CImage& img)
{
	constexpr int kDark = 100;	// below: an occupied cell [grey level]
	const int W = static_cast<int>(img.getWidth()), H = static_cast<int>(img.getHeight());
	const auto cols = cellRanges(W, w.cx1 - w.cx0, scale);
	const auto rows = cellRanges(H, w.cy1 - w.cy0, scale);
	const int sx = static_cast<int>(g.getSizeX()), sy = static_cast<int>(g.getSizeY());
	const int unknown = COccupancyGridMap2D::l2p_255(0);
	for (int j = 0; j < H; j++)
	{
		auto* out = img.ptrLine<uint8_t>(static_cast<unsigned>(j));
		for (int i = 0; i < W; i++)
		{
			int lo = 255, sum = 0, n = 0;
			for (int b = rows[j].first; b < rows[j].second; b++)
			{
				const int cy = w.cy1 - 1 - b;
				const auto* row = (cy >= 0 && cy < sy) ? g.getRow(cy) : nullptr;
				for (int a = cols[i].first; a < cols[i].second; a++, n++)
				{
					const int cx = w.cx0 + a;
					const int v = (row && cx >= 0 && cx < sx)
						? COccupancyGridMap2D::l2p_255(row[cx])
						: unknown;
					lo = std::min(lo, v);
					sum += v;
				}
			}
			const auto grey = static_cast<uint8_t>(lo < kDark ? lo : sum / std::max(n, 1));
			out[3 * i] = out[3 * i + 1] = out[3 * i + 2] = grey;
		}
	}
}
}  // namespace

MapPicture::MapPicture(
	const COccupancyGridMap2D& grid, const std::vector<mrpt::math::TPoint2D>& extent,
	const MapPictureOptions& options)
	: options_(options), resolution_(grid.getResolution())
{
	const CellWindow w = mappedWindow(grid, extent, options.margin_m);
	const int cw = w.cx1 - w.cx0, ch = w.cy1 - w.cy0;
	scale_ = chooseScale(cw, ch, options);
	const int mw = std::max(1, static_cast<int>(std::floor(cw * scale_ + 1e-9)));
	const int mh = std::max(1, static_cast<int>(std::floor(ch * scale_ + 1e-9)));
	mapper_.x_min = grid.getXMin() + w.cx0 * resolution_;
	mapper_.y_max = grid.getYMin() + w.cy1 * resolution_;
	mapper_.metres_per_px = resolution_ / scale_;
	map_ = mrpt::img::CImage(mw, mh, mrpt::img::CH_RGB);
	rasterize(grid, w, scale_, map_);
	layoutPanel();
	const TColor free(255, 255, 255), occ(0, 0, 0);
	const auto unk = COccupancyGridMap2D::l2p_255(0);
	addLegend(LegendEntry::Symbol::Patch, free, "free");
	addLegend(LegendEntry::Symbol::Patch, occ, "occupied");
	addLegend(LegendEntry::Symbol::Patch, TColor(unk, unk, unk), "unknown");
}

std::vector<mrpt::math::TPoint2D> MapPicture::pointsOf(const Trajectory& path)
{
	std::vector<mrpt::math::TPoint2D> pts;
	pts.reserve(path.size());
	for (const auto& p : path) pts.emplace_back(p.pose.x, p.pose.y);
	return pts;
}

void MapPicture::addLegend(LegendEntry::Symbol s, const TColor& c, const std::string& label)
{
	if (label.empty()) return;
	for (const auto& e : legend_)
		if (e.label == label) return;
	legend_.push_back({s, c, label});
}

void MapPicture::drawPath(
	const Trajectory& path, const TColor& color, const std::string& label, unsigned width)
{
	const auto& m = mapper_;
	for (std::size_t i = 1; i < path.size(); i++)
	{
		const auto& a = path[i - 1].pose;
		const auto& b = path[i].pose;
		map_.line(m.px(a.x), m.py(a.y), m.px(b.x), m.py(b.y), color, width);
	}
	addLegend(LegendEntry::Symbol::Line, color, label);
}

void MapPicture::drawStart(const mrpt::math::TPose2D& pose, const std::string& label)
{
	// Larger than the end's disc: a loop's end leaves a green ring around it.
	picture_draw::disc(map_, mapper_.px(pose.x), mapper_.py(pose.y), 8, kStart);
	addLegend(LegendEntry::Symbol::Disc, kStart, label);
}

void MapPicture::drawEnd(const mrpt::math::TPose2D& pose, const std::string& label)
{
	const int x = mapper_.px(pose.x), y = mapper_.py(pose.y);
	const double len = 16;	// heading tick [px]
	map_.line(
		x, y, x + static_cast<int>(std::lround(len * std::cos(pose.phi))),
		y - static_cast<int>(std::lround(len * std::sin(pose.phi))), TColor(120, 0, 0), 3);
	picture_draw::disc(map_, x, y, 5, kEnd);
	addLegend(LegendEntry::Symbol::Disc, kEnd, label);
}

void MapPicture::drawLinks(
	const std::vector<mrpt::math::TPoint2D>& points,
	const std::vector<std::pair<std::size_t, std::size_t>>& links, const TColor& color,
	const std::string& label, unsigned width)
{
	const auto& m = mapper_;
	for (const auto& [a, b] : links)
	{
		if (a >= points.size() || b >= points.size()) continue;
		const auto& p = points[a];
		const auto& q = points[b];
		map_.line(m.px(p.x), m.py(p.y), m.px(q.x), m.py(q.y), color, width);
	}
	addLegend(LegendEntry::Symbol::Line, color, label);
}

void MapPicture::drawPlaces(
	const std::vector<mrpt::math::TPoint2D>& points, const std::string& label, bool ids)
{
	const int r = std::clamp(static_cast<int>(std::lround(0.15 / metresPerPixel())), 3, 7);
	for (const auto& p : points)
		picture_draw::disc(map_, mapper_.px(p.x), mapper_.py(p.y), r, kPlace);
	if (ids)
	{
		// Font 6x13; an id that would cover a place or an id already written
		// is left out.
		map_.selectTextFont("6x13");
		struct Box
		{
			int x0, y0, x1, y1;	 // [x0, x1) x [y0, y1)
		};
		std::vector<Box> written;
		for (const auto& p : points)
		{
			const int x = mapper_.px(p.x), y = mapper_.py(p.y);
			written.push_back({x - r, y - r, x + r + 1, y + r + 1});
		}
		for (std::size_t i = 0; i < points.size(); i++)
		{
			const std::string id = std::to_string(i);
			const int x = mapper_.px(points[i].x) + r + 2, y = mapper_.py(points[i].y) - r - 11;
			const Box b{x - 1, y - 1, x + 6 * static_cast<int>(id.size()) + 1, y + 14};
			auto overlaps = [&](const Box& o) {
				return b.x0 < o.x1 && o.x0 < b.x1 && b.y0 < o.y1 && o.y0 < b.y1;
			};
			if (std::any_of(written.begin(), written.end(), overlaps)) continue;
			written.push_back(b);
			picture_draw::haloText(map_, x, y, id, kText);
		}
	}
	addLegend(LegendEntry::Symbol::Disc, kPlace, label);
}

void MapPicture::drawDisc(
	const mrpt::math::TPoint2D& p, const TColor& color, const std::string& label, int radius_px)
{
	picture_draw::disc(map_, mapper_.px(p.x), mapper_.py(p.y), radius_px, color);
	addLegend(LegendEntry::Symbol::Disc, color, label);
}

void MapPicture::drawSnap(
	const mrpt::math::TPoint2D& p, const mrpt::math::TPoint2D& to, const TColor& color,
	const std::string& label)
{
	const int x = mapper_.px(p.x), y = mapper_.py(p.y);
	map_.line(x, y, mapper_.px(to.x), mapper_.py(to.y), color, 1);
	const int s = 6;  // half size of the cross [px]
	map_.line(x - s, y - s, x + s, y + s, color, 2);
	map_.line(x - s, y + s, x + s, y - s, color, 2);
	addLegend(LegendEntry::Symbol::Line, color, label);
}

MapPicture gridPicture(const COccupancyGridMap2D& grid, const std::string& title)
{
	MapPictureOptions o;
	o.title = title;
	return MapPicture(grid, {}, o);
}

MapPicture trajectoryPicture(
	const COccupancyGridMap2D& grid, const Trajectory& path, const std::string& title)
{
	MapPictureOptions o;
	o.title = title;
	MapPicture pic(grid, MapPicture::pointsOf(path), o);
	if (path.empty()) return pic;
	pic.drawPath(path, MapPicture::kPath, "path");
	pic.drawStart(path.front().pose);
	pic.drawEnd(path.back().pose);
	return pic;
}

}  // namespace mrpt_gbaram
