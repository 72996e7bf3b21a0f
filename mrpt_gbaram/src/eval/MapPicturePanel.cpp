/* mrpt_gbaram — MapPicture's panel: title, scale bar, resolution, legend;
 * and the drawing helpers of MapPictureDraw.h. */
#include <mrpt_gbaram/eval/MapPicture.h>

#include "MapPictureDraw.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

namespace mrpt_gbaram
{
using mrpt::img::TColor;

namespace
{
constexpr int kPad = 12;  // panel margin [px]
constexpr int kCharW = 9, kLineH = 17;	// font 9x15 [px]
constexpr int kRowH = 20;  // legend row [px]
constexpr int kSymbolW = 24;  // legend symbol [px]

/** Words of `text` in lines of at most `width` characters. */
std::vector<std::string> wrap(const std::string& text, std::size_t width)
{
	std::vector<std::string> lines;
	std::istringstream in(text);
	std::string word, line;
	while (in >> word)
	{
		if (!line.empty() && line.size() + 1 + word.size() > width)
			lines.push_back(line), line.clear();
		line += (line.empty() ? "" : " ") + word;
	}
	if (!line.empty()) lines.push_back(line);
	return lines;
}

/** The longest round length (1, 2 or 5 x 10^k m) at most max_px long. */
double roundLength(double metres_per_px, int max_px)
{
	const double most = metres_per_px * std::max(1, max_px);
	double step = std::pow(10.0, std::floor(std::log10(most)));
	for (double f : {5.0, 2.0, 1.0})
		if (f * step <= most * (1 + 1e-12)) return f * step;
	return step;
}

std::string fmtG(const char* f, double v)
{
	char buf[64];
	std::snprintf(buf, sizeof(buf), f, v);
	return buf;
}
}  // namespace

namespace picture_draw
{
void disc(mrpt::img::CImage& img, int x, int y, int r, const TColor& color)
{
	r = std::max(1, r);
	for (int dy = -r; dy <= r; dy++)
	{
		const int dx = static_cast<int>(std::floor(std::sqrt(double(r * r - dy * dy))));
		img.line(x - dx, y + dy, x + dx, y + dy, color, 1);
	}
	const TColor rim(color.R / 2, color.G / 2, color.B / 2);
	img.drawCircle(x, y, r, rim, 1);
}

void haloText(mrpt::img::CImage& img, int x, int y, const std::string& text, const TColor& color)
{
	const TColor white(255, 255, 255);
	for (int oy = -1; oy <= 1; oy++)
		for (int ox = -1; ox <= 1; ox++)
			if (ox || oy) img.textOut(x + ox, y + oy, text, white);
	img.textOut(x, y, text, color);
}
}  // namespace picture_draw

void MapPicture::layoutPanel()
{
	const int x = mapWidth() + kPad;
	const int width = options_.panel_width_px - 2 * kPad;
	title_lines_ = wrap(options_.title, static_cast<std::size_t>(std::max(1, width / kCharW)));
	int y = kPad + kLineH * static_cast<int>(title_lines_.size());
	if (!title_lines_.empty()) y += 8;
	bar_.length_m = roundLength(metresPerPixel(), std::min(options_.scale_bar_max_px, width));
	bar_.length_px = static_cast<int>(std::lround(bar_.length_m / metresPerPixel()));
	bar_.label = fmtG("%g m", bar_.length_m);
	bar_.x0 = x;
	bar_.y = y + kLineH + 6;
	legend_y_ = bar_.y + 12 + 2 * kLineH + 10;
}

void MapPicture::drawPanel(mrpt::img::CImage& img) const
{
	const TColor black(0, 0, 0), grey(110, 110, 110);
	const int x = bar_.x0;
	img.line(mapWidth(), 0, mapWidth(), static_cast<int>(img.getHeight()) - 1, grey, 1);
	img.selectTextFont("9x15B");
	for (std::size_t i = 0; i < title_lines_.size(); i++)
		img.textOut(x, kPad + kLineH * static_cast<int>(i), title_lines_[i], black);
	img.selectTextFont("9x15");
	// Scale bar: the label, the bar (rows y-2 .. y+2), end ticks.
	const auto& b = bar_;
	img.textOut(x, b.y - kLineH - 6, b.label, black);
	img.filledRectangle(b.x0, b.y - 2, b.x0 + b.length_px - 1, b.y + 2, black);
	for (int tx : {b.x0, b.x0 + b.length_px - 1}) img.line(tx, b.y - 6, tx, b.y + 6, black, 1);
	const int ry = b.y + 12;
	img.textOut(x, ry, "1 px = " + fmtG("%.3g m", metresPerPixel()), black);
	img.textOut(x, ry + kLineH, "grid cell = " + fmtG("%.3g m", resolution_), black);
	const auto maxChars = static_cast<std::size_t>(
		(options_.panel_width_px - 2 * kPad - kSymbolW - 8) / kCharW);
	for (std::size_t i = 0; i < legend_.size(); i++)
	{
		const auto& e = legend_[i];
		const int y = legend_y_ + kRowH * static_cast<int>(i), cy = y + kRowH / 2 - 1;
		switch (e.symbol)
		{
			case LegendEntry::Symbol::Patch:
				img.filledRectangle(x, cy - 6, x + kSymbolW - 1, cy + 6, e.color);
				img.rectangle(x, cy - 6, x + kSymbolW - 1, cy + 6, grey, 1);
				break;
			case LegendEntry::Symbol::Line:
				img.line(x, cy, x + kSymbolW - 1, cy, e.color, 3);
				break;
			case LegendEntry::Symbol::Disc:
				picture_draw::disc(img, x + kSymbolW / 2, cy, 6, e.color);
				break;
		}
		// A label too long for 9x15 is written in 6x13 (cut if still too long).
		const bool small = e.label.size() > maxChars;
		img.selectTextFont(small ? "6x13" : "9x15");
		const std::size_t most = small ? maxChars * kCharW / 6 : maxChars;
		const std::string text = e.label.size() > most ? e.label.substr(0, most - 2) + ".."
													   : e.label;
		img.textOut(x + kSymbolW + 8, cy - (small ? 6 : 7), text, black);
	}
}

mrpt::img::CImage MapPicture::image() const
{
	const int panelH = legend_y_ + kRowH * static_cast<int>(legend_.size()) + kPad;
	const int W = mapWidth() + options_.panel_width_px, H = std::max(mapHeight(), panelH);
	mrpt::img::CImage img(W, H, mrpt::img::CH_RGB);
	img.filledRectangle(0, 0, W - 1, H - 1, TColor(255, 255, 255));
	// Same layout (CH_RGB, 3 bytes a pixel): copy the map row by row.
	for (int j = 0; j < mapHeight(); j++)
		std::memcpy(
			img.ptrLine<uint8_t>(static_cast<unsigned>(j)),
			map_.ptrLine<uint8_t>(static_cast<unsigned>(j)),
			3 * static_cast<std::size_t>(mapWidth()));
	drawPanel(img);
	return img;
}

}  // namespace mrpt_gbaram
